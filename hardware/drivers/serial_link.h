#pragma once
// What the serial drivers share: opening a port from their settings, and which errors mean the
// link is gone (on a pty a vanished peer shows as ReadError, in a tight loop: DESIGN.md 4).
#include <QSerialPort>
#include <QVariantMap>

namespace rb::hw {

// The port named by settings "port" at "baud", open for reading and writing, owned by `parent`;
// nullptr with `error` set ("/dev/ttyUSB0: Permission denied") when it cannot be opened.
QSerialPort* openSerialPort(const QVariantMap& settings, QObject* parent, QString* error);

// Waits, at most timeout_ms, until every byte written has left: Qt's write buffer, then the
// kernel's output queue (TIOCOUTQ). False when bytes were still waiting at the deadline.
bool drainPort(QSerialPort* port, int timeout_ms);

// ReadError, ResourceError, WriteError and PermissionError: close at once, report the loss once.
bool meansLinkLoss(QSerialPort::SerialPortError error);

}  // namespace rb::hw
