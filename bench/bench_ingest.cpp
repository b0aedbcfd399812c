// bench_ingest: sustained ingest of a 1 kHz sensor plus 1 kHz stand feedback over pseudo-terminals
// (the emulator on the main thread, the QSerialPort drivers on their own thread as in the
// recorder), and the frame parsers alone. Counters: cpu_share of the driver thread, frames lost.
#include <benchmark/benchmark.h>
#include <time.h>

#include <QCoreApplication>
#include <QThread>
#include <QTimer>
#include <algorithm>

#include "drivers/serial_sensor.h"
#include "drivers/serial_stand.h"
#include "emulator/device_emulator.h"
#include "frames/frame_encoder.h"
#include "frames/frame_reader.h"

using namespace rb::hw;

namespace {

double threadCpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + ts.tv_nsec * 1e-9;
}

void parseFormat(benchmark::State& state, SensorFormat format) {
  std::string stream;
  for (int i = 0; i < 10000; ++i) {
    SensorFrame f;
    f.roll_deg = 10 * std::sin(i * 0.01), f.pitch_deg = 3 * std::cos(i * 0.013);
    stream += encodeSensorFrame(f, {format, {}, false}, i * 0.001);
  }
  ParserOptions o;
  o.format = format;
  std::size_t frames = 0;
  for (auto _ : state) {
    FrameReader reader(o);
    reader.feed(stream, [&](const SensorFrame&, std::size_t) { ++frames; });
  }
  state.SetItemsProcessed(static_cast<int64_t>(frames));
}

void BM_ParseTss1(benchmark::State& s) {
  parseFormat(s, SensorFormat::Tss1);
}
void BM_ParsePsxn23(benchmark::State& s) {
  parseFormat(s, SensorFormat::Psxn23);
}
BENCHMARK(BM_ParseTss1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ParsePsxn23)->Unit(benchmark::kMicrosecond);

bool contiguousIn(const std::vector<double>& sent, const std::vector<double>& got) {
  if (got.empty()) return false;
  for (std::size_t k = 0; k + got.size() <= sent.size(); ++k)
    if (std::equal(got.begin(), got.end(), sent.begin() + static_cast<long>(k))) return true;
  return false;
}

// range(0) = speed: the devices run that much faster, so each stream carries 1000 x speed frames/s.
void BM_PtyIngest(benchmark::State& state) {
  const double speed = static_cast<double>(state.range(0));
  for (auto _ : state) {
    EmulatorOptions o;
    o.speed = speed;
    o.sensorRate_hz = 1000;
    o.keepSent = true;
    DeviceEmulator emulator(o);
    emulator.start();
    QThread thread;
    auto* sensor = new SerialSensor;
    auto* stand = new SerialStand;
    sensor->setSettings(
        {{"port", emulator.sensorPath()}, {"rate", 1000 * speed}, {"baud", "921600"}});
    stand->setSettings({{"port", emulator.standPath()}, {"baud", "921600"}});
    sensor->moveToThread(&thread);
    stand->moveToThread(&thread);
    std::vector<double> roll;
    std::uint64_t feedback = 0, gaps = 0;
    QObject::connect(sensor, &AngleSensor::samplesReady, qApp, [&](const SensorBlockPtr& b) {
      for (const auto& s : b->samples) roll.push_back(s.roll_deg);
    });
    QObject::connect(stand, &Stand::feedbackReady, qApp, [&](const FeedbackBlockPtr& b) {
      feedback += b->samples.size();
      gaps += b->seqGaps;
    });
    double cpu0 = 0, cpu1 = 0;
    thread.start();
    QMetaObject::invokeMethod(
        stand,
        [&] {
          cpu0 = threadCpu_s();
          stand->open();
          sensor->open();
          stand->setFeedbackRate(1000);
        },
        Qt::BlockingQueuedConnection);
    QTimer::singleShot(3000, qApp, [&] {
      QMetaObject::invokeMethod(
          stand, [&] { stand->setFeedbackRate(0); }, Qt::BlockingQueuedConnection);
      QTimer::singleShot(300, qApp, &QCoreApplication::quit);
    });
    QCoreApplication::exec();
    QMetaObject::invokeMethod(
        stand,
        [&] {
          cpu1 = threadCpu_s();
          sensor->close();
          stand->close();
          delete sensor;
          delete stand;
        },
        Qt::BlockingQueuedConnection);
    thread.quit();
    thread.wait();
    const auto& st = emulator.stats();
    state.counters["cpu_share"] = (cpu1 - cpu0) / 3.3;
    state.counters["frames_per_s"] = (roll.size() + feedback) / 3.0;
    state.counters["sensor_ok"] = contiguousIn(st.sensorSent, roll) ? 1 : 0;
    state.counters["feedback_lost"] = static_cast<double>(st.feedbackLines - feedback + gaps);
    state.counters["overruns"] = static_cast<double>(st.overruns);
  }
}
BENCHMARK(BM_PtyIngest)
    ->Arg(1)
    ->Arg(4)
    ->Arg(8)
    ->Arg(16)
    ->Arg(32)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  qRegisterMetaType<SensorBlockPtr>();
  qRegisterMetaType<FeedbackBlockPtr>();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
