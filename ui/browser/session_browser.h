#pragma once
// QA's session browser: a folder of sessions as a table (device, serial, date, σ, verdict,
// signature status) with a filter and sorting by any column; open a session read-only,
// re-analyse it, compare two sessions' error PSDs, verify sessions and protocol signatures; a
// chart of σ over the listed sessions.
#include <QLineEdit>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QWidget>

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

 signals:
  void openRequested(const QString& path);
  void failed(const QString& title, const QString& message);
  void verified(const QString& report);

 private:
  void updateChart();

  SessionTableModel* model_;
  QSortFilterProxyModel* proxy_;
  QTableView* table_;
  QLineEdit *folder_, *filter_;
  QaSummaryChart* chart_;
  QString nssDirectory_;
};

}  // namespace rb::ui
