// The stand's reproduction of its program's lines (line_reproduction.h): records whose line
// amplitudes differ from the programmed ones by known factors, on uniform and jittered times.
#include <QtTest>

#include <cmath>
#include <numbers>
#include <random>

#include "dsp/line_reproduction.h"

using namespace rb;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kSpan_s = 600.0;  // whole cycles of every line: f = m / 600

const std::vector<dsp::Line> kLines{
    {10.0 / kSpan_s, 3.0}, {37.0 / kSpan_s, 2.0}, {71.0 / kSpan_s, 1.0}};

// The lines with amplitudes times `factors`, at 50 Hz, stamps jittered by up to +-jitter_s.
dsp::TimedSeries record(const std::vector<double>& factors, double jitter_s, double offset) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> j(-jitter_s, jitter_s);
  dsp::TimedSeries r;
  for (int i = 0; i <= 30000; ++i) {
    const double t = i / 50.0 + (i > 0 && i < 30000 ? j(rng) : 0.0);
    double x = offset;
    for (std::size_t k = 0; k < kLines.size(); ++k)
      x += factors[k] * kLines[k].amplitude *
           std::sin(2 * kPi * kLines[k].frequency_hz * t + 0.7 * static_cast<double>(k));
    r.time_s.push_back(t);
    r.value.push_back(x);
  }
  return r;
}

// sqrt(sum A^2 r^2 / sum A^2), r = factor^2 - 1.
double expected(const std::vector<double>& factors) {
  double num = 0.0, den = 0.0;
  for (std::size_t k = 0; k < kLines.size(); ++k) {
    const double a2 = kLines[k].amplitude * kLines[k].amplitude, r = factors[k] * factors[k] - 1;
    num += a2 * r * r;
    den += a2;
  }
  return std::sqrt(num / den);
}

}  // namespace

class TestLineReproduction : public QObject {
  Q_OBJECT
 private slots:
  void exactReproductionReadsZero() {
    const auto e = dsp::lineReproductionError(record({1, 1, 1}, 0.0, 2.5), 0.0, kLines);
    QVERIFY(e);
    QVERIFY2(*e < 1e-4, qPrintable(QString::number(*e)));
  }

  void knownAmplitudeErrorsAreRecovered_data() {
    QTest::addColumn<double>("jitter");
    QTest::newRow("uniform") << 0.0;
    QTest::newRow("stamps jittered by 4 ms") << 0.004;
  }
  void knownAmplitudeErrorsAreRecovered() {
    QFETCH(double, jitter);
    const std::vector<double> factors{0.97, 1.05, 0.9};
    const auto e = dsp::lineReproductionError(record(factors, jitter, 0.0), 0.0, kLines);
    QVERIFY(e);
    // The projections over whole cycles are exact to the quadrature's O(dt^2) error.
    QVERIFY2(std::fabs(*e - expected(factors)) < 1e-3 * expected(factors),
             qPrintable(QString("%1 vs %2").arg(*e).arg(expected(factors))));
  }

  void tooShortOrEmptyGivesNothing() {
    dsp::TimedSeries tiny{{0, 1, 2}, {0, 1, 0}};
    QVERIFY(!dsp::lineReproductionError(tiny, 0.0, kLines));
    QVERIFY(!dsp::lineReproductionError(record({1, 1, 1}, 0.0, 0.0), 0.0, {}));
  }
};

QTEST_APPLESS_MAIN(TestLineReproduction)
#include "tst_line_reproduction.moc"
