#pragma once
// The archive's sessions as table rows (what `rollbench-cli archive list` prints): device, serial,
// date, σ, U, verdict, stand, QA's latest decision and the marks of an accepted-and-marked push.
#include <QAbstractTableModel>
#include <vector>

#include "archive/archive_store.h"

namespace rb::ui {

class ArchiveTableModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  enum Column { Id, Device, Serial, Date, Sigma, U, Verdict, Stand, Approval, Marks, ColumnCount };
  explicit ArchiveTableModel(QObject* parent = nullptr);

  void setRows(std::vector<archive::ArchivedSession> rows);
  const archive::ArchivedSession& row(int index) const {
    return rows_.at(static_cast<std::size_t>(index));
  }

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

 signals:
  void loaded(int rows);

 private:
  std::vector<archive::ArchivedSession> rows_;
};

}  // namespace rb::ui
