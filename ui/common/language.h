#pragma once
// The interface language: English or Russian, following the system locale unless overridden.
// The translations are compiled into the binary (resources/translations, qt_add_translations).
#include <QString>
#include <QStringList>
#include <memory>

class QTranslator;

namespace rb::ui {

// "en" or "ru" for an override, empty for the system locale: the resolved code.
QString resolveLanguage(const QString& override);
QStringList availableLanguages();
QString languageName(const QString& code);

// Owns the installed RollBench and Qt translators; the composition root keeps one for the
// whole run. install() is safe to call again to switch the language: the open windows then
// retranslate in place (QEvent::LanguageChange, common/retranslate.h) and take the new locale.
class Translation {
 public:
  Translation();
  ~Translation();
  // Returns false when the RollBench translation could not be loaded (English needs none).
  bool install(const QString& code);
  QString current() const { return current_; }

 private:
  void uninstall();
  static void followDefaultLocale();
  std::unique_ptr<QTranslator> app_, qt_;
  QString current_ = QStringLiteral("en");
};

}  // namespace rb::ui
