#include "common/language.h"

#include <QApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QTranslator>
#include <QWidget>

namespace rb::ui {

QStringList availableLanguages() {
  return {"en", "ru"};
}

QString languageName(const QString& code) {
  if (code == "ru") return QStringLiteral("Русский");
  return QStringLiteral("English");
}

QString resolveLanguage(const QString& override) {
  if (availableLanguages().contains(override)) return override;
  const QString system = QLocale::system().name().section('_', 0, 0);
  return availableLanguages().contains(system) ? system : QStringLiteral("en");
}

Translation::Translation() = default;
Translation::~Translation() {
  uninstall();
}

void Translation::uninstall() {
  for (QTranslator* translator : {app_.get(), qt_.get()}) {
    if (translator) QCoreApplication::removeTranslator(translator);
  }
  app_.reset();
  qt_.reset();
}

// Widgets take the default locale when made; the open ones (spin boxes' decimal separators,
// dates) follow the new one too. Children inherit it from their window.
void Translation::followDefaultLocale() {
  if (!qobject_cast<QApplication*>(QCoreApplication::instance())) return;
  for (QWidget* window : QApplication::topLevelWidgets()) window->setLocale(QLocale());
}

bool Translation::install(const QString& code) {
  uninstall();
  current_ = code;
  // Numbers as the language writes them (0,6 in Russian), without thousands separators, as before.
  QLocale locale(code == "ru" ? QLocale::Russian : QLocale::English);
  locale.setNumberOptions(QLocale::OmitGroupSeparator);
  QLocale::setDefault(locale);
  followDefaultLocale();
  if (code == "en") return true;
  auto app = std::make_unique<QTranslator>();
  if (!app->load(":/i18n/rollbench_" + code + ".qm")) return false;
  QCoreApplication::installTranslator(app.get());
  app_ = std::move(app);
  auto qt = std::make_unique<QTranslator>();
  if (qt->load("qtbase_" + code, QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
    QCoreApplication::installTranslator(qt.get());
    qt_ = std::move(qt);
  }
  return true;
}

}  // namespace rb::ui
