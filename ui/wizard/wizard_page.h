#pragma once
// What every page of the test wizard shares: the test's context, required fields marked with
// an asterisk and named in the message when missing, a line for problems under the page, and a
// signal for errors worth a message box (the wizard shows it; tests collect it).
#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>
#include <QWizardPage>

#include "common/user_message.h"
#include "wizard/test_context.h"

namespace rb::ui {

class WizardPage : public QWizardPage {
  Q_OBJECT
 public:
  WizardPage(TestContext& context, QWidget* parent = nullptr);

  // The names of the required fields that are still empty.
  QStringList missingFields() const;
  QString problem() const { return problem_->text(); }

 signals:
  void failed(const QString& title, const QString& message);

 protected:
  // Marks `label` as required and remembers the field (QLineEdit, QComboBox or QPlainTextEdit).
  void require(QLabel* label, QWidget* field);
  // Shows what is wrong under the page (empty: hides it).
  void showProblem(const QString& text);
  // The message for the missing fields, or empty when all are filled in.
  QString missingMessage() const;
  // Runs work(); on an exception shows its message and emits failed(title, message).
  template <typename Work>
  bool attempt(const QString& title, Work work);
  // Adds the problem line at the bottom of the page's layout; call after building the layout.
  void addProblemLine();
  // The page as two columns (a widget or a layout each, with their stretch factors) above the
  // problem line.
  template <typename Left, typename Right>
  void layOutColumns(Left* left, int leftStretch, Right* right, int rightStretch);
  // A recording step's page (rest, linearity): its controls, the table of its results and a
  // summary on the left; its plot over the live strip chart on the right.
  void layOutRecordingStep(QWidget* controls, QWidget* results, QWidget* summary, QWidget* plot,
                           QWidget* live);
  // The row under a step's controls: run, stop, and the progress bar taking the rest.
  static QHBoxLayout* runRow(QWidget* run, QWidget* stop, QWidget* progress);

  TestContext& context_;

 private:
  struct Required {
    QLabel* label;
    QWidget* field;
  };
  QList<Required> required_;
  void refreshMissing();
  QLabel* problem_ = nullptr;
  mutable QString lastMissing_;  // the last "fill in the required fields" message given
};

namespace detail {
inline void addColumn(QHBoxLayout* row, QLayout* column, int stretch) {
  row->addLayout(column, stretch);
}
inline void addColumn(QHBoxLayout* row, QWidget* column, int stretch) {
  row->addWidget(column, stretch);
}
}  // namespace detail

template <typename Left, typename Right>
void WizardPage::layOutColumns(Left* left, int leftStretch, Right* right, int rightStretch) {
  auto* columns = new QHBoxLayout;
  detail::addColumn(columns, left, leftStretch);
  detail::addColumn(columns, right, rightStretch);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(columns);
  addProblemLine();
}

template <typename Work>
bool WizardPage::attempt(const QString& title, Work work) {
  try {
    work();
    return true;
  } catch (const std::exception& e) {
    const QString message = userMessage(e);
    showProblem(message);
    emit failed(title, message);
    return false;
  }
}

}  // namespace rb::ui
