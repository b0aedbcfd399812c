#pragma once
// Step 7: the protocol — issued from the session (ISO/IEC 17025 7.8 content, English or
// Russian), signed with the lab's certificate, previewed page by page, its signature verified,
// exported; finishing the wizard saves the session to the recent list. Issuing again makes an
// amended protocol that names the one it replaces.
#include <QCheckBox>
#include <QComboBox>
#include <QImage>
#include <QPushButton>
#include <QVBoxLayout>

#include "common/app_settings.h"
#include "report/protocol.h"
#include "wizard/wizard_page.h"

namespace rb::ui {

class ProtocolPage : public WizardPage {
  Q_OBJECT
 public:
  ProtocolPage(TestContext& context, const LabSettings& lab, QWidget* parent = nullptr);

  void initializePage() override;
  bool isComplete() const override;
  bool validatePage() override;
  void issue();
  void exportTo(const QString& path);
  bool busy() const { return busy_; }
  bool signatureValid() const { return signatureValid_; }
  int previewPages() const { return previewPages_; }
  QString nssDirectory() const;
  void setLanguage(const QString& code);

 signals:
  void sessionSaved(const QString& path);

 private:
  struct Issued {
    report::IssuedProtocol protocol;
    report::VerificationResult verification;
    QList<QImage> pages;
  };
  void showIssued(const Issued& issued);
  void askExport();

  LabSettings lab_;
  QComboBox *language_, *authorisedBy_;
  QCheckBox* sign_;
  QPushButton *issue_, *export_;
  QLabel* status_;
  QVBoxLayout* pagesLayout_;
  QString lastProtocolId_;
  int previewPages_ = 0;
  bool busy_ = false, signatureValid_ = false;
};

}  // namespace rb::ui
