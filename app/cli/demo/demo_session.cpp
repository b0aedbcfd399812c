#include "demo/demo_session.h"

#include <QDate>
#include <algorithm>

#include "json/program_json.h"
#include "session/session_writer.h"

namespace rb::cli {
namespace {

constexpr double kGapBetweenRuns_s = 1.0;

struct StreamIds {
  session::StreamId stand = 0, sensor = 0;
};

struct AppendedRun {
  session::RunId id = 0;
  double end_s = 0.0;  // the time line's end after this run
};

// Appends one run's samples, shifted by `offset`, as a completed run.
AppendedRun appendRun(session::SessionWriter& w, const StreamIds& ids, const RecordedRun& run,
                      double offset, session::RunKind kind, const QString& name,
                      const program::StandProgram& program) {
  const double runStart = offset + run.header.runStart_s;
  const auto id = w.beginRun(kind, name, json::programToJson(program), runStart);
  const auto [rt, rv] = referenceColumns(run, offset);
  const auto [dt, dv] = deviceColumns(run, offset);
  w.append(ids.stand, rt, rv);
  w.append(ids.sensor, dt, dv);
  double end = rt.empty() ? runStart : rt.back();
  if (!dt.empty()) end = std::max(end, dt.back());
  w.endRun(id, session::RunStatus::Completed, std::min(end, runStart + program.duration_s));
  return {id, end};
}

}  // namespace

session::SessionMetadata demoMetadata(double tolerance_deg, double linearityTolerance) {
  session::SessionMetadata m;
  m.device.type = "electronic inclinometer";
  m.device.manufacturer = "RollBench simulator";
  m.device.model = "SIM-INCL (paper-like preset)";
  m.device.serial = "DEMO-0001";
  m.device.firmware = "emulated";
  m.device.description = "Simulated two-axis electronic inclinometer, TSS1 output at 50 Hz";
  m.device.condition = "simulated item, no physical condition";
  m.device.receivedDate = QDate::currentDate().toString(Qt::ISODate);
  m.device.tolerance_deg = tolerance_deg;
  m.device.workingBand = dsp::Band{0.03, 0.5};
  m.device.linearityTolerance = linearityTolerance;
  m.operatorName = "RollBench demo";
  m.customer = {"Demo customer", "Example Street 1, Example City", ""};
  m.lab = {"RollBench demonstration laboratory", "Simulated lab, no address", ""};
  m.testSite = "rollbench-devsim pseudo-terminals on this computer";
  m.stand = {
      "RollBench emulated roll stand", "EMU-STAND-1", "none (emulated stand)", "", "", "", 0.005};
  m.environment.notes = "simulation; no physical environment";
  m.profile = "demo: LMG1903 roll spectrum, paper linearity grid, 15 min dynamic run";
  return m;
}

WrittenSession writeDemoSession(const QString& path, const session::SessionMetadata& metadata,
                                const DemoRecordings& r) {
  auto writer = session::SessionWriter::create(path, metadata);
  StreamIds ids;
  ids.stand = writer->addStream({"stand", session::StreamRole::Reference, "deg",
                                 "emulated stand feedback (serial)", kFeedbackRate_hz});
  ids.sensor = writer->addStream({"sensor", session::StreamRole::Device, "deg",
                                  "emulated inclinometer, TSS1 (serial)", kSensorRate_hz});
  double offset = 0.0;
  for (const auto& run : r.linearity) {
    const QString name =
        QString("linearity T=%1 s A=%2 deg").arg(run.point.period_s).arg(run.point.amplitude_deg);
    offset = appendRun(*writer, ids, run.recording, offset, session::RunKind::Linearity, name,
                       run.program)
                 .end_s +
             kGapBetweenRuns_s;
  }
  WrittenSession out;
  out.path = path;
  out.sessionId = writer->sessionId();
  out.dynamicRun = appendRun(*writer, ids, r.dynamic, offset, session::RunKind::Dynamic, "dynamic",
                             r.dynamicProgram)
                       .id;
  writer->close();
  return out;
}

}  // namespace rb::cli
