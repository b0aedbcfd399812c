#include "report/preview.h"

#include <poppler-qt6.h>
#include <QFile>
#include <QStringList>
#include <memory>

namespace rb::report {
namespace {

std::unique_ptr<Poppler::Document> open(const QByteArray& pdf) {
  std::unique_ptr<Poppler::Document> doc(Poppler::Document::loadFromData(pdf));
  if (doc && doc->isLocked()) doc.reset();
  if (doc)
    doc->setRenderHint(Poppler::Document::Antialiasing),
        doc->setRenderHint(Poppler::Document::TextAntialiasing);
  return doc;
}

}  // namespace

int pageCount(const QByteArray& pdf) {
  const auto doc = open(pdf);
  return doc ? doc->numPages() : 0;
}

QImage renderPage(const QByteArray& pdf, int page, double dpi) {
  const auto doc = open(pdf);
  if (!doc || page < 0 || page >= doc->numPages()) return {};
  const std::unique_ptr<Poppler::Page> p(doc->page(page));
  return p ? p->renderToImage(dpi, dpi) : QImage();
}

QImage renderPage(const QString& path, int page, double dpi) {
  QFile file(path);
  return file.open(QIODevice::ReadOnly) ? renderPage(file.readAll(), page, dpi) : QImage();
}

QStringList pageTexts(const QByteArray& pdf) {
  QStringList texts;
  const auto doc = open(pdf);
  for (int i = 0; doc && i < doc->numPages(); ++i) {
    const std::unique_ptr<Poppler::Page> p(doc->page(i));
    texts << (p ? p->text(QRectF()) : QString());
  }
  return texts;
}

}  // namespace rb::report
