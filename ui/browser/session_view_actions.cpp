// The session view's QA actions: re-analyse with other parameters, verify the file.
#include "browser/session_signatures.h"
#include "browser/session_view.h"
#include "common/background.h"
#include "dsp/memory_policy.h"
#include "session/session_review.h"

namespace rb::ui {

void SessionView::reanalyse() {
  if (!dynamicRun_) {
    emit failed(tr("Re-analyse"), tr("The session has no dynamic run to re-analyse."));
    return;
  }
  // The stored parameters are read with the work, on the pool: a damaged or vanished file is a
  // reported failure, not an exception in this slot (and no file is read on the GUI thread).
  const auto window = static_cast<dsp::LagWindow>(window_->currentData().toInt());
  std::optional<double> maxLag;
  if (maxLag_->value() > 0) maxLag = maxLag_->value();
  const QString reason =
      maxLag ? tr("QA re-analysis: %1 window, M %2 s")
                   .arg(window_->currentText(), QLocale().toString(*maxLag))
             : tr("QA re-analysis: %1 window, M by the rule").arg(window_->currentText());
  const QString path = path_;
  const qint64 run = *dynamicRun_;
  log_->addItem(tr("Re-analysing…"));
  runInBackground(
      this,
      [path, run, window, maxLag, reason] {
        session::DynamicParameters p;
        {
          session::SessionReader reader(path);
          if (auto stored = reader.latestAnalysis(run, "dynamic",
                                                  session::SessionReader::Part::WithoutResult)) {
            p = session::parametersFromJson(stored->parameters);
          }
        }
        p.analysis.window = window;
        p.analysis.maxLag_s = maxLag;
        return session::reanalyze(path, run, p, QStringLiteral("QA"), reason);
      },
      [this](session::AnalysisRecord record) {
        const double sigma = record.result.value("error_rms_deg").toDouble();
        log_->addItem(
            tr("Revision %1: σ = %2°").arg(record.revision).arg(QLocale().toString(sigma, 'f', 4)));
        emit reanalysed(sigma);
        // The analysis's freed buffers stay resident in its pool thread's heap, which the
        // reload (on another pool thread) cannot reuse: given back first.
        dsp::releaseFreedMemory();
        load(path_, true);
      },
      [this](const QString& error) {
        log_->addItem(error);
        emit failed(tr("Re-analyse"), error);
      });
}

void SessionView::verify() {
  const QString path = path_, nss = nssDirectory_;
  runInBackground(
      this,
      [path, nss] {
        session::SessionReader reader(path);
        const session::IntegrityReport report = reader.verify();
        QStringList lines;
        for (const auto& issue : report.issues) lines << issue.where + ": " + issue.what;
        bool signaturesHold = true;
        const QStringList signatures =
            sessionSignatureLines(reader, report::CertificateStore(nss), &signaturesHold);
        return std::make_tuple(report.ok(), lines, signaturesHold, signatures);
      },
      [this](std::tuple<bool, QStringList, bool, QStringList> outcome) {
        const auto& [intact, issues, signaturesHold, signatures] = outcome;
        QString report = intact ? tr("Session verified: chunks, audit chain and seal are intact.")
                                : tr("Session damaged:\n%1").arg(issues.join('\n'));
        // Keyless checks pass a careful forgery: only the lab's signature can reveal it.
        report += '\n' + signatures.join('\n');
        log_->addItem(report);
        emit verified(intact && signaturesHold, report);
      },
      [this](const QString& error) {
        log_->addItem(error);
        emit verified(false, error);
      });
}

}  // namespace rb::ui
