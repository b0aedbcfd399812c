#pragma once
// The session's one verdict (session::decideVerdict: the same as the protocol's) as the results
// page and the session browser show it: a large PASS / FAIL / NO STATEMENT on its colour, and
// the reasons beneath, translated.
#include <QLabel>

#include "session/session_verdict.h"

namespace rb::ui {

class VerdictBanner : public QLabel {
  Q_OBJECT
 public:
  explicit VerdictBanner(QWidget* parent = nullptr);
  void setVerdict(const session::Verdict& verdict, const session::VerdictInputs& inputs);
  void clearVerdict();
  // As shown: "PASS", "FAIL", "NO STATEMENT" (translated); empty when cleared.
  QString word() const { return word_; }
  QString reasons() const { return reasons_; }

 private:
  QString word_, reasons_;
};

// The banner's word for a decision, translated.
QString verdictWord(dsp::Decision decision);
// The verdict's reasons, most important first, translated; the figures as the protocol's.
QStringList verdictReasons(const session::Verdict& verdict, const session::VerdictInputs& inputs);

}  // namespace rb::ui
