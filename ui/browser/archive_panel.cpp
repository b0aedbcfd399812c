#include "browser/archive_panel.h"

#include <QCheckBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QMessageBox>
#include <QPushButton>
#include <QVBoxLayout>

#include "browser/archive_settings.h"
#include "browser/archive_trend_chart.h"
#include "common/retranslate.h"
#include "common/user_message.h"

namespace rb::ui {

ArchivePanel::ArchivePanel(ArchiveSource* source, QWidget* parent)
    : QWidget(parent), source_(source), model_(new ArchiveTableModel(this)) {
  setObjectName("archivePanel");
  serial_ = new QLineEdit;
  serial_->setObjectName("archiveSerial");
  retranslate(serial_, "setPlaceholderText",
              [w = serial_] { w->setPlaceholderText(tr("serial")); });
  model_filter_ = new QLineEdit;
  model_filter_->setObjectName("archiveModel");
  retranslate(model_filter_, "setPlaceholderText",
              [w = model_filter_] { w->setPlaceholderText(tr("model")); });
  since_ = new QLineEdit;
  since_->setObjectName("archiveSince");
  retranslate(since_, "setPlaceholderText",
              [w = since_] { w->setPlaceholderText(tr("since YYYY-MM-DD")); });
  verdict_ = new QComboBox;
  verdict_->addItem(QString(), QString());
  for (const char* v : {"pass", "fail", "none"})
    verdict_->addItem(QString(), QString::fromLatin1(v));
  bindItems(verdict_, [] {
    return QStringList{tr("any verdict"), tr("pass"), tr("fail"), tr("no verdict")};
  });
  auto* refresh = withText(new QPushButton, [] { return tr("&Refresh"); });
  auto* trend = withText(new QPushButton, [] { return tr("&Trend of the model"); });
  auto* settings = withText(new QPushButton, [] { return tr("Connection…"); });
  auto* pushNow = withText(new QPushButton, [] { return tr("Push queued now"); });
  queue_ = new QLabel;
  queue_->setObjectName("archiveQueue");
  for (QLineEdit* e : {serial_, model_filter_, since_})
    connect(e, &QLineEdit::returnPressed, this, &ArchivePanel::refresh);
  connect(refresh, &QPushButton::clicked, this, &ArchivePanel::refresh);
  connect(trend, &QPushButton::clicked, this, [this] { showTrend(model_filter_->text()); });
  connect(settings, &QPushButton::clicked, this, &ArchivePanel::editSettings);
  connect(pushNow, &QPushButton::clicked, source_, &ArchiveSource::drain);
  connect(source_, &ArchiveSource::listed, model_, &ArchiveTableModel::setRows);
  connect(source_, &ArchiveSource::queueChanged, this, &ArchivePanel::showQueue);
  connect(source_, &ArchiveSource::trended, this, [this](const archive::Trend& t) {
    auto* dialog = new QDialog(this);
    dialog->setObjectName("archiveTrendDialog");
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setWindowTitle(tr("Trend of %1").arg(t.model));
    auto* chart = new ArchiveTrendChart;
    chart->setObjectName("archiveTrendChart");
    chart->setTrend(t);
    auto* layout = new QVBoxLayout(dialog);
    layout->addWidget(chart);
    dialog->resize(900, 500);
    dialog->show();
  });
  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(0, 0, 0, 0);
  for (QWidget* w : std::initializer_list<QWidget*>{serial_, model_filter_, since_, verdict_,
                                                    refresh, trend, settings, queue_, pushNow})
    row->addWidget(w);
  showQueue(source_->waiting(), {});
}

archive::ListFilter ArchivePanel::filter() const {
  archive::ListFilter f;
  f.serial = serial_->text().trimmed();
  f.model = model_filter_->text().trimmed();
  f.since = since_->text().trimmed();
  f.verdict = verdict_->currentData().toString();
  return f;
}

void ArchivePanel::refresh() {
  if (source_->url().isEmpty()) return editSettings();
  source_->list(filter());
}

void ArchivePanel::showTrend(const QString& model) {
  if (model.trimmed().isEmpty()) {
    QMessageBox::information(this, tr("Trend"), tr("Type the model whose trend to show."));
    return;
  }
  source_->trend(model.trimmed());
}

void ArchivePanel::showQueue(int waiting, const QString& lastError) {
  bindText(queue_, [waiting] {
    return waiting == 0 ? tr("Queue: empty") : tr("Queue: %1 waiting").arg(waiting);
  });
  bindToolTip(queue_, [lastError] {
    return lastError.isEmpty() ? tr("Pushes wait here while the archive is unreachable")
                               : lastError;
  });
}

void ArchivePanel::editSettings() {
  ArchiveSettings s = ArchiveSettings::load();
  QDialog dialog(this);
  dialog.setWindowTitle(tr("Archive connection"));
  auto* url = new QLineEdit(s.url);
  url->setObjectName("archiveUrl");
  url->setPlaceholderText("postgresql://user@host/db?sslmode=verify-full");
  auto* onClose =
      withText(new QCheckBox, [] { return tr("Push each finished test automatically"); });
  onClose->setChecked(s.pushOnClose);
  auto* note =
      new QLabel(tr("No password here: libpq reads it from ~/.pgpass, PGPASSFILE or a "
                    "service file."));
  note->setWordWrap(true);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  auto* form = new QFormLayout(&dialog);
  form->addRow(boundLabel([] { return tr("Server (libpq URL)"); }), url);
  form->addRow(onClose);
  form->addRow(note);
  form->addRow(buttons);
  if (dialog.exec() != QDialog::Accepted) return;
  s.url = url->text().trimmed();
  s.pushOnClose = onClose->isChecked();
  try {
    s.save();
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Archive connection"), userMessage(e));
    return;
  }
  source_->setUrl(s.url);
}

}  // namespace rb::ui
