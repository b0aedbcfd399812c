#pragma once
// QA's session browser: a folder of sessions as a table (device, serial, date, σ, verdict,
// signature status) with a filter and sorting by any column; open a session read-only,
// re-analyse it, compare two sessions' error PSDs, verify sessions and protocol signatures; a
// chart of σ over the listed sessions. The source is a local folder or the lab's archive
// (PostgreSQL, docs/archive.md): the archive's sessions open read-only from a pulled copy, two of
// them compare, a model's trend shows with control limits, and local sessions are pushed.
#include <QComboBox>
#include <QLineEdit>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QWidget>

#include "browser/archive_panel.h"
#include "browser/session_table_model.h"
#include "plots/qa_summary_chart.h"

namespace rb::ui {

class SessionBrowser : public QWidget {
  Q_OBJECT
 public:
  explicit SessionBrowser(QWidget* parent = nullptr);

  void setFolder(const QString& folder);
  SessionTableModel* model() const { return model_; }
  QSortFilterProxyModel* proxy() const { return proxy_; }
  QTableView* table() const { return table_; }
  QStringList selectedPaths() const;
  void setFilter(const QString& text) { filter_->setText(text); }
  // The NSS database whose certificates protocol signatures are checked against.
  void setNssDirectory(const QString& directory) { nssDirectory_ = directory; }

  void openSelected();
  void compareSelected();
  void verifySelected();

  // The archive as the source (true) or the local folder.
  void setArchiveMode(bool archive);
  bool archiveMode() const;
  ArchivePanel* archivePanel() const { return archive_; }
  ArchiveSource* archive() const { return archive_->source(); }
  std::vector<qint64> selectedArchiveIds() const;
  void pushSelected();  // the selected local sessions, to the archive (through its queue)

 signals:
  void openRequested(const QString& path);
  void failed(const QString& title, const QString& message);
  void verified(const QString& report);

 private:
  void updateChart();
  void compare(const QStringList& paths);
  void onPulled(qint64 id, const QString& path);

  SessionTableModel* model_;
  QSortFilterProxyModel* proxy_;
  QTableView* table_;
  QLineEdit *folder_, *filter_;
  QaSummaryChart* chart_;
  QComboBox* source_;
  QWidget* folderRow_;
  ArchivePanel* archive_;
  qint64 pendingOpen_ = 0;
  std::vector<qint64> pendingCompare_;
  QStringList pulledForCompare_;
  QString nssDirectory_;
};

}  // namespace rb::ui
