#include "demo/demo_protocol.h"

#include "dsp/error.h"
#include "report/protocol.h"

namespace rb::cli {
namespace {

QString verdictOf(const QString& conformity) {
  if (conformity == "conforms") return "pass";
  if (conformity == "does not conform") return "fail";
  return "inconclusive";
}

}  // namespace

DemoProtocol writeDemoProtocol(const QString& sessionPath, const QString& pdfPath,
                               const QString& language) {
  report::IssueOptions o;
  o.protocol.language = report::parseLanguage(language).value_or(report::Language::English);
  o.protocol.authorisedBy = "RollBench demo (no authorising person: simulated test)";
  o.sign = true;
  const auto issued = report::issueProtocol(sessionPath, pdfPath, o);
  const auto check = report::verifyPdf(pdfPath, report::CertificateStore(o.nssDirectory));
  if (!check.signatureValid || !check.coversWholeDocument)
    throw rb::Error("demo: the signed protocol " + pdfPath.toStdString() +
                    " does not verify: " + check.problems.join("; ").toStdString());
  return {verdictOf(issued.conformity), issued.selfSigned};
}

}  // namespace rb::cli
