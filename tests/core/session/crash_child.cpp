// Test helper for tst_session_crash, tst_session_live and tst_cli_session: records two 1 kHz
// streams into a new session in real time (a block of 5 samples every 5 ms) and prints
// "appended <last host time>" after every append, until it is killed or SECONDS (default 60)
// have been recorded; then it ends the run as completed and closes the session. Data time is
// k / 1000 s, so the commit policy sees the same data each run.
#include <QElapsedTimer>
#include <QThread>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "session/session_writer.h"

int main(int argc, char** argv) {
  if (argc != 2 && argc != 3) {
    std::fprintf(stderr, "usage: session_crash_child SESSION.rbsession [SECONDS]\n");
    return 2;
  }
  const long samples = argc == 3 ? std::lround(std::atof(argv[2]) * 1000) : 60000;
  using namespace rb::session;
  SessionMetadata meta;
  meta.device.serial = QStringLiteral("CRASH-1");
  auto writer = SessionWriter::create(QString::fromLocal8Bit(argv[1]), meta);
  const StreamId stand =
      writer->addStream({"stand", StreamRole::Reference, "deg", "crash child", 1000});
  const StreamId sensor =
      writer->addStream({"sensor", StreamRole::Device, "deg", "crash child", 1000});
  const RunId run = writer->beginRun(RunKind::Dynamic, "dynamic", {}, 0.0);
  std::printf("ready\n");
  std::fflush(stdout);
  QElapsedTimer clock;
  clock.start();
  constexpr int kBlock = 5;
  std::vector<double> t(kBlock), x(kBlock), y(kBlock);
  for (long k = 0; k < samples; k += kBlock) {
    for (int i = 0; i < kBlock; ++i) {
      t[i] = (k + i + 1) / 1000.0;
      x[i] = 5.0 * std::sin(2 * M_PI * t[i] / 8.0);
      y[i] = x[i] + 0.01 * std::cos(2 * M_PI * 3.0 * t[i]);
    }
    writer->append(stand, t, x);
    writer->append(sensor, t, y);
    std::printf("appended %.3f\n", t.back());
    std::fflush(stdout);
    const qint64 due_ms = k + kBlock;  // one sample per ms of wall time
    while (clock.elapsed() < due_ms) QThread::usleep(500);
  }
  writer->endRun(run, RunStatus::Completed, t.back());
  writer->close();
  std::printf("closed%s\n", writer->failed() ? " with a failure" : "");
  return writer->failed() ? 1 : 0;
}
