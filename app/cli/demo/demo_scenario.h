#pragma once
// The complete simulated test of `rollbench-cli demo`: operating conditions from the real
// LMG1903 ship-roll record, a stand program, the linearity stage on the paper's grid, the
// dynamic-error run, the analysis, a session and a signed protocol — on the device emulator's
// pseudo-terminals through the real serial drivers, in accelerated time.
#include <QJsonObject>
#include <QString>
#include <functional>
#include <vector>

#include "program/linearity.h"
#include "program/record_spectrum.h"
#include "program/synthesis.h"

namespace rb::cli {

struct DemoOptions {
  QString outDir;
  double speed = 20.0;                         // device time / wall time; 1 = real time
  QString language = "en";                     // of the protocol
  double tolerance_deg = 0.5;                  // the inclinometer's specified dynamic-error RMS
  double duration_s = 900.0;                   // the dynamic run (the paper: about 15 minutes)
  std::vector<double> periods_s{3, 5, 7, 10};  // linearity grid (the paper's)
  std::vector<double> amplitudes_deg{2, 5, 10};
};

struct DemoOutcome {
  QString sessionId, sessionPath, protocolPath;
  program::RecordSpectrum field;
  program::SynthesisResult program;
  program::LinearityTable linearity;
  QJsonObject dynamic;  // the stored analysis (rb::json::analysisToJson), revision 1
  QString verdict;      // "pass", "fail" or "inconclusive" (decision rule of the protocol)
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
