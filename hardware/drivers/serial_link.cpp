#include "drivers/serial_link.h"

#include <sys/ioctl.h>
#include <termios.h>

#include <QElapsedTimer>
#include <QThread>

namespace rb::hw {

QSerialPort* openSerialPort(const QVariantMap& s, QObject* parent, QString* error) {
  auto* port = new QSerialPort(s.value("port").toString(), parent);
  port->setBaudRate(s.value("baud").toInt());
  if (port->open(QIODevice::ReadWrite)) {
    // Bytes from before this connection are stale (a previous connection's replies, a sensor's
    // old frames): read as fresh they would answer the wrong command or carry wrong times.
    port->clear(QSerialPort::Input);
    return port;
  }
  *error = s.value("port").toString() + ": " + port->errorString();
  delete port;
  return nullptr;
}

bool drainPort(QSerialPort* port, int timeout_ms) {
  QElapsedTimer clock;
  clock.start();
  const auto left = [&] {
    return static_cast<int>(std::max<qint64>(0, timeout_ms - clock.elapsed()));
  };
  while (port->isOpen() && port->bytesToWrite() > 0 && left() > 0)
    if (!port->waitForBytesWritten(left())) break;
  if (!port->isOpen() || port->bytesToWrite() > 0) return false;
  // Not tcdrain: it has no timeout, and a peer that stopped reading would hang the close.
  for (int queued = 0; left() > 0; QThread::usleep(500))
    if (ioctl(static_cast<int>(port->handle()), TIOCOUTQ, &queued) != 0 || queued == 0) return true;
  return false;
}

bool meansLinkLoss(QSerialPort::SerialPortError error) {
  return error == QSerialPort::ReadError || error == QSerialPort::ResourceError ||
         error == QSerialPort::WriteError || error == QSerialPort::PermissionError;
}

}  // namespace rb::hw
