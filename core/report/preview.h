#pragma once
// Page rendering of a protocol (or any PDF) for previews, with poppler.
#include <QByteArray>
#include <QImage>
#include <QString>

namespace rb::report {

int pageCount(const QByteArray& pdf);
// A page (0-based) rendered at dpi; a null image when the document or page cannot be read.
QImage renderPage(const QByteArray& pdf, int page, double dpi = 96);
QImage renderPage(const QString& path, int page, double dpi = 96);
// The text of every page, for search and checks.
QStringList pageTexts(const QByteArray& pdf);

}  // namespace rb::report
