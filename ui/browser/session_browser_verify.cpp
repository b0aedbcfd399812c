// The browser's Verify: each session's keyless checks and the lab's signatures it carries, then
// the protocol beside it (its PDF signature, and that the session holds the data the protocol
// was computed from: the same check as `rollbench-cli verify PDF --session S`).
#include <QFileInfo>

#include "browser/session_browser.h"
#include "browser/session_signatures.h"
#include "common/background.h"
#include "report/evidence.h"
#include "report/signing.h"
#include "session/session_reader.h"

namespace rb::ui {
namespace {

QString sessionSignatureVerdict(const report::SessionSignature& s) {
  const QString trust = report::trustText(s.selfSigned, s.certificateTrusted, s.status);
  return s.ok() ? SessionBrowser::tr("lab's signature holds (%1, %2; %3)")
                      .arg(s.signer, s.timeUtc, trust)
                : SessionBrowser::tr("lab's signature does NOT hold (%1, %2): %3")
                      .arg(s.signer, s.timeUtc, s.problems.join("; "));
}

QStringList sessionLines(const session::SessionReader& reader,
                         const report::CertificateStore& nss) {
  const QString name = QFileInfo(reader.path()).fileName() + ": ";
  QStringList lines{name + (reader.verify().ok()
                                ? SessionBrowser::tr("chunks, audit chain and seal intact")
                                : SessionBrowser::tr("session DAMAGED"))};
  const auto signatures = report::verifySessionSignatures(reader, nss);
  if (signatures.empty())
    lines << name + SessionBrowser::tr("carries no signature of the lab (keyless checks only)");
  for (const auto& s : signatures) lines << name + sessionSignatureVerdict(s);
  return lines;
}

QString pdfVerdict(const QString& pdf, const report::CertificateStore& nss) {
  const auto check = report::verifyPdf(pdf, nss);
  return check.ok() ? SessionBrowser::tr("signature valid (%1; %2)").arg(check.signer, check.trust)
                    : SessionBrowser::tr("signature NOT valid: %1").arg(check.problems.join("; "));
}

QString dataVerdict(const QString& pdf, const session::SessionReader& reader) {
  const auto stated = report::readProtocolRecords(pdf);
  if (!stated)
    return SessionBrowser::tr(
        "the session's data differs from the data this protocol was computed from: the protocol "
        "names no session data (an older protocol)");
  const auto match = report::matchSession(*stated, reader);
  return match.ok() ? SessionBrowser::tr(
                          "the data this protocol was computed from (content digest %1 through "
                          "analysis %2)")
                          .arg(match.recomputedSha256)
                          .arg(stated->analysesThrough)
                    : match.reason;
}

QString verifyOne(const QString& path, const report::CertificateStore& nss) {
  const session::SessionReader reader(path);
  QStringList lines = sessionLines(reader, nss);
  const QString pdf = readSessionRow(path).protocolPath;
  if (!pdf.isEmpty()) {
    const QString name = QFileInfo(pdf).fileName() + ": ";
    lines << name + pdfVerdict(pdf, nss) << name + dataVerdict(pdf, reader);
  }
  return lines.join('\n');
}

}  // namespace

QStringList sessionSignatureLines(const session::SessionReader& reader,
                                  const report::CertificateStore& nss, bool* allHold) {
  const auto signatures = report::verifySessionSignatures(reader, nss);
  if (signatures.empty())
    return {SessionBrowser::tr("carries no signature of the lab (keyless checks only)")};
  QStringList lines;
  for (const auto& s : signatures) {
    lines << sessionSignatureVerdict(s);
    *allHold = *allHold && s.ok();
  }
  return lines;
}

void SessionBrowser::verifySelected() {
  const QStringList paths = selectedPaths();
  if (paths.isEmpty()) {
    emit failed(tr("Verify"), tr("Select the sessions to verify."));
    return;
  }
  const QString nss = nssDirectory_;
  runInBackground(
      this,
      [paths, nss] {
        QStringList reports;
        for (const QString& path : paths) reports << verifyOne(path, report::CertificateStore(nss));
        return reports.join('\n');
      },
      [this](const QString& report) { emit verified(report); },
      [this](const QString& error) { emit failed(tr("Verify"), error); });
}

}  // namespace rb::ui
