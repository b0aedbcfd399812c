#pragma once
// The complete simulated test of `rollbench-cli demo`: operating conditions from the real
// LMG1903 ship-roll record, a stand program, the linearity stage on the paper's grid, the
// dynamic-error run, the analysis, a session and a signed protocol — on the device emulator's
// pseudo-terminals through the real serial drivers, in accelerated time.
#include <QJsonObject>
#include <QString>
#include <functional>
#include <vector>

#include "demo/demo_plan.h"
#include "program/linearity.h"
#include "program/record_spectrum.h"
#include "program/synthesis.h"

namespace rb::cli {

struct DemoOptions {
  QString outDir;
  DemoPlan plan = DemoPlan::Quick;
  double speed = 20.0;                           // device time / wall time; 1 = real time
  QString language = "en";                       // of the protocol
  double tolerance_deg = 0.5;                    // the inclinometer's specified dynamic-error RMS
  double duration_s = 900.0;                     // the paper plan's dynamic run (about 15 minutes)
  std::vector<double> periods_s{3, 5, 7, 10};    // linearity grid (the paper's)
  std::vector<double> amplitudes_deg{2, 5, 10};  // quick plan: the multisines' peak angles
  double uncertaintyTolerance = kUncertaintyTolerance;  // quick plan: stop when U <= this x sigma
  double sensorCompression_deg = 0.0;  // the emulated sensor's gain compression (0: the preset's)
  double replay_s = 420.0;             // the field replay's length, ramps included (0: no replay)
};

// Stage 2 as planned and as run.
struct DynamicStageFacts {
  double period_s = 0.0;            // the program's period (paper: the whole steady part)
  std::size_t periods = 1;          // planned whole periods
  std::size_t analysedPeriods = 0;  // whole periods analysed (all of them unless stopped early)
  QString stopReason;               // the adaptive stop's, empty when the program ran to its end
};

struct DemoOutcome {
  QString sessionId, sessionPath, protocolPath;
  DemoPlan plan = DemoPlan::Quick;
  program::RecordSpectrum field;
  program::SynthesisResult program;
  program::LinearityTable linearity;
  DynamicStageFacts stage2;
  // Device time of runs, pre-roll, settling, ramps and stops: the sensor's test (stages 1 and 2:
  // the test plan's own stand time) and the stand's check against the field (the replay of the
  // field record, issue 15's validation).
  double testStandTime_s = 0.0, validationStandTime_s = 0.0;
  double totalStandTime_s() const { return testStandTime_s + validationStandTime_s; }
  QJsonObject dynamic;     // the stored analysis (rb::json::analysisToJson), revision 1
  QJsonObject validation;  // multisine, field replay and prediction with E_n (predict_report.h)
  QString verdict;         // "pass", "fail" or "inconclusive" (decision rule of the protocol)
  bool selfSignedCertificate = false;
  double wallTime_s = 0.0;
};

using DemoLog = std::function<void(const QString&)>;

// Throws rb::Error when a step fails; the session written so far is kept.
DemoOutcome runDemoScenario(const DemoOptions& options, const DemoLog& log);

// The bundled record: $ROLLBENCH_DATA_DIR, then <exe>/../share/rollbench/data, then the source
// tree.
QString demoRecordPath();

}  // namespace rb::cli
