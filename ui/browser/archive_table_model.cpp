#include "browser/archive_table_model.h"

#include "common/retranslate.h"

namespace rb::ui {
namespace {

QString number(std::optional<double> v) {
  return v ? QLocale().toString(*v, 'f', 4) : QString();
}

}  // namespace

ArchiveTableModel::ArchiveTableModel(QObject* parent) : QAbstractTableModel(parent) {
  retranslateModel(this);
}

void ArchiveTableModel::setRows(std::vector<archive::ArchivedSession> rows) {
  beginResetModel();
  rows_ = std::move(rows);
  endResetModel();
  emit loaded(static_cast<int>(rows_.size()));
}

int ArchiveTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(rows_.size());
}

int ArchiveTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : ColumnCount;
}

QVariant ArchiveTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid()) return {};
  const archive::ArchivedSession& s = row(index.row());
  if (role == Qt::UserRole) {  // the sort role: numbers as numbers
    if (index.column() == Id) return s.id;
    if (index.column() == Sigma) return s.errorRms_deg.value_or(-1.0);
    if (index.column() == U) return s.u_deg.value_or(-1.0);
    role = Qt::DisplayRole;
  }
  if (role == Qt::ToolTipRole) return tr("%1, content %2").arg(s.fileName, s.contentSha256);
  if (role != Qt::DisplayRole) return {};
  switch (index.column()) {
    case Id:
      return s.id;
    case Device:
      return (s.deviceType + " " + s.model).trimmed();
    case Serial:
      return s.serial;
    case Date:
      return QString(s.createdUtc.left(16)).replace('T', ' ');
    case Sigma:
      return number(s.errorRms_deg);
    case U:
      return number(s.u_deg);
    case Verdict:
      return s.verdict;
    case Stand:
      return s.stand;
    case Approval:
      return s.approval;
    case Marks:
      return s.marks.join(", ");
    default:
      return {};
  }
}

QVariant ArchiveTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case Id:
      return tr("Id");
    case Device:
      return tr("Device");
    case Serial:
      return tr("Serial");
    case Date:
      return tr("Archived test");
    case Sigma:
      return tr("σ, °");
    case U:
      return tr("U, °");
    case Verdict:
      return tr("Verdict");
    case Stand:
      return tr("Stand");
    case Approval:
      return tr("QA");
    case Marks:
      return tr("Marks");
    default:
      return {};
  }
}

}  // namespace rb::ui
