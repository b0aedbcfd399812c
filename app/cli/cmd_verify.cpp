// rollbench-cli verify: the embedded signature of a protocol PDF and, with --session, that the
// session's data is the data the protocol was computed from; non-zero exit when either fails.
#include <QJsonArray>
#include <cstdio>

#include "command_line.h"
#include "commands.h"
#include "report/evidence.h"
#include "report/signing.h"

namespace rb::cli {
namespace {

const char* kSynopsis =
    "rollbench-cli verify FILE.pdf [--session S.rbsession] [--nss DIR] [--no-cert-check] [--json]";

// The protocol's records against the session; problems go into `problems`.
QJsonObject checkSession(const QString& pdf, const QString& sessionPath, QStringList& problems) {
  const auto stated = report::readProtocolRecords(pdf);
  if (!stated) {
    problems << report::dataDiffersText() +
                    ": the protocol names no session data (made before RollBench recorded it)";
    return {{"ok", false}};
  }
  const session::SessionReader reader(sessionPath);  // unreadable: SessionError, exit 2
  const auto match = report::matchSession(*stated, reader);
  if (!match.ok()) problems << match.reason;
  return {{"ok", match.ok()},
          {"session", sessionPath},
          {"session_id", reader.metadata().sessionId},
          {"stated_session_id", stated->sessionId},
          {"stated_session_file", stated->sessionFile},
          {"stated_content_sha256", stated->contentSha256},
          {"analyses_through", stated->analysesThrough},
          {"content_sha256", match.recomputedSha256}};
}

void printText(const report::VerificationResult& r, const QJsonObject& data,
               const QStringList& problems, bool ok) {
  if (r.signaturePresent) {
    std::printf("Signer       %s\n", qPrintable(r.signer));
    std::printf("Signed at    %s\n", qPrintable(r.signingTime));
    std::printf(
        "Signature    %s; %s\n", qPrintable(r.signatureStatus),
        r.coversWholeDocument ? "covers the whole document" : "does NOT cover the whole document");
    std::printf("Certificate  %s\n", qPrintable(r.trust));
  }
  if (!data.isEmpty() && data.contains("content_sha256"))
    std::printf("Data         session %s, content digest %s through analysis %lld%s\n",
                qPrintable(data["session_id"].toString()),
                qPrintable(data["content_sha256"].toString()),
                static_cast<long long>(data["analyses_through"].toInteger()),
                data["ok"].toBool() ? ": the data this protocol was computed from" : "");
  for (const auto& p : problems) std::printf("FAILED       %s\n", qPrintable(p));
  std::printf("%s\n", ok ? (data.isEmpty() ? "signature verifies" : "signature and data verify")
                         : "VERIFICATION FAILED");
}

}  // namespace

int runVerify(const QStringList& args) {
  CommandLine cl("verify", kSynopsis);
  cl.addValue("session", "S.rbsession",
              "also check that this session holds the data the protocol was computed from");
  cl.addValue("nss", "DIR",
              "NSS database whose trust decides the certificate (default: the lab's)");
  cl.addFlag("no-cert-check",
             "check the signature and the digest only, not the certificate's trust");
  cl.addFlag("json", "print one JSON object");
  if (!cl.parse(args)) return kOk;
  if (cl.positional().size() != 1)
    throw CliError(std::string("verify: name one FILE.pdf\nusage: ") + kSynopsis);
  const QString pdf = cl.positional()[0];
  const report::CertificateStore store(cl.isSet("nss") ? cl.value("nss")
                                                       : report::defaultNssDirectory());
  const auto r = report::verifyPdf(pdf, store, !cl.isSet("no-cert-check"));
  QStringList problems = r.problems;
  const QJsonObject data =
      cl.isSet("session") ? checkSession(pdf, cl.value("session"), problems) : QJsonObject();
  const bool ok = r.ok() && (data.isEmpty() || data["ok"].toBool());
  if (cl.isSet("json")) {
    QJsonObject o{{"ok", ok},
                  {"signature_present", r.signaturePresent},
                  {"signature_valid", r.signatureValid},
                  {"signature_status", r.signatureStatus},
                  {"covers_whole_document", r.coversWholeDocument},
                  {"certificate_status", r.certificateStatus},
                  {"trust", r.trust},
                  {"self_signed", r.selfSigned},
                  {"signer", r.signer},
                  {"signing_time", r.signingTime},
                  {"problems", QJsonArray::fromStringList(problems)}};
    if (!data.isEmpty()) o["data"] = data;
    printJson(o);
  } else {
    printText(r, data, problems, ok);
  }
  return ok ? kOk : kFailed;
}

}  // namespace rb::cli
