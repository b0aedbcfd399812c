#pragma once
// The demo's session: one .rbsession holding the stand feedback ("stand", the reference) and the
// sensor ("sensor", the device) of every run on one time line, the runs as windows of it with
// their programs, the dynamic analysis (revision 1) and the linearity table.
#include <QString>
#include <vector>

#include "demo/demo_linearity.h"
#include "program/synthesis.h"
#include "session/session_types.h"

namespace rb::cli {

struct DemoRecordings {
  std::vector<LinearityRun> linearity;
  program::StandProgram dynamicProgram;
  RecordedRun dynamic;
};

struct WrittenSession {
  QString path, sessionId;
  qint64 dynamicRun = 0;
};

session::SessionMetadata demoMetadata(double tolerance_deg, double linearityTolerance);

// Writes the file (which must not exist) and closes it. Sample times are device seconds: each
// run's recording time, shifted so that the runs follow each other on one time line.
WrittenSession writeDemoSession(const QString& path, const session::SessionMetadata& metadata,
                                const DemoRecordings& recordings);

}  // namespace rb::cli
