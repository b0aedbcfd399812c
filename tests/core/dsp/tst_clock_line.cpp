// The uncertainty of a stream's time base from its stamps' clock line (clock_skew.h): exact
// lines, white jitter (which averages out as 1/sqrt(n)), a slowly wandering mapping (which does
// not), dropped samples, and a stream that is not fixed-rate.
#include <QtTest>

#include <cmath>
#include <functional>
#include <numbers>
#include <random>

#include "dsp/clock_skew.h"

using namespace rb;

namespace {

dsp::TimedSeries stamps(std::size_t n, double rate, const std::function<double(double)>& error) {
  dsp::TimedSeries s;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = 12.5 + static_cast<double>(k) / rate;
    s.time_s.push_back(t + error(t));
    s.value.push_back(0.0);
  }
  return s;
}

}  // namespace

class TestClockLine : public QObject {
  Q_OBJECT
 private slots:
  void anExactLineHasNoUncertainty() {
    const auto u = dsp::clockLineUncertainty(stamps(60000, 100.0, [](double) { return 0.0; }));
    QVERIFY(u);
    QVERIFY2(*u < 1e-10, qPrintable(QString::number(*u)));
  }

  void whiteJitterAveragesOut() {
    std::mt19937 rng(1);
    std::normal_distribution<double> jitter(0.0, 1e-3);
    const auto u =
        dsp::clockLineUncertainty(stamps(10000, 100.0, [&](double) { return jitter(rng); }));
    QVERIFY(u);
    // sigma_j / sqrt(n) = 1e-5 s, within the lag-1 estimate's scatter.
    QVERIFY2(std::fabs(*u / 1e-5 - 1.0) < 0.2, qPrintable(QString::number(*u)));
  }

  void aWanderingMappingCountsWhole() {
    // 0.5 ms of wander with a 60 s period over 600 s: residual RMS 0.5 / sqrt(2) ms.
    const auto wander = [](double t) { return 5e-4 * std::sin(2 * std::numbers::pi * t / 60.0); };
    const auto u = dsp::clockLineUncertainty(stamps(60000, 100.0, wander));
    QVERIFY(u);
    const double rms = 5e-4 / std::sqrt(2.0);
    QVERIFY2(*u > 0.9 * rms && *u < 1.05 * rms, qPrintable(QString::number(*u)));
  }

  void droppedSamplesLeaveHoles() {
    auto s = stamps(20000, 50.0, [](double) { return 0.0; });
    for (std::size_t k = 19000; k > 100; k -= 997) {
      s.time_s.erase(s.time_s.begin() + static_cast<std::ptrdiff_t>(k));
      s.value.erase(s.value.begin() + static_cast<std::ptrdiff_t>(k));
    }
    const auto u = dsp::clockLineUncertainty(s);
    QVERIFY(u);
    QVERIFY2(*u < 1e-10, qPrintable(QString::number(*u)));
  }

  void anIrregularStreamIsNotJudged() {
    std::mt19937 rng(2);
    std::exponential_distribution<double> gap(10.0);
    dsp::TimedSeries s;
    double t = 0.0;
    for (int i = 0; i < 1000; ++i) {
      t += gap(rng);
      s.time_s.push_back(t);
      s.value.push_back(0.0);
    }
    QVERIFY(!dsp::clockLineUncertainty(s));
    QVERIFY(!dsp::clockLineUncertainty(stamps(10, 10.0, [](double) { return 0.0; })));
  }
};

QTEST_APPLESS_MAIN(TestClockLine)
#include "tst_clock_line.moc"
