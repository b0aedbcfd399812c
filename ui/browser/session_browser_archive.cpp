// The session browser with the lab's archive as its source: switching sources, opening and
// comparing pulled copies, pushing local sessions.
#include "browser/session_browser.h"

namespace rb::ui {

bool SessionBrowser::archiveMode() const {
  return source_->currentIndex() == 1;
}

void SessionBrowser::setArchiveMode(bool archive) {
  if (source_->currentIndex() != (archive ? 1 : 0))
    return source_->setCurrentIndex(archive ? 1 : 0);
  folderRow_->setVisible(!archive);
  archive_->setVisible(archive);
  chart_->setVisible(!archive);
  if (archive) {
    proxy_->setSourceModel(archive_->model());
    table_->sortByColumn(ArchiveTableModel::Date, Qt::DescendingOrder);
    archive_->refresh();
  } else {
    proxy_->setSourceModel(model_);
    table_->sortByColumn(SessionTableModel::Date, Qt::DescendingOrder);
  }
}

std::vector<qint64> SessionBrowser::selectedArchiveIds() const {
  std::vector<qint64> ids;
  if (!archiveMode()) return ids;
  for (const QModelIndex& index : table_->selectionModel()->selectedRows())
    ids.push_back(archive_->model()->row(proxy_->mapToSource(index).row()).id);
  return ids;
}

void SessionBrowser::pushSelected() {
  const QStringList paths = selectedPaths();
  if (paths.isEmpty())
    return emit failed(tr("Push to archive"), tr("Select local sessions to push first."));
  if (archive()->url().isEmpty()) return archive_->editSettings();
  for (const QString& path : paths) archive()->push(path);
}

void SessionBrowser::onPulled(qint64 id, const QString& path) {
  if (id == pendingOpen_) {
    pendingOpen_ = 0;
    emit openRequested(path);
  }
  const auto it = std::find(pendingCompare_.begin(), pendingCompare_.end(), id);
  if (it == pendingCompare_.end()) return;
  pendingCompare_.erase(it);
  pulledForCompare_ << path;
  if (pendingCompare_.empty()) compare(std::exchange(pulledForCompare_, {}));
}

}  // namespace rb::ui
