#pragma once
// The archive's bar in the session browser: the query (serial, model, since, verdict), refresh,
// a model's trend chart, the connection settings, and the offline queue (how many pushes wait,
// why, and a button to push them now).
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QWidget>

#include "browser/archive_source.h"
#include "browser/archive_table_model.h"

namespace rb::ui {

class ArchivePanel : public QWidget {
  Q_OBJECT
 public:
  explicit ArchivePanel(ArchiveSource* source, QWidget* parent = nullptr);

  ArchiveSource* source() const { return source_; }
  ArchiveTableModel* model() const { return model_; }
  archive::ListFilter filter() const;
  QLabel* queueLabel() const { return queue_; }

  void refresh();
  void showTrend(const QString& model);  // the trend dialog of a model
  void editSettings();

 private:
  void showQueue(int waiting, const QString& lastError);

  ArchiveSource* source_;
  ArchiveTableModel* model_;
  QLineEdit *serial_, *model_filter_, *since_;
  QComboBox* verdict_;
  QLabel* queue_;
};

}  // namespace rb::ui
