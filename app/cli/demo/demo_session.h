#pragma once
// The demo's session: one .rbsession recorded live by the test's owner, holding the stand
// feedback ("stand", the reference) and the sensor ("sensor", the device) of every run on one
// time line, the runs as windows of it with their programs, the dynamic analysis (revision 1)
// and the linearity table. Its metadata:
#include "session/session_types.h"

namespace rb::cli {

session::SessionMetadata demoMetadata(double tolerance_deg, double linearityTolerance);

}  // namespace rb::cli
