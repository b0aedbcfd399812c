#pragma once
// SIGINT (Ctrl-C), SIGTERM and SIGHUP as a Qt signal, so a process recording a test takes the
// same controlled stop as the operator's Stop (DESIGN.md 4). The handler only writes the signal
// number into a pipe (async-signal-safe); a QSocketNotifier on the thread that made the object
// reads it and emits stopRequested there. Reusable by every front end (record, the demo, the
// GUI's test owner). One instance at a time; the previous handlers come back on destruction.
#include <QObject>
#include <QSocketNotifier>
#include <memory>

namespace rb::hw {

class StopSignals : public QObject {
  Q_OBJECT
 public:
  explicit StopSignals(QObject* parent = nullptr);  // rb::Error when the pipe cannot be made
  ~StopSignals() override;
  int received() const { return first_; }  // the first signal number, 0 while none came
  // The shell's convention: 128 + the signal (SIGINT 130, SIGTERM 143, SIGHUP 129).
  static int exitCode(int signo) { return 128 + signo; }
  static QString describe(int signo);  // "SIGINT (Ctrl-C)", "SIGTERM", "SIGHUP"

 signals:
  void stopRequested(int signo, const QString& reason);  // reason: "stopped by SIGTERM"

 private:
  void onReadable();
  int fds_[2] = {-1, -1};
  std::unique_ptr<QSocketNotifier> notifier_;
  int first_ = 0;
};

}  // namespace rb::hw
