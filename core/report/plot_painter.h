#pragma once
// Private to core/report: line and stem plots drawn with QPainter, linear x, linear or
// logarithmic y (decades), with a shaded band and a legend.
#include <QPainter>

#include "report/protocol_content.h"

namespace rb::report {

void paintPlot(QPainter& painter, const QRectF& area, const PlotSpec& plot, double dotsPerMm);

}  // namespace rb::report
