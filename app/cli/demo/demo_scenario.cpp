#include "demo/demo_scenario.h"

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFileInfo>
#include <algorithm>
#include <cmath>
#include <limits>

#include "demo/demo_dynamic.h"
#include "demo/demo_linearity.h"
#include "demo/demo_protocol.h"
#include "demo/demo_session.h"
#include "dsp/error.h"
#include "emulator/device_emulator.h"
#include "io/csv_reader.h"
#include "json/linearity_json.h"
#include "predict_report.h"
#include "program/waveform_program.h"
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

// The quick plan's stage 2 program: kMaxDynamicPeriods whole periods of the period the target's
// resolution asks for (dynamicPeriod_s).
program::SynthesisResult quickProgram(const program::RecordSpectrum& field,
                                      const program::StandLimits& limits, DynamicStageFacts& stage,
                                      const DemoLog& log) {
  stage.period_s = dynamicPeriod_s(field);
  stage.periods = kMaxDynamicPeriods;
  auto result = repeatedProgram(field, limits, stage.period_s, stage.periods);
  result.program.description = "multisine from the LMG1903 roll spectrum, whole periods";
  const auto& f = result.program.fidelity;
  log(QCoreApplication::translate("rb::cli::Demo",
                                  "Stand program: %1 harmonics on a %2 s period (95 % band "
                                  "%3-%4 Hz), up to %5 periods, crest factor %6, band error <= "
                                  "%7 dB")
          .arg(result.program.harmonics.size())
          .arg(stage.period_s)
          .arg(field.varianceBand.low_hz, 0, 'f', 4)
          .arg(field.varianceBand.high_hz, 0, 'f', 4)
          .arg(stage.periods)
          .arg(f.crestFactor, 0, 'f', 2)
          .arg(f.bandErrorDbMax, 0, 'f', 2));
  return result;
}

std::vector<LinearityRun> harmonicStage(hw::TestLifecycle& test, const hw::DeviceEmulator& emulator,
                                        const DemoOptions& o, const program::StandLimits& limits,
                                        const DemoLog& log) {
  std::vector<LinearityRun> runs;
  for (double a : o.amplitudes_deg) {
    for (double t : o.periods_s) {
      LinearityRun run;
      run.program = linearityProgram(t, a, limits);
      run.program.description = QString("linearity T=%1 s A=%2 deg").arg(t).arg(a).toStdString();
      const QString name = QString("linearity T=%1 s A=%2 deg").arg(t).arg(a);
      run.recording = recordOnEmulator(test, emulator, run.program, o.speed, "tss1",
                                       session::RunKind::Linearity, name);
      const auto point = fitLinearityRun(run.recording, run.program, t, a, kLinearityTolerance);
      log(QString("Linearity T = %1 s, A = %2 deg: K = %3, phase %4 deg (%5 + %6 samples)")
              .arg(t, 4)
              .arg(a, 4)
              .arg(point.gain, 0, 'f', 4)
              .arg(point.phase_deg, 0, 'f', 2)
              .arg(run.recording.reference.size())
              .arg(run.recording.device.size()));
      run.points = {point};
      runs.push_back(std::move(run));
    }
  }
  return runs;
}

// One multisine per level (its peak angle), each carrying every period of the grid.
std::vector<LinearityRun> multisineStage(hw::TestLifecycle& test,
                                         const hw::DeviceEmulator& emulator, const DemoOptions& o,
                                         const program::StandLimits& limits, const DemoLog& log) {
  std::vector<LinearityRun> runs;
  for (double peak : o.amplitudes_deg) {
    LinearityRun run;
    run.program = multisineLinearityProgram(o.periods_s, peak, limits);
    const QString name = QString("linearity multisine peak %1 deg").arg(peak);
    run.program.description = name.toStdString();
    run.recording = recordOnEmulator(test, emulator, run.program, o.speed, "tss1",
                                     session::RunKind::Linearity, name);
    run.points = fitMultisineRun(run.recording, run.program, o.periods_s, kLinearityTolerance);
    for (const auto& p : run.points)
      log(QCoreApplication::translate("rb::cli::Demo",
                                      "Linearity multisine, peak %1 deg: T = %2 s, A = %3 deg: "
                                      "K = %4 +- %5, phase %6 deg")
              .arg(peak, 4)
              .arg(p.period_s, 0, 'f', 3)
              .arg(p.amplitude_deg, 0, 'f', 3)
              .arg(p.gain, 0, 'f', 4)
              .arg(p.uGain, 0, 'f', 4)
              .arg(p.phase_deg, 0, 'f', 2));
    runs.push_back(std::move(run));
  }
  return runs;
}

