#pragma once
// The lab's signatures a session carries (report/evidence.h), as the browser's and the session
// view's Verify show them: one line each, or one saying that it carries none.
#include <QStringList>

#include "report/evidence.h"

namespace rb::ui {

// `allHold` is set false when a signature does not hold (an unsigned session leaves it as is).
QStringList sessionSignatureLines(const session::SessionReader& reader,
                                  const report::CertificateStore& nss, bool* allHold);

}  // namespace rb::ui
