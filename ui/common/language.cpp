#include "common/language.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QTranslator>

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

bool Translation::install(const QString& code) {
  uninstall();
  current_ = code;
  QLocale::setDefault(QLocale(code == "ru" ? QLocale::Russian : QLocale::English));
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
