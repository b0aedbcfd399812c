// rollbench-cli session sign, and the signature part of session verify: the lab's detached CMS
// signature of the session's content digest (report/evidence.h).
#include <QJsonArray>
#include <cstdio>

#include "cli_password.h"
#include "cmd_session_parts.h"
#include "report/evidence.h"

namespace rb::cli {
namespace {

report::CertificateStore storeOf(const CommandLine& cl) {
  report::CertificateStore store(cl.isSet("nss") ? cl.value("nss") : report::defaultNssDirectory());
  store.setPassword(databasePassword(cl));
  return store;
}

QJsonObject signatureJson(const report::SessionSignature& s) {
  return {{"ok", s.ok()},
          {"audit_entry", s.auditId},
          {"time_utc", s.timeUtc},
          {"signer", s.signer},
          {"content_sha256", s.contentSha256},
          {"analyses_through", s.analysesThrough},
          {"digest_matches", s.digestMatches},
          {"signature_valid", s.signatureValid},
          {"nss_status", s.status},
          {"self_signed", s.selfSigned},
          {"trust", report::trustText(s.selfSigned, s.certificateTrusted, s.status)},
          {"problems", QJsonArray::fromStringList(s.problems)}};
}

}  // namespace

void declareSignOptions(CommandLine& cl) {
  cl.addValue(
      "nss", "DIR",
      "sign, verify: the lab's NSS database (default: $ROLLBENCH_NSS_DIR or the user data dir)");
  cl.addValue("nickname", "NAME", "sign: the certificate to sign with (default: the first)");
  cl.addFlag("require-signature", "verify: fail when the session carries no signature");
  declarePasswordOptions(cl);
}

int runSign(const CommandLine& cl, const QString& path) {
  const auto store = storeOf(cl);
  if (!store.exists())
    throw CliError("session sign: no NSS database at " + store.directory().toStdString() +
                   " (import the lab's certificate: rollbench-cli protocol --import-p12)");
  const auto s = report::signSession(path, store, cl.value("nickname"));
  if (cl.isSet("json")) return printJson(signatureJson(s)), s.ok() ? kOk : kFailed;
  std::printf("Signed     %s: content digest %s through analysis %lld\n", qPrintable(path),
              qPrintable(s.contentSha256), static_cast<long long>(s.analysesThrough));
  std::printf("Signer     %s\nCertificate %s\n", qPrintable(s.signer),
              qPrintable(report::trustText(s.selfSigned, s.certificateTrusted, s.status)));
  return s.ok() ? kOk : kFailed;
}

QJsonArray verifySignatures(const CommandLine& cl, const session::SessionReader& reader, bool& ok) {
  QJsonArray out;
  const auto signatures = report::verifySessionSignatures(reader, storeOf(cl));
  for (const auto& s : signatures) {
    ok = ok && s.ok();
    out.append(signatureJson(s));
  }
  if (signatures.empty() && cl.isSet("require-signature")) ok = false;
  return out;
}

void printSignatures(const QJsonArray& signatures, bool required) {
  if (signatures.isEmpty())
    std::printf("%-8s the session carries no signature%s\n", required ? "ERROR" : "note",
                required ? " (--require-signature)" : ": only keyless checks were possible");
  for (const auto& v : signatures) {
    const QJsonObject s = v.toObject();
    std::printf("signed   %s by %s: %s; %s\n", qPrintable(s["time_utc"].toString()),
                qPrintable(s["signer"].toString()), s["ok"].toBool() ? "holds" : "DOES NOT HOLD",
                qPrintable(s["trust"].toString()));
    for (const auto& p : s["problems"].toArray())
      std::printf("ERROR    signature: %s\n", qPrintable(p.toString()));
  }
}

}  // namespace rb::cli
