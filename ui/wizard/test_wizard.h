#pragma once
// The test wizard: one page per step of the method (DESIGN.md): setup, operating conditions,
// stand program, the sensor at rest (optional), linearity, recording, results, protocol. The
// imo-msc363 test type (issue 17) goes from the conditions to its profile page instead of the
// program and linearity steps. Owns the test's context; the test's devices, threads and session
// belong to the owner the composition root made (hw::TestLifecycle). Errors reported by a page or
// by the owner go to the error handler (a message box by default, collected in tests) and never
// lose the session. While a run is live, Back is disabled, and Back (Alt+Left), Cancel or closing
// ask first, then stop the stand under control and act once it has stopped.
#include <QWizard>
#include <functional>
#include <memory>

#include "common/app_settings.h"
#include "wizard/test_context.h"

namespace rb::hw {
class TestLifecycle;
}
namespace rb::ui {

class SetupPage;
class ConditionsPage;
class ProgramPage;
class RestPage;
class LinearityPage;
class RecordingPage;
class ResultsPage;
class ProtocolPage;
class ImoProfilePage;

class TestWizard : public QWizard {
  Q_OBJECT
 public:
  // Rest: the optional sensor-at-rest step before stage 1 (issue 15).
  enum PageId {
    Setup,
    Conditions,
    Program,
    Rest,
    Linearity,
    Recording,
    Results,
    Protocol,
    ImoProfile
  };
  using ErrorHandler = std::function<void(const QString& title, const QString& message)>;
  // Asks the operator a yes/no question (a message box by default; tests answer it).
  using Question = std::function<bool(const QString& title, const QString& text)>;

  TestWizard(hw::TestLifecycle& test, const LabSettings& lab, const QString& sessionFolder,
             QWidget* parent = nullptr);
  ~TestWizard() override;

  TestContext& context() { return *context_; }
  void setErrorHandler(ErrorHandler handler) { errorHandler_ = std::move(handler); }
  void setQuestion(Question question) { question_ = std::move(question); }
  // A run of this test is live (trial, linearity point or the dynamic recording).
  bool runLive() const;
  // What follows stopping a live run (each its own question and recorded reason).
  enum class StopFor { Back, Cancel, Close };
  // Asks whether to stop the live run for `purpose`, and if so stops it under control and calls
  // `then` once the stand has stopped. Without a live run, calls `then` now.
  // Returns false when the operator declined.
  bool stopRunThen(StopFor purpose, std::function<void()> then);
  // Back, as the Back button and Alt+Left do it: while a run is live, asks and stops first.
  void requestBack();
  // Cancel: with a run live, asks and stops it first; then seals the session and closes.
  void reject() override;
  // The demo: simulated stand and inclinometer, the field record, ready to go.
  void prefillDemo(const QString& fieldRecord);
  // The pages in the order of the test type (the paper's test, or imo-msc363).
  int nextId() const override;

  SetupPage* setupPage() const { return setup_; }
  ConditionsPage* conditionsPage() const { return conditions_; }
  ProgramPage* programPage() const { return program_; }
  RestPage* restPage() const { return rest_; }
  LinearityPage* linearityPage() const { return linearity_; }
  RecordingPage* recordingPage() const { return recording_; }
  ResultsPage* resultsPage() const { return results_; }
  ProtocolPage* protocolPage() const { return protocol_; }
  ImoProfilePage* imoProfilePage() const { return imoProfile_; }

 signals:
  void sessionSaved(const QString& path);

 private:
  template <typename Page>
  Page* add(PageId id, Page* page);

  std::unique_ptr<TestContext> context_;
  void updateBackButton();
  static QString stopQuestion(StopFor purpose);
  static QString stopReason(StopFor purpose);
  void onRunFinished();

  hw::TestLifecycle& test_;
  ErrorHandler errorHandler_;
  Question question_;
  std::function<void()> afterStop_;  // what waits for the live run to stop
  SetupPage* setup_;
  ConditionsPage* conditions_;
  ProgramPage* program_;
  RestPage* rest_;
  LinearityPage* linearity_;
  RecordingPage* recording_;
  ResultsPage* results_;
  ProtocolPage* protocol_;
  ImoProfilePage* imoProfile_;
};

}  // namespace rb::ui
