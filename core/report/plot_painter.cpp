#include "report/plot_painter.h"

#include <algorithm>
#include <cmath>

namespace rb::report {
namespace {

const QColor kColors[] = {QColor(20, 80, 170), QColor(200, 40, 30), QColor(30, 140, 60)};

struct Axes {
  QRectF frame;
  double xMax = 1, yMin = 0, yMax = 1;
  bool logY = false;
  QPointF map(double x, double y) const {
    const double u = x / xMax;
    const double v = logY ? (std::log10(std::max(y, yMin)) - std::log10(yMin)) /
                                (std::log10(yMax) - std::log10(yMin))
                          : (y - yMin) / (yMax - yMin);
    return {frame.left() + u * frame.width(),
            frame.bottom() - std::clamp(v, 0.0, 1.0) * frame.height()};
  }
};

Axes makeAxes(const QRectF& frame, const PlotSpec& plot) {
  Axes a{frame, 0, INFINITY, 0, plot.logY};
  for (const auto& s : plot.series)
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      a.xMax = std::max(a.xMax, s.x[i]);
      a.yMax = std::max(a.yMax, s.y[i]);
      if (s.y[i] > 0) a.yMin = std::min(a.yMin, s.y[i]);
    }
  if (!(a.xMax > 0)) a.xMax = 1;
  if (!(a.yMax > 0)) a.yMax = 1;
  if (a.logY) {
    a.yMax = std::pow(10, std::ceil(std::log10(a.yMax)));
    a.yMin = std::max(
        std::pow(10, std::floor(std::log10(std::isfinite(a.yMin) ? a.yMin : a.yMax / 1e6))),
        a.yMax * 1e-8);
  } else {
    a.yMin = 0, a.yMax *= 1.1;
  }
  return a;
}

void paintGrid(QPainter& p, const Axes& a, double dpm) {
  p.setPen(QPen(QColor(215, 215, 215), 0.15 * dpm));
  const QFont small = p.font();
  for (int k = 0; k <= 5; ++k) {
    const double x = a.xMax * k / 5;
    const QPointF at = a.map(x, a.yMin);
    p.drawLine(QPointF(at.x(), a.frame.top()), QPointF(at.x(), a.frame.bottom()));
    p.setPen(Qt::black);
    p.drawText(QRectF(at.x() - 10 * dpm, a.frame.bottom() + 0.5 * dpm, 20 * dpm, 4 * dpm),
               Qt::AlignHCenter, QString::number(x, 'g', 3));
    p.setPen(QPen(QColor(215, 215, 215), 0.15 * dpm));
  }
  std::vector<double> ticks;
  if (a.logY)
    for (double v = a.yMin; v <= a.yMax * 1.0001; v *= 10) ticks.push_back(v);
  else
    for (int k = 0; k <= 4; ++k) ticks.push_back(a.yMin + (a.yMax - a.yMin) * k / 4);
  for (double v : ticks) {
    const QPointF at = a.map(0, v);
    p.drawLine(QPointF(a.frame.left(), at.y()), QPointF(a.frame.right(), at.y()));
    p.setPen(Qt::black);
    p.drawText(QRectF(a.frame.left() - 17 * dpm, at.y() - 2 * dpm, 16 * dpm, 4 * dpm),
               Qt::AlignRight | Qt::AlignVCenter,
               a.logY ? QStringLiteral("1e%1").arg(std::lround(std::log10(v)))
                      : QString::number(v, 'g', 3));
    p.setPen(QPen(QColor(215, 215, 215), 0.15 * dpm));
  }
  p.setFont(small);
}

void paintSeries(QPainter& p, const Axes& a, const PlotSeries& s, const QColor& color, double dpm) {
  p.setPen(QPen(color, 0.3 * dpm));
  if (s.stems) {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      const QPointF top = a.map(s.x[i], s.y[i]);
      p.drawLine(a.map(s.x[i], a.yMin), top);
      p.drawEllipse(top, 0.5 * dpm, 0.5 * dpm);
    }
    return;
  }
  QPolygonF line;
  for (std::size_t i = 0; i < s.x.size(); ++i)
    if (!a.logY || s.y[i] > 0) line << a.map(s.x[i], s.y[i]);
  p.drawPolyline(line);
}

}  // namespace

void paintPlot(QPainter& p, const QRectF& area, const PlotSpec& plot, double dpm) {
  p.save();
  QFont font(QStringLiteral("DejaVu Sans"));
  font.setPointSizeF(7);
  font.setStyleStrategy(QFont::PreferNoShaping);
  p.setFont(font);
  p.setPen(Qt::black);
  p.drawText(QRectF(area.left(), area.top(), area.width(), 5 * dpm), Qt::AlignHCenter, plot.title);
  const QRectF frame = area.adjusted(18 * dpm, 7 * dpm, -3 * dpm, -10 * dpm);
  const Axes axes = makeAxes(frame, plot);
  if (plot.band) {
    const QPointF lo = axes.map(plot.band->low_hz, axes.yMax),
                  hi = axes.map(std::min(plot.band->high_hz, axes.xMax), axes.yMin);
    p.fillRect(QRectF(lo, hi), QColor(240, 240, 225));
  }
  paintGrid(p, axes, dpm);
  for (std::size_t i = 0; i < plot.series.size(); ++i)
    paintSeries(p, axes, plot.series[i], kColors[i % 3], dpm);
  p.setPen(QPen(Qt::black, 0.25 * dpm));
  p.setBrush(Qt::NoBrush);
  p.drawRect(frame);
  p.drawText(QRectF(frame.left(), frame.bottom() + 4.5 * dpm, frame.width(), 4 * dpm),
             Qt::AlignHCenter, plot.xLabel);
  p.save();
  p.translate(area.left() + 2 * dpm, frame.center().y());
  p.rotate(-90);
  p.drawText(QRectF(-frame.height() / 2, -2 * dpm, frame.height(), 4 * dpm), Qt::AlignHCenter,
             plot.yLabel);
  p.restore();
  double y = frame.top() + 1 * dpm;
  for (std::size_t i = 0; i < plot.series.size(); ++i, y += 3.5 * dpm) {
    p.setPen(QPen(kColors[i % 3], 0.4 * dpm));
    p.drawLine(QPointF(frame.right() - 30 * dpm, y + 1.5 * dpm),
               QPointF(frame.right() - 25 * dpm, y + 1.5 * dpm));
    p.setPen(Qt::black);
    p.drawText(QRectF(frame.right() - 24 * dpm, y, 23 * dpm, 3.5 * dpm),
               Qt::AlignLeft | Qt::AlignVCenter, plot.series[i].name);
  }
  p.restore();
}

}  // namespace rb::report
