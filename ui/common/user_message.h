#pragma once
// What an exception from the layers below tells the operator. Core's messages say where they
// come from ("analyzeRecordSpectrum(): …", "SessionWriter: …") for the command line and the
// logs; the GUI states the reason only, and a refusal it can read the figures of (a synthesis
// beyond the stand) in the operator's language. The callers name the file or field.
#include <QString>
#include <exception>

namespace rb::ui {

QString userMessage(const std::exception& e);
// The message without a leading "function(): " or "Class: " of the code that raised it.
QString withoutCodeLocation(const QString& message);

}  // namespace rb::ui