// The options the session's analysis will use (session::reanalyze): the working band, and the
// stand's calibration as the reference standard.
dsp::AnalysisOptions analysisOptions(const session::SessionMetadata& metadata) {
  dsp::AnalysisOptions a;
  a.workingBand = metadata.device.workingBand;
  a.referenceUncertainty_deg = metadata.stand.encoderUncertainty_deg;
  return a;
}

// Stage 2: the paper's 15-min run, or the quick plan's whole periods with the adaptive stop.
RecordedRun dynamicStage(hw::TestLifecycle& test, const hw::DeviceEmulator& emulator,
                         const DemoOptions& o, DemoOutcome& out,
                         const dsp::AnalysisOptions& analysis, const DemoLog& log) {
  const auto& program = out.program.program;
  auto& stage = out.stage2;
  if (o.plan == DemoPlan::Paper) {
    log(QString("Dynamic run: %1 s of the program ...").arg(o.duration_s));
    stage.analysedPeriods = 1;
    return recordOnEmulator(test, emulator, program, o.speed, "tss1", session::RunKind::Dynamic,
                            "dynamic");
  }
  log(QCoreApplication::translate("rb::cli::Demo",
                                  "Dynamic run: up to %1 periods of %2 s, stopping at the first "
                                  "whole period where U(sigma) <= %3 % of sigma ...")
          .arg(stage.periods)
          .arg(stage.period_s)
          .arg(100.0 * o.uncertaintyTolerance, 0, 'g', 3));
  PeriodBoundaryStop stop(program, stage.period_s, stage.periods, analysis, o.uncertaintyTolerance,
                          log);
  auto run = recordOnEmulator(test, emulator, program, o.speed, "tss1", session::RunKind::Dynamic,
                              "dynamic", [&](const RecordedRun& live) { return stop(live); });
  stage.analysedPeriods = stop.stoppedAfter() > 0 ? stop.stoppedAfter() : stage.periods;
  if (stop.stoppedAfter() > 0) stage.stopReason = run.result.reason;
  return run;
}

// RMS roll rate of samples [first, last) of a record, by differences.
double rateRms(const dsp::TimedSeries& s, std::size_t first, std::size_t last) {
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t i = first + 1; i < last; ++i, ++n) {
    const double rate = (s.value[i] - s.value[i - 1]) / (s.time_s[i] - s.time_s[i - 1]);
    sum += rate * rate;
  }
  return n > 0 ? std::sqrt(sum / static_cast<double>(n)) : 0.0;
}

// The duration_s of the record (10 s steps) whose RMS roll rate is nearest the whole record's:
// the dynamic error goes mostly with the rate, so the replay then meets the same sea as the
// multisine synthesised from the whole record's spectrum (the record's first minutes are calmer).
dsp::TimedSeries representativeWindow(const dsp::TimedSeries& s, double duration_s) {
  const double whole = rateRms(s, 0, s.size());
  const double t0 = s.time_s.front(), end = s.time_s.back();
  double best = 0, bestGap = std::numeric_limits<double>::infinity();
  for (double start = t0; start + duration_s <= end; start += 10.0) {
    const auto b = std::lower_bound(s.time_s.begin(), s.time_s.end(), start) - s.time_s.begin();
    const auto e =
        std::lower_bound(s.time_s.begin(), s.time_s.end(), start + duration_s) - s.time_s.begin();
    const double gap = std::fabs(rateRms(s, b, e) - whole);
    if (gap < bestGap) bestGap = gap, best = start;
  }
  dsp::TimedSeries out;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.time_s[i] >= best && s.time_s[i] <= best + duration_s)
      out.time_s.push_back(s.time_s[i] - best), out.value.push_back(s.value[i]);
  return out;
}

