#pragma once
// The stand over a serial port, speaking docs/stand-protocol.md (version 2). Commands are queued
// and sent one at a time, each with a tag its reply carries, so a late reply to a command that
// timed out is recognised and dropped (lateReply) instead of answering the next command. STOP and
// ESTOP go out at once, ahead of the queue, which they empty. '#' lines are feedback and events.
// The driver has no keep-alive of its own: the recorder polls STAT? while the run is healthy, so
// the stand's watchdog acts when the host is alive but broken. Closing the port of a stand that
// may be moving sends ESTOP first, and every byte is drained before the port closes.
// Settings: port, baud, command_timeout_ms.
#include <QSerialPort>
#include <QTimer>
#include <deque>
#include <functional>
#include <map>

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
  void readPending() override;
  void uploadProgram(const rb::program::StandProgram& p) override;
  void run() override;
  void stop() override;
  void emergencyStop() override;
  void setFeedbackRate(double hz) override;
  void requestStatus() override;

 private:
  using Reply = std::function<void(bool ok, const QString& line)>;
  struct Command {
    QByteArray line;
    Reply reply;
    bool urgent = false;  // STOP, ESTOP
    std::uint32_t tag = 0;
    double sent_s = 0.0;
  };
  // Queued; goes out when no other ordinary command waits for its reply.
  void send(const QByteArray& line, Reply reply = {});
  // STOP and ESTOP: out at once, and nothing queued before them goes out after them.
  void sendUrgent(const QByteArray& line, Reply reply = {});
  void transmit(Command c);
  void pump();
  bool mayBeMoving() const;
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
  std::deque<Command> queue_;
  std::vector<Command> inFlight_;  // at most one ordinary command, and any STOP/ESTOP
  std::map<std::uint32_t, QByteArray> timedOut_;  // recent commands that got no reply in time
  std::uint32_t nextTag_ = 1;
  QTimer timeoutTimer_{this};  // a child: it moves with the driver
  EnvelopeFit clockFit_{2048, 32};
  std::optional<std::uint32_t> lastSeq_;
  std::shared_ptr<FeedbackBlock> pending_;
  bool lost_ = false;
  double lastTime_ = -1e300;
};

}  // namespace rb::hw
