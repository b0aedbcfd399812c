#pragma once
// The demo's protocol: rendered from the session, signed with the lab's certificate (a
// self-signed test certificate is made on first use), verified, and recorded in the session.
#include <QString>

namespace rb::cli {

struct DemoProtocol {
  QString verdict;  // of the decision rule stated in the protocol
  bool selfSigned = false;
};

DemoProtocol writeDemoProtocol(const QString& sessionPath, const QString& pdfPath,
                               const QString& language);

}  // namespace rb::cli
