#include "common/user_message.h"

#include <QCoreApplication>

#include "dsp/error_reason.h"
#include "program/synthesis.h"

namespace rb::ui {

namespace {

QString refusal(const program::SynthesisRefused& r) {
  using Q = program::SynthesisRefused::Quantity;
  const QString ratio = QString::number(r.peakRatio, 'f', 2);
  const QString over = QString::number(r.over_db, 'f', 1);
  QString text;
  switch (r.quantity) {
    case Q::Angle:
      text = QCoreApplication::translate(
          "rb::ui::UserMessage",
          "The program's peak angle is %1 times the stand's angle limit (%2 dB over).");
      break;
    case Q::Rate:
      text = QCoreApplication::translate(
          "rb::ui::UserMessage",
          "The program's peak rate is %1 times the stand's rate limit (%2 dB over).");
      break;
    case Q::Acceleration:
      text = QCoreApplication::translate(
          "rb::ui::UserMessage",
          "The program's peak acceleration is %1 times the stand's acceleration limit "
          "(%2 dB over).");
      break;
  }
  text = text.arg(ratio, over);
  if (!r.maxScaleLoss_db)
    return QCoreApplication::translate(
               "rb::ui::UserMessage",
               "%1 Scaling the amplitudes down is not allowed: raise the stand's limits or allow "
               "scaling.")
        .arg(text);
  return QCoreApplication::translate(
             "rb::ui::UserMessage",
             "%1 Scaling may take off at most %2 dB: the target is beyond this stand.")
      .arg(text, QString::number(*r.maxScaleLoss_db, 'f', 1));
}

}  // namespace

QString withoutCodeLocation(const QString& message) {
  return QString::fromStdString(reasonOnly(message.toStdString()));
}

QString userMessage(const std::exception& e) {
  if (const auto* refused = dynamic_cast<const program::SynthesisRefused*>(&e))
    return refusal(*refused);
  return withoutCodeLocation(QString::fromUtf8(e.what()));
}

}  // namespace rb::ui
