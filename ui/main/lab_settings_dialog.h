#pragma once
// The lab's details for sessions and protocols: name, address, the persons who may authorise a
// protocol, the signing certificate (PKCS#12) and the folder where sessions are kept.
#include <QDialog>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>

#include "common/app_settings.h"

namespace rb::ui {

class LabSettingsDialog : public QDialog {
  Q_OBJECT
 public:
  LabSettingsDialog(const LabSettings& lab, const QString& sessionFolder,
                    QWidget* parent = nullptr);
  LabSettings lab() const;
  QString sessionFolder() const { return folder_->text().trimmed(); }
  void accept() override;

 private:
  QLineEdit *name_, *certificate_, *folder_;
  QPlainTextEdit *address_, *persons_;
  QLabel* problem_;
  LabSettings original_;
};

}  // namespace rb::ui
