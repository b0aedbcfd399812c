#pragma once
// The test wizard: one page per step of the method (DESIGN.md): setup, operating conditions,
// stand program, linearity, recording, results, protocol. Owns the test's context and its
// session store; errors reported by a page go to the error handler (a message box by default,
// collected in tests) and never lose the session.
#include <QWizard>
#include <functional>
#include <memory>

#include "common/app_settings.h"
#include "wizard/test_context.h"

namespace rb::ui {

class SessionStore;
class SetupPage;
class ConditionsPage;
class ProgramPage;
class LinearityPage;
class RecordingPage;
class ResultsPage;
class ProtocolPage;

class TestWizard : public QWizard {
  Q_OBJECT
 public:
  enum PageId { Setup, Conditions, Program, Linearity, Recording, Results, Protocol };
  using ErrorHandler = std::function<void(const QString& title, const QString& message)>;

  TestWizard(const LabSettings& lab, const QString& sessionFolder, QWidget* parent = nullptr);
  ~TestWizard() override;

  TestContext& context() { return *context_; }
  void setErrorHandler(ErrorHandler handler) { errorHandler_ = std::move(handler); }
  // The demo: simulated stand and inclinometer, the field record, ready to go.
  void prefillDemo(const QString& fieldRecord);

  SetupPage* setupPage() const { return setup_; }
  ConditionsPage* conditionsPage() const { return conditions_; }
  ProgramPage* programPage() const { return program_; }
  LinearityPage* linearityPage() const { return linearity_; }
  RecordingPage* recordingPage() const { return recording_; }
  ResultsPage* resultsPage() const { return results_; }
  ProtocolPage* protocolPage() const { return protocol_; }

 signals:
  void sessionSaved(const QString& path);

 protected:
  void reject() override;

 private:
  template <typename Page>
  Page* add(PageId id, Page* page);

  std::unique_ptr<TestContext> context_;
  std::unique_ptr<SessionStore> store_;
  ErrorHandler errorHandler_;
  SetupPage* setup_;
  ConditionsPage* conditions_;
  ProgramPage* program_;
  LinearityPage* linearity_;
  RecordingPage* recording_;
  ResultsPage* results_;
  ProtocolPage* protocol_;
};

}  // namespace rb::ui
