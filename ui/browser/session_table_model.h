#pragma once
// The sessions of a folder as table rows: device, serial, date, σ, verdict, signature status.
// Rows are summarised off the GUI thread (each file is opened read-only) and arrive together.
#include <QAbstractTableModel>
#include <optional>
#include <vector>

#include "session/session_review.h"
#include "session/session_verdict.h"

namespace rb::ui {

struct SessionRow {
  session::SessionSummary summary;
  QString runStatus;  // of the last dynamic run: completed, interrupted, ...
  std::optional<double> tolerance_deg;
  session::VerdictInputs verdictInputs;  // the session's one verdict (session_verdict.h)
  int protocols = 0, signedProtocols = 0;
  QString protocolPath;  // the PDF beside the session, if any
  QString error;         // when the file could not be read
};

// Reads one session file into a row (any thread); never throws.
SessionRow readSessionRow(const QString& path);

class SessionTableModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  enum Column { Device, Serial, Date, Sigma, Verdict, Signature, File, ColumnCount };
  explicit SessionTableModel(QObject* parent = nullptr);

  // Lists the *.rbsession files of the folder, read in the background; loaded() follows.
  void setFolder(const QString& folder);
  void setRows(std::vector<SessionRow> rows);
  const SessionRow& row(int index) const { return rows_.at(static_cast<std::size_t>(index)); }
  QString folder() const { return folder_; }

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

  // The session's one verdict, as the protocol and the results page state it: pass, fail, no
  // statement (its reasons are the cell's tooltip), or unreadable.
  static QString verdict(const SessionRow& row);

 signals:
  void loaded(int rows);

 private:
  QString folder_;
  std::vector<SessionRow> rows_;
};

}  // namespace rb::ui
