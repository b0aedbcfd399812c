#include "browser/session_table_model.h"

#include <QDir>
#include <QFileInfo>

#include "common/background.h"
#include "common/retranslate.h"
#include "common/verdict_banner.h"

namespace rb::ui {

SessionRow readSessionRow(const QString& path) {
  SessionRow row;
  row.summary.path = path;
  try {
    row.summary = session::summarizeSession(path);
    session::SessionReader reader(path);
    row.tolerance_deg = reader.metadata().device.tolerance_deg;
    row.verdictInputs = session::verdictInputs(reader);
    if (const auto run = reader.lastRun(session::RunKind::Dynamic)) {
      row.runStatus = session::statusName(run->status);
    }
    for (const auto& p : reader.protocols()) {
      ++row.protocols;
      if (p.isSigned) ++row.signedProtocols;
    }
    const QFileInfo info(path);
    const QString pdf = info.dir().filePath(info.completeBaseName() + ".pdf");
    if (QFileInfo::exists(pdf)) row.protocolPath = pdf;
  } catch (const std::exception& e) {
    row.error = userMessage(e);
  }
  return row;
}

SessionTableModel::SessionTableModel(QObject* parent) : QAbstractTableModel(parent) {
  retranslateModel(this);
}

void SessionTableModel::setFolder(const QString& folder) {
  folder_ = folder;
  QStringList paths;
  for (const QFileInfo& f : QDir(folder).entryInfoList({"*.rbsession"}, QDir::Files, QDir::Name)) {
    paths << f.absoluteFilePath();
  }
  runInBackground(
      this,
      [paths] {
        std::vector<SessionRow> rows;
        for (const QString& p : paths) rows.push_back(readSessionRow(p));
        return rows;
      },
      [this](std::vector<SessionRow> rows) { setRows(std::move(rows)); },
      [this](const QString&) { setRows({}); });
}

void SessionTableModel::setRows(std::vector<SessionRow> rows) {
  beginResetModel();
  rows_ = std::move(rows);
  endResetModel();
  emit loaded(static_cast<int>(rows_.size()));
}

int SessionTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(rows_.size());
}

int SessionTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : ColumnCount;
}

QString SessionTableModel::verdict(const SessionRow& r) {
  if (!r.error.isEmpty()) return tr("unreadable");
  switch (session::decideVerdict(r.verdictInputs).decision) {
    case dsp::Decision::Pass:
      return tr("pass");
    case dsp::Decision::Fail:
      return tr("fail");
    case dsp::Decision::NoStatement:
      break;
  }
  return tr("no statement");
}

QVariant SessionTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid()) return {};
  const SessionRow& r = row(index.row());
  const auto& s = r.summary;
  // The sort role: σ as a number, everything else as shown.
  if (role == Qt::UserRole) {
    if (index.column() == Sigma) return s.errorRms_deg ? QVariant(*s.errorRms_deg) : QVariant(-1.0);
    role = Qt::DisplayRole;
  }
  if (role == Qt::ToolTipRole && index.column() == Verdict && r.error.isEmpty())
    return verdictReasons(session::decideVerdict(r.verdictInputs), r.verdictInputs).join('\n');
  if (role == Qt::ToolTipRole) return r.error.isEmpty() ? s.path : r.error;
  if (role != Qt::DisplayRole) return {};
  switch (index.column()) {
    case Device:
      return (s.deviceType + " " + s.model).trimmed();
    case Serial:
      return s.serial;
    case Date:
      return s.testedUtc.left(16).replace('T', ' ');
    case Sigma:
      return s.errorRms_deg ? QLocale().toString(*s.errorRms_deg, 'f', 4) : QString();
    case Verdict:
      return verdict(r);
    case Signature:
      if (r.protocols == 0) return tr("no protocol");
      return r.signedProtocols > 0 ? tr("signed (%1)").arg(r.signedProtocols) : tr("unsigned");
    case File:
      return QFileInfo(s.path).fileName();
    default:
      return {};
  }
}

QVariant SessionTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case Device:
      return tr("Device");
    case Serial:
      return tr("Serial");
    case Date:
      return tr("Date");
    case Sigma:
      return tr("σ, °");
    case Verdict:
      return tr("Verdict");
    case Signature:
      return tr("Signature");
    case File:
      return tr("File");
    default:
      return {};
  }
}

}  // namespace rb::ui
