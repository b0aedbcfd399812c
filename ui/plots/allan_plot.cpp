#include "plots/allan_plot.h"

#include <QJsonArray>
#include <cmath>
#include <numbers>

#include "common/retranslate.h"

namespace rb::ui {
namespace {

enum Graph { Deviation, White, Flicker, Walk, Model };

std::vector<double> numbers(const QJsonValue& v) {
  std::vector<double> out;
  for (const auto& x : v.toArray()) out.push_back(x.toDouble(NAN));
  return out;
}

double termValue(const QJsonObject& noise, const char* key) {
  return noise[key].toObject()["value"].toDouble(0.0);
}

}  // namespace

AllanPlot::AllanPlot(QWidget* parent) : PlotView(parent) {
  setObjectName("allanPlot");
  setLabels([] { return tr("τ, s"); }, [] { return tr("Allan deviation σ(τ), °"); });
  addLine([] { return tr("σ(τ), 68 % interval"); }, QColor(31, 119, 180));
  addLine([] { return tr("white angle noise (slope −½)"); }, QColor(44, 160, 44));
  addLine([] { return tr("bias instability (slope 0)"); }, QColor(214, 39, 40));
  addLine([] { return tr("random walk (slope +½)"); }, QColor(148, 103, 189));
  addLine([] { return tr("fitted model"); }, QColor(120, 120, 120));
  graph(Deviation)->setLineStyle(QCPGraph::lsNone);
  graph(Deviation)->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, 6));
  for (int g : {White, Flicker, Walk}) {
    QPen pen = graph(g)->pen();
    pen.setStyle(Qt::DashLine);
    graph(g)->setPen(pen);
  }
  bars_ = new QCPErrorBars(xAxis, yAxis);
  bars_->setDataPlottable(graph(Deviation));
  bars_->setPen(QPen(QColor(31, 119, 180)));
  bars_->removeFromLegend();
  setLogX(true);
  setLogY(true);
  retranslate(this, "annotations", [this] {
    if (!result_.isEmpty()) draw();
  });
}

void AllanPlot::setResult(const QJsonObject& result) {
  result_ = result;
  draw();
}

void AllanPlot::clearResult() {
  result_ = {};
  draw();
}

int AllanPlot::pointCount() const {
  return graph(Deviation)->dataCount();
}

QStringList AllanPlot::annotations() const {
  QStringList out;
  for (const auto* l : labels_) out << l->text();
  return out;
}

void AllanPlot::draw() {
  for (auto* l : labels_) removeItem(l);
  labels_.clear();
  const auto tau = numbers(result_["tau_s"]), sigma = numbers(result_["sigma"]);
  const QJsonObject ci = result_["ci68"].toObject();
  const auto lower = numbers(ci["lower"]), upper = numbers(ci["upper"]);
  QVector<double> x, y, below, above;
  for (std::size_t k = 0; k < std::min(tau.size(), sigma.size()); ++k) {
    if (!(tau[k] > 0) || !(sigma[k] > 0)) continue;  // nothing to draw on a log axis
    x << tau[k];
    y << sigma[k];
    below << (k < lower.size() && std::isfinite(lower[k]) ? sigma[k] - lower[k] : 0.0);
    above << (k < upper.size() && std::isfinite(upper[k]) ? upper[k] - sigma[k] : 0.0);
  }
  graph(Deviation)->setData(x, y, true);
  bars_->setData(below, above);
  const QJsonObject noise = result_["noise"].toObject();
  const double N = termValue(noise, "white_noise"), B = termValue(noise, "bias_instability"),
               K = termValue(noise, "random_walk");
  const double flicker = std::sqrt(2 * std::numbers::ln2 / std::numbers::pi) * B;
  // The terms over the measured taus, each its own power law.
  QVector<double> t, white, floor, walk, model;
  if (!x.isEmpty())
    for (double v = x.front(); v <= x.back() * 1.0001; v *= std::pow(2.0, 0.25)) {
      t << v;
      white << (N > 0 ? N / std::sqrt(v) : NAN);
      floor << (B > 0 ? flicker : NAN);
      walk << (K > 0 ? K * std::sqrt(v / 3) : NAN);
      model << std::sqrt(N * N / v + flicker * flicker + K * K * v / 3);
    }
  auto setTerm = [&](int g, bool present, const QVector<double>& v) {
    graph(g)->setData(present ? t : QVector<double>{}, present ? v : QVector<double>{}, true);
  };
  setTerm(White, N > 0, white);
  setTerm(Flicker, B > 0, floor);
  setTerm(Walk, K > 0, walk);
  graph(Model)->setData(t, model, true);
  const QLocale l;
  // Each label where its line runs clear of the others: N above its line at the shortest tau,
  // B above the floor there, K below its line a third of the way along.
  auto annotate = [&](double atTau, double atSigma, Qt::Alignment align, const QString& text,
                      const QColor& color) {
    auto* label = new QCPItemText(this);
    label->position->setCoords(atTau, atSigma);
    label->setPositionAlignment(align);
    label->setText(text);
    label->setColor(color);
    labels_ << label;
  };
  if (!t.isEmpty()) {
    const QJsonObject bias = noise["bias_instability"].toObject();
    if (N > 0)
      annotate(t.front(), white.front(), Qt::AlignLeft | Qt::AlignBottom,
               tr("−½: N = %1 °·s^½").arg(l.toString(N, 'g', 3)), graph(White)->pen().color());
    if (B > 0)
      annotate(t.front(), flicker, Qt::AlignLeft | Qt::AlignBottom,
               tr("0: B = %1 ° at τ = %2 s")
                   .arg(l.toString(B, 'g', 3), l.toString(bias["tau_s"].toDouble(), 'g', 3)),
               graph(Flicker)->pen().color());
    if (K > 0) {
      const auto at = t.size() / 3;
      annotate(t[at], walk[at], Qt::AlignLeft | Qt::AlignTop,
               tr("+½: K = %1 °/s^½").arg(l.toString(K, 'g', 3)), graph(Walk)->pen().color());
    }
  }
  fitToData();
  requestReplot();
}

}  // namespace rb::ui
