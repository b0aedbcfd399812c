#include "report/pdf_layout.h"

#include <QFontMetricsF>
#include <QPageLayout>

namespace rb::report {

PdfComposer::PdfComposer(QPdfWriter& writer) : writer_(writer) {
  writer_.setPageSize(QPageSize(QPageSize::A4));
  writer_.setPageMargins(QMarginsF(0, 0, 0, 0));
  writer_.setResolution(300);
  dotsPerMm_ = 300 / 25.4;
  page_ = QRectF(0, 0, mm(210), mm(297));
  content_ = page_.adjusted(mm(20), mm(22), -mm(18), -mm(20));
}

QFont PdfComposer::font(double points, bool bold) const {
  QFont f(QStringLiteral("DejaVu Sans"));
  f.setPointSizeF(points);
  f.setBold(bold);
  f.setStyleStrategy(QFont::PreferNoShaping);  // no "fi" ligatures: extracted text stays searchable
  return f;
}

double PdfComposer::textHeight(const QString& text, const QFont& font, double width) const {
  const QFontMetricsF metrics(font, &writer_);
  return metrics.boundingRect(QRectF(0, 0, width, 1e7), Qt::TextWordWrap, text).height();
}

void PdfComposer::add(double height, Paint paint, bool keepWithNext) {
  items_.push_back({height, std::move(paint), keepWithNext});
}

std::vector<std::vector<std::pair<double, const PdfComposer::Item*>>> PdfComposer::paginate()
    const {
  std::vector<std::vector<std::pair<double, const Item*>>> pages(1);
  double y = content_.top();
  for (std::size_t i = 0; i < items_.size(); ++i) {
    double needed = items_[i].height;
    if (items_[i].keepWithNext && i + 1 < items_.size()) needed += items_[i + 1].height;
    if (y + needed > content_.bottom() && !pages.back().empty()) {
      pages.emplace_back();
      y = content_.top();
    }
    pages.back().push_back({y, &items_[i]});
    y += items_[i].height;
  }
  return pages;
}

int PdfComposer::paint(QPainter& painter, const Frame& frame) {
  const auto pages = paginate();
  const int count = static_cast<int>(pages.size());
  for (int p = 0; p < count; ++p) {
    if (p > 0) writer_.newPage();
    frame(painter, page_, p, count);
    for (const auto& [y, item] : pages[p])
      item->paint(painter, QRectF(content_.left(), y, content_.width(), item->height));
  }
  return count;
}

}  // namespace rb::report