// The field replay: the LMG1903 record itself as a waveform program (time-waveform replication),
// replay_s seconds of it as rough as the whole, on the same stand and sensor as the multisine.
RecordedRun replayStage(hw::TestLifecycle& test, const hw::DeviceEmulator& emulator,
                        const DemoOptions& o, const program::StandLimits& limits,
                        const DemoLog& log) {
  io::CsvOptions csv;
  csv.valueColumn = "roll_deg";
  const auto record = io::readAngleRecord(demoRecordPath().toStdString(), csv);
  const auto window = representativeWindow(record.series, o.replay_s);
  program::WaveformOptions w;
  auto replay = program::makeWaveformProgram(window, limits, w);
  replay.description = "field replay of the LMG1903 roll record";
  log(QCoreApplication::translate("rb::cli::Demo", "Field replay: %1 s of the LMG1903 record ...")
          .arg(o.replay_s));
  return recordOnEmulator(test, emulator, replay, o.speed, "tss1", session::RunKind::Trial,
                          "field replay");
}

QString outputPath(const DemoOptions& o, const QString& id, const char* suffix) {
  return QDir(o.outDir).filePath(id + suffix);
}

// Creates the test's session and waits for it; returns its id.
QString openSession(hw::TestLifecycle& test, const QString& path,
                    const session::SessionMetadata& metadata) {
  QEventLoop loop;
  QString id, failure;
  QObject::connect(&test.session(), &hw::SessionStore::created, &loop,
                   [&](const QString&, const QString& sessionId) {
                     id = sessionId;
                     loop.quit();
                   });
  QObject::connect(&test.session(), &hw::SessionStore::failed, &loop, [&](const QString& why) {
    failure = why;
    loop.quit();
  });
  test.session().create(path, metadata);
  loop.exec();
  if (!failure.isEmpty()) throw rb::Error("demo: " + failure.toStdString());
  return id;
}

