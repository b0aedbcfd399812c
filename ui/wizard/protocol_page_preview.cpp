// The protocol page's read-out: the preview pages, the signature's verification, export.
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QPixmap>

#include "common/background.h"
#include "common/retranslate.h"
#include "report/protocol.h"
#include "wizard/protocol_page.h"

namespace rb::ui {

namespace {

// The report's conformity codes, as the operator reads them.
QString conformityText(const QString& code) {
  if (code == "conforms") return ProtocolPage::tr("conforms");
  if (code == "does not conform") return ProtocolPage::tr("does not conform");
  if (code == "inconclusive") return ProtocolPage::tr("inconclusive");
  if (code == "no statement") return ProtocolPage::tr("no statement");
  return code;
}

}  // namespace

void ProtocolPage::showIssued(const Issued& issued) {
  busy_ = false;
  issue_->setEnabled(true);
  export_->setEnabled(true);
  lastProtocolId_ = issued.protocol.protocolId;
  while (QLayoutItem* item = pagesLayout_->takeAt(0)) {
    delete item->widget();
    delete item;
  }
  previewPages_ = 0;
  for (const QImage& page : issued.pages) {
    auto* label = new QLabel;
    label->setPixmap(QPixmap::fromImage(page));
    label->setFrameShape(QFrame::Box);
    pagesLayout_->addWidget(label);
    if (!page.isNull()) ++previewPages_;
  }
  signatureValid_ = issued.protocol.isSigned && issued.verification.ok();
  // Rendered again from what was issued when the language changes.
  bindText(status_, [protocol = issued.protocol, problems = issued.verification.problems,
                     valid = signatureValid_] {
    QStringList lines;
    lines << tr("Protocol %1, %2 pages: %3")
                 .arg(protocol.protocolId)
                 .arg(protocol.pages)
                 .arg(protocol.path);
    lines << tr("Statement of conformity: %1").arg(conformityText(protocol.conformity));
    for (const QString& d : protocol.deviations) lines << tr("Deviation: %1").arg(d);
    if (!protocol.isSigned) {
      lines << tr("Not signed.");
    } else if (valid) {
      lines << tr("✔ Signature valid, signed by %1").arg(protocol.signer);
      if (protocol.selfSigned) {
        lines << tr("The certificate is a self-signed test certificate; the protocol says so.");
      }
    } else {
      lines << tr("✘ Signature NOT valid: %1").arg(problems.join("; "));
    }
    return lines.join('\n');
  });
  emit completeChanged();
}

void ProtocolPage::askExport() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Export protocol"),
                                                    context_.protocolPath, tr("PDF (*.pdf)"));
  if (!path.isEmpty()) exportTo(path);
}

// On a pool thread: the copy goes to a temporary file beside the target and is renamed into
// place, so a failed export leaves the target as it was. Exporting onto the protocol's own path
// (however it is spelled) is refused with a message: the copy would first remove the protocol.
void ProtocolPage::exportTo(const QString& chosen) {
  enum class Export { Copied, OwnPath, Failed };
  const QString source = context_.protocolPath;
  const bool pdf =
      QFileInfo(chosen).suffix().compare(QLatin1String("pdf"), Qt::CaseInsensitive) == 0;
  const QString path = pdf ? chosen : chosen + QStringLiteral(".pdf");
  exported_->clear();
  runInBackground(
      this,
      [source, path] {
        const QFileInfo from(source), to(path);
        if (to.exists() && from.canonicalFilePath() == to.canonicalFilePath())
          return Export::OwnPath;
        const QString partial = path + ".part";
        QFile::remove(partial);
        if (!QFile::copy(source, partial)) return Export::Failed;
        QFile::remove(path);
        if (QFile::rename(partial, path)) return Export::Copied;
        QFile::remove(partial);
        return Export::Failed;
      },
      [this, path](Export result) {
        if (result == Export::Copied) {
          showProblem({});
          exported_->setText(tr("Exported to %1.").arg(QDir::toNativeSeparators(path)));
          emit exported(path);
          return;
        }
        if (result == Export::OwnPath)
          return showProblem(
              tr("Not exported: %1 is the protocol itself; choose another file.").arg(path));
        const QString error = tr("The protocol could not be copied to %1.").arg(path);
        showProblem(error);
        emit failed(tr("Export protocol"), error);
      },
      [this](const QString& error) {
        showProblem(error);
        emit failed(tr("Export protocol"), error);
      });
}

}  // namespace rb::ui
