#include "demo/demo_scenario.h"

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>

#include "demo/demo_protocol.h"
#include "demo/demo_session.h"
#include "dsp/error.h"
#include "emulator/device_emulator.h"
#include "io/csv_reader.h"
#include "json/linearity_json.h"
#include "session/session_review.h"
#include "session/session_writer.h"

namespace rb::cli {
namespace {

constexpr double kLinearityTolerance = 0.01;  // |K - 1|, the paper's inclinometer: 0.990-0.998

program::RecordSpectrum fieldSpectrum(const DemoLog& log) {
  io::CsvOptions csv;
  csv.valueColumn = "roll_deg";
  const auto record = io::readAngleRecord(demoRecordPath().toStdString(), csv);
  auto spectrum = program::analyzeRecordSpectrum(record.series);
  log(QString("Operating conditions: %1 (%2 s at %3 Hz): significant roll %4 deg, peak period %5 s")
          .arg(QString::fromStdString(record.source))
          .arg(spectrum.duration_s, 0, 'f', 0)
          .arg(spectrum.sampleRate_hz, 0, 'g', 4)
          .arg(spectrum.significantAmplitude_deg, 0, 'f', 2)
          .arg(spectrum.peakPeriod_s, 0, 'f', 1));
  return spectrum;
}

program::SynthesisResult standProgram(const program::RecordSpectrum& field,
                                      const program::StandLimits& limits, double duration_s,
                                      const DemoLog& log) {
  program::SynthesisOptions o;
  o.duration_s = duration_s;
  auto result = program::synthesizeProgram(field.psd, limits, o);
  result.program.description = "multisine from the LMG1903 roll spectrum";
  const auto& f = result.program.fidelity;
  log(QString("Stand program: %1 harmonics over %2 s, crest factor %3, band error <= %4 dB%5")
          .arg(result.program.harmonics.size())
          .arg(duration_s)
          .arg(f.crestFactor, 0, 'f', 2)
          .arg(f.bandErrorDbMax, 0, 'f', 2)
          .arg(f.scaled ? " (scaled to the limits)" : ""));
  return result;
}

std::vector<LinearityRun> linearityStage(const hw::DeviceEmulator& emulator, const DemoOptions& o,
                                         const program::StandLimits& limits, const DemoLog& log) {
  std::vector<LinearityRun> runs;
  for (double a : o.amplitudes_deg) {
    for (double t : o.periods_s) {
      LinearityRun run;
      run.program = linearityProgram(t, a, limits);
      run.program.description = QString("linearity T=%1 s A=%2 deg").arg(t).arg(a).toStdString();
      run.recording = recordOnEmulator(emulator, run.program, o.speed, "tss1");
      run.point = fitLinearityRun(run.recording, run.program, t, a, kLinearityTolerance);
      log(QString("Linearity T = %1 s, A = %2 deg: K = %3, phase %4 deg (%5 + %6 samples)")
              .arg(t, 4)
              .arg(a, 4)
              .arg(run.point.gain, 0, 'f', 4)
              .arg(run.point.phase_deg, 0, 'f', 2)
              .arg(run.recording.reference.size())
              .arg(run.recording.device.size()));
      runs.push_back(std::move(run));
    }
  }
  return runs;
}

QString outputPath(const DemoOptions& o, const QString& id, const char* suffix) {
  return QDir(o.outDir).filePath(id + suffix);
}

}  // namespace

QString demoRecordPath() {
  const QString name = "LMG1903_seapath_roll.csv";
  QStringList dirs;
  if (qEnvironmentVariableIsSet("ROLLBENCH_DATA_DIR"))
    dirs << qEnvironmentVariable("ROLLBENCH_DATA_DIR");
  dirs << QCoreApplication::applicationDirPath() + "/../share/rollbench/data"
       << QStringLiteral(ROLLBENCH_SOURCE_DATA_DIR);
  for (const auto& d : dirs)
    if (QFileInfo::exists(d + "/" + name)) return QDir(d).filePath(name);
  throw rb::Error("demo: the ship-roll record " + name.toStdString() +
                  " is not installed (looked in " + dirs.join(", ").toStdString() + ")");
}

DemoOutcome runDemoScenario(const DemoOptions& o, const DemoLog& log) {
  QElapsedTimer clock;
  clock.start();
  if (!QDir().mkpath(o.outDir)) throw rb::Error("demo: cannot create " + o.outDir.toStdString());
  DemoOutcome out;
  out.field = fieldSpectrum(log);

  hw::EmulatorOptions emu;
  emu.speed = o.speed;
  emu.sensorRate_hz = kSensorRate_hz;
  emu.sensorFormat = hw::SensorFormat::Tss1;
  emu.sensorPreset = "paper-inclinometer";
  hw::DeviceEmulator emulator(emu);
  emulator.start();
  log(QString("Emulator: stand on %1, inclinometer (TSS1, 50 Hz) on %2, %3x real time")
          .arg(emulator.standPath(), emulator.sensorPath())
          .arg(o.speed));

  out.program = standProgram(out.field, emu.limits, o.duration_s, log);
  DemoRecordings recordings;
  recordings.linearity = linearityStage(emulator, o, emu.limits, log);
  std::vector<program::LinearityPoint> points;
  for (const auto& r : recordings.linearity) points.push_back(r.point);
  out.linearity = program::makeLinearityTable(points, kLinearityTolerance);

  log(QString("Dynamic run: %1 s of the program ...").arg(o.duration_s));
  recordings.dynamicProgram = out.program.program;
  recordings.dynamic = recordOnEmulator(emulator, out.program.program, o.speed, "tss1");
  emulator.stopEmulation();

  const auto metadata = demoMetadata(o.tolerance_deg, kLinearityTolerance);
  const QString tmpPath = QDir(o.outDir).filePath("demo-in-progress.rbsession");
  QFile::remove(tmpPath);
  const auto written = writeDemoSession(tmpPath, metadata, recordings);
  out.sessionId = written.sessionId;
  out.sessionPath = outputPath(o, written.sessionId, ".rbsession");
  QFile::remove(out.sessionPath);
  if (!QFile::rename(tmpPath, out.sessionPath))
    throw rb::Error("demo: cannot move the session to " + out.sessionPath.toStdString());

  session::DynamicParameters parameters;
  parameters.analysis.workingBand = metadata.device.workingBand;
  out.dynamic = session::reanalyze(out.sessionPath, written.dynamicRun, parameters, "demo",
                                   "analysis after recording")
                    .result;
  {
    auto writer = session::SessionWriter::openForAppend(out.sessionPath);
    session::NewAnalysis lin;
    lin.runId = written.dynamicRun;
    lin.kind = "linearity";
    lin.reason = "stage 1: harmonic runs on the paper's grid";
    lin.referenceStream = "stand";
    lin.deviceStream = "sensor";
    lin.result = json::linearityTableToJson(out.linearity);
    writer->storeAnalysis(lin);
    writer->close();
  }

  out.protocolPath = outputPath(o, written.sessionId, ".pdf");
  const auto protocol = writeDemoProtocol(out.sessionPath, out.protocolPath, o.language);
  out.verdict = protocol.verdict;
  out.selfSignedCertificate = protocol.selfSigned;
  out.wallTime_s = static_cast<double>(clock.elapsed()) / 1000.0;
  return out;
}

}  // namespace rb::cli
