#include "drivers/serial_link.h"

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

bool meansLinkLoss(QSerialPort::SerialPortError error) {
  return error == QSerialPort::ReadError || error == QSerialPort::ResourceError || error == QSerialPort::WriteError ||
         error == QSerialPort::PermissionError;
}

}  // namespace rb::hw