// Seals the test's session and waits for it.
void closeSession(hw::TestLifecycle& test) {
  QEventLoop loop;
  QObject::connect(&test.session(), &hw::SessionStore::closed, &loop, &QEventLoop::quit);
  test.session().close();
  loop.exec();
  if (test.session().hasFailed()) throw rb::Error("demo: the session file failed");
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
  out.plan = o.plan;
  out.field = fieldSpectrum(log);

  hw::EmulatorOptions emu;
  emu.speed = o.speed;
  emu.sensorRate_hz = kSensorRate_hz;
  emu.sensorFormat = hw::SensorFormat::Tss1;
  emu.sensorPreset = "paper-inclinometer";
  emu.sensorCompression_deg = o.sensorCompression_deg;
  hw::DeviceEmulator emulator(emu);
  emulator.start();
  log(QString("Emulator: stand on %1, inclinometer (TSS1, 50 Hz) on %2, %3x real time")
          .arg(emulator.standPath(), emulator.sensorPath())
          .arg(o.speed));

  if (o.plan == DemoPlan::Paper) {
    out.program = standProgram(out.field, emu.limits, o.duration_s, log);
    out.stage2.period_s = program::steadyPeriod(out.program.program);
  } else {
    out.program = quickProgram(out.field, emu.limits, out.stage2, log);
  }
  auto metadata = demoMetadata(o.tolerance_deg, kLinearityTolerance);
  if (o.sensorCompression_deg > 0)
    metadata.device.model = QString("SIM-INCL (paper-like preset, gain compression X = %1 deg)")
                                .arg(o.sensorCompression_deg);
  metadata.profile = o.plan == DemoPlan::Paper
                         ? "demo, paper plan: LMG1903 roll spectrum, paper linearity grid, 15 min "
                           "dynamic run"
                         : "demo, quick plan: LMG1903 roll spectrum, three linearity multisines, "
                           "whole-period dynamic run with an adaptive stop on U(sigma)";
  const QString tmpPath = QDir(o.outDir).filePath("demo-in-progress.rbsession");
  QFile::remove(tmpPath);
  hw::TestLifecycle test;
  out.sessionId = openSession(test, tmpPath, metadata);
  const auto linearity = o.plan == DemoPlan::Paper
                             ? harmonicStage(test, emulator, o, emu.limits, log)
                             : multisineStage(test, emulator, o, emu.limits, log);
  std::vector<program::LinearityPoint> points;
  for (const auto& r : linearity) {
    points.insert(points.end(), r.points.begin(), r.points.end());
    out.testStandTime_s += standTime_s(r.recording);
  }
  out.linearity = program::makeLinearityTable(points, kLinearityTolerance);

  const auto dynamic = dynamicStage(test, emulator, o, out, analysisOptions(metadata), log);
  out.testStandTime_s += standTime_s(dynamic);
  std::optional<RecordedRun> replay;
  if (o.replay_s > 0) {
    replay = replayStage(test, emulator, o, emu.limits, log);
    out.validationStandTime_s = standTime_s(*replay);
  }
  emulator.stopEmulation();
  closeSession(test);
  if (!dynamic.runId) throw rb::Error("demo: the dynamic run is not in the session");
  const qint64 dynamicRun = *dynamic.runId;
  out.sessionPath = outputPath(o, out.sessionId, ".rbsession");
  QFile::remove(out.sessionPath);
  if (!QFile::rename(tmpPath, out.sessionPath))
    throw rb::Error("demo: cannot move the session to " + out.sessionPath.toStdString());

  session::DynamicParameters parameters;
  parameters.analysis.workingBand = metadata.device.workingBand;
  // An adaptive stop's whole periods, not the stand's stop ramp after them.
  if (!out.stage2.stopReason.isEmpty())
    parameters.steadyUntil_s =
        static_cast<double>(out.stage2.analysedPeriods) * out.stage2.period_s;
  out.dynamic = session::reanalyze(out.sessionPath, dynamicRun, parameters, "demo",
                                   "analysis after recording")
                    .result;
  if (replay) {
    if (!replay->runId) throw rb::Error("demo: the field replay run is not in the session");
    session::DynamicParameters replayParameters;
    replayParameters.analysis.workingBand = metadata.device.workingBand;
    session::reanalyze(out.sessionPath, *replay->runId, replayParameters, "demo",
                       "analysis of the field replay");
  }
  {
    auto writer = session::SessionWriter::openForAppend(out.sessionPath);
    session::NewAnalysis lin;
    lin.runId = dynamicRun;
    lin.kind = "linearity";
    lin.reason = o.plan == DemoPlan::Paper
                     ? "stage 1: harmonic runs on the paper's grid"
                     : "stage 1: one multisine per amplitude level carrying the grid's periods";
    lin.referenceStream = "stand";
    lin.deviceStream = "sensor";
    lin.result = json::linearityTableToJson(out.linearity);
    writer->storeAnalysis(lin);
    writer->close();
  }

  if (replay) {
    const auto v = validateSession(out.sessionPath, dynamicRun, *replay->runId, std::nullopt);
    out.validation = validationJson(v);
    storeValidation(out.sessionPath, v, "demo");
    log(QCoreApplication::translate("rb::cli::Demo",
                                    "Stand against field: multisine %1 deg (U %2), field replay %3 "
                                    "deg (U %4), predicted %5 deg (U %6); E_n %7, %8, %9")
            .arg(v.multisine_deg, 0, 'f', 4)
            .arg(v.multisineU_deg, 0, 'f', 4)
            .arg(v.replay_deg, 0, 'f', 4)
            .arg(v.replayU_deg, 0, 'f', 4)
            .arg(v.prediction.prediction.predictedRms_deg, 0, 'f', 4)
            .arg(v.prediction.prediction.uncertainty.expanded_deg, 0, 'f', 4)
            .arg(v.enMultisineReplay, 0, 'f', 2)
            .arg(v.enPredictionReplay, 0, 'f', 2)
            .arg(v.enPredictionMultisine, 0, 'f', 2));
  }
  out.protocolPath = outputPath(o, out.sessionId, ".pdf");
  const auto protocol = writeDemoProtocol(out.sessionPath, out.protocolPath, o.language);
  out.verdict = protocol.verdict;
  out.selfSignedCertificate = protocol.selfSigned;
  out.wallTime_s = static_cast<double>(clock.elapsed()) / 1000.0;
  return out;
}

}  // namespace rb::cli
