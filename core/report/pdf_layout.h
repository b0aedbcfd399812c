#pragma once
// Private to core/report: a minimal flow layout for QPdfWriter documents. Items of measured
// height are placed top to bottom and broken onto A4 pages; a frame (header, footer with
// "page x of y") is drawn on every page once the page count is known.
#include <QFont>
#include <QPainter>
#include <QPdfWriter>
#include <functional>
#include <vector>

namespace rb::report {

class PdfComposer {
 public:
  using Paint = std::function<void(QPainter&, const QRectF&)>;
  using Frame = std::function<void(QPainter&, const QRectF& page, int pageIndex, int pageCount)>;

  explicit PdfComposer(QPdfWriter& writer);
  double mm(double millimetres) const { return millimetres * dotsPerMm_; }
  double contentWidth() const { return content_.width(); }
  QFont font(double points, bool bold = false) const;
  double textHeight(const QString& text, const QFont& font, double width) const;

  // An item of this height; keepWithNext keeps it on the page of the item after it (headings).
  void add(double height, Paint paint, bool keepWithNext = false);
  // Paginates and paints everything; returns the number of pages.
  int paint(QPainter& painter, const Frame& frame);

 private:
  struct Item {
    double height;
    Paint paint;
    bool keepWithNext;
  };
  QPdfWriter& writer_;
  double dotsPerMm_;
  QRectF page_, content_;
  std::vector<Item> items_;
  std::vector<std::vector<std::pair<double, const Item*>>> paginate() const;
};

}  // namespace rb::report
