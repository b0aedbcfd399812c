#pragma once
// The stand over a serial port, speaking docs/stand-protocol.md. Commands are written as they
// come (pipelined, several may be in flight); each gets one reply line (OK, ERR,... or the
// query's answer), matched to the oldest command in flight; '#' lines are
// feedback and events. During a run the driver sends STAT? every 250 ms, which feeds the stand's
// 1 s watchdog. Settings: port, baud, command_timeout_ms.
#include <QSerialPort>
#include <QTimer>
#include <deque>
#include <functional>

#include "drivers/stand.h"
#include "frames/frame_reader.h"
#include "timing/envelope_fit.h"

namespace rb::hw {

class SerialStand : public Stand {
  Q_OBJECT
 public:
  explicit SerialStand(QObject* parent = nullptr);
  ~SerialStand() override;
  QString kind() const override { return "serial"; }
  SettingsSchema settingsSchema() const override;
  QString description() const override;

 public slots:
  void open() override;
  void close() override;
  void uploadProgram(const rb::program::StandProgram& p) override;
  void run() override;
  void stop() override;
  void emergencyStop() override;
  void setFeedbackRate(double hz) override;
  void requestStatus() override;

 private:
  using Reply = std::function<void(bool ok, const QString& line)>;
  struct InFlight {
    QByteArray line;
    Reply reply;
    double sent_s = 0.0;
  };
  // Writes at once; replies come back in order, one line per command.
  void send(const QByteArray& line, Reply reply = {});
  void onReadyRead();
  void onLine(std::string_view line, double arrival);
  void onFeedback(std::string_view line, double arrival);
  void onEvent(std::string_view line);
  void onReply(std::string_view line);
  void checkTimeouts();
  void onError(QSerialPort::SerialPortError error);
  void loseLink(const QString& reason);
  void simpleCommand(const QByteArray& line, StandState onSuccess);

  QSerialPort* port_ = nullptr;
  LineFramer framer_{65536};
  std::deque<InFlight> inFlight_;
  QTimer timeoutTimer_{this}, keepAlive_{this};  // children: they move with the driver
  EnvelopeFit clockFit_{2048, 32};
  std::optional<std::uint32_t> lastSeq_;
  std::shared_ptr<FeedbackBlock> pending_;
  bool lost_ = false;
  double lastTime_ = -1e300;
};

}  // namespace rb::hw
