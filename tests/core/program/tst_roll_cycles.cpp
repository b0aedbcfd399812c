// The reference roll period and amplitudes by IMO MSC.363(92)'s definitions, against truth that
// does not come from the detector itself:
//  - a sine with a list: every period is T, the amplitudes are A + list and A - list;
//  - ripple and noise on a sine make no extra peaks;
//  - an irregular two-tone roll: the maxima from the roots of the analytic derivative.
#include <QtTest>
#include <cmath>
#include <numbers>
#include <random>

#include "dsp/error.h"
#include "program/roll_cycles.h"

using namespace rb;
using std::numbers::pi;

namespace {

template <class F>
dsp::TimedSeries sample(F f, double rate, double duration) {
  dsp::TimedSeries s;
  for (double t = 0; t <= duration; t += 1.0 / rate) {
    s.time_s.push_back(t);
    s.value.push_back(f(t));
  }
  return s;
}

}  // namespace

class TestRollCycles : public QObject {
  Q_OBJECT
 private slots:
  // 10 deg at T = 12 s with a 2 deg list to starboard, 10 Hz. Tolerances: the parabolic peak
  // at 120 samples a period errs by less than 1e-3 s in time and 1e-3 deg in value.
  void sineWithList() {
    const double a = 10, period = 12, list = 2;
    const auto s =
        sample([&](double t) { return list + a * std::sin(2 * pi * t / period); }, 10, 120);
    const auto c = program::rollCycles(s);
    QVERIFY2(c.peaks.size() >= 18, qPrintable(QString::number(c.peaks.size())));
    for (const auto& p : c.periods)
      QVERIFY2(std::fabs(p.period_s - period) < 1e-3, qPrintable(QString::number(p.period_s)));
    for (const auto& p : c.peaks) {
      const double expected = p.starboard ? list + a : list - a;
      QVERIFY2(std::fabs(p.heel_deg - expected) < 1e-3, qPrintable(QString::number(p.heel_deg)));
    }
    const auto state = program::rollStateAt(c, 100);
    QVERIFY(std::fabs(state.amplitudeStarboard_deg - 12) < 1e-3);
    QVERIFY(std::fabs(state.amplitudePort_deg - 8) < 1e-3);
    QVERIFY(std::fabs(state.period_s - 12) < 1e-3);
  }

  void nothingKnownBeforeTheFirstCycles() {
    const auto s = sample([](double t) { return 5 * std::sin(2 * pi * t / 10); }, 10, 60);
    const auto c = program::rollCycles(s);
    const auto state = program::rollStateAt(c, 1.0);
    QVERIFY(std::isnan(state.period_s));
    QVERIFY(std::isnan(state.amplitudePort_deg));
  }

  // A 0.15 deg ripple at 1.3 Hz and 0.05 deg of white noise on a 3 deg, 9 s roll: exactly two
  // peaks a cycle, alternating sides (the hysteresis is 0.3 deg here, above the ripple's
  // 2 x 0.15). The ripple moves each true maximum by up to r Omega / (A omega^2) = 0.8 s, and
  // the noise each detected one, so a single period is not checked here; their mean over 19
  // periods is (last - first) / 19 and must be 9 s within 0.1 s.
  void rippleAndNoiseMakeNoExtraPeaks() {
    std::mt19937_64 rng(11);
    std::normal_distribution<double> noise(0.0, 0.05);
    const auto s = sample(
        [&](double t) {
          return 3 * std::sin(2 * pi * t / 9) + 0.15 * std::sin(2 * pi * 1.3 * t) + noise(rng);
        },
        20, 180);
    const auto c = program::rollCycles(s);
    QCOMPARE(c.peaks.size(), std::size_t(2 * 180 / 9 - 1));  // the last excursion is still open
    for (std::size_t k = 1; k < c.peaks.size(); ++k)
      QVERIFY(c.peaks[k].starboard != c.peaks[k - 1].starboard);
    double mean = 0;
    for (const auto& p : c.periods) mean += p.period_s;
    mean /= c.periods.size();
    QVERIFY2(std::fabs(mean - 9) < 0.1, qPrintable(QString::number(mean)));
  }

  // The same ripple without noise: each detected peak is near the excursion's true maximum, found
  // by brute force on the continuous signal at 0.1 ms steps. The ripple's curvature (0.15 x
  // (2 pi 1.3)^2 = 10 deg/s^2) dominates the roll's at the top, so the fitted crest (within 5 % of
  // the height: +-0.17 s, a fifth of the ripple's period) is not quite a parabola: times to
  // 0.015 s, values to 6e-3 deg, against limits of 1 s and 1 deg.
  void rippleAgainstTheTrueMaxima() {
    auto x = [](double t) {
      return 3 * std::sin(2 * pi * t / 9) + 0.15 * std::sin(2 * pi * 1.3 * t);
    };
    const auto c = program::rollCycles(sample(x, 20, 90));
    QVERIFY(c.peaks.size() > 15);
    for (const auto& p : c.peaks) {
      double best = p.time_s;
      for (double t = p.time_s - 1.5; t <= p.time_s + 1.5; t += 1e-4)
        if (p.starboard ? x(t) > x(best) : x(t) < x(best)) best = t;
      QVERIFY2(std::fabs(p.time_s - best) < 0.015,
               qPrintable(QString("%1 vs %2").arg(p.time_s).arg(best)));
      QVERIFY(std::fabs(p.heel_deg - x(best)) < 6e-3);
    }
  }

  // Irregular roll, x = 4 sin(2 pi t/10) + 2.5 sin(2 pi t/14 + 1): each excursion's maximum is a
  // root of x'(t) found by bisection on the continuous signal.
  void irregularRollAgainstTheAnalyticMaxima() {
    auto x = [](double t) {
      return 4 * std::sin(2 * pi * t / 10) + 2.5 * std::sin(2 * pi * t / 14 + 1);
    };
    auto dx = [](double t) {
      return 4 * 2 * pi / 10 * std::cos(2 * pi * t / 10) +
             2.5 * 2 * pi / 14 * std::cos(2 * pi * t / 14 + 1);
    };
    auto ddx = [](double t) {
      return -4 * std::pow(2 * pi / 10, 2) * std::sin(2 * pi * t / 10) -
             2.5 * std::pow(2 * pi / 14, 2) * std::sin(2 * pi * t / 14 + 1);
    };
    auto dddx = [](double t) {
      return -4 * std::pow(2 * pi / 10, 3) * std::cos(2 * pi * t / 10) -
             2.5 * std::pow(2 * pi / 14, 3) * std::cos(2 * pi * t / 14 + 1);
    };
    const auto s = sample(x, 10, 300);
    const auto c = program::rollCycles(s);
    QVERIFY(c.peaks.size() > 20);
    for (const auto& p : c.peaks) {
      double lo = p.time_s - 0.3, hi = p.time_s + 0.3;  // bracket the root near the detected peak
      QVERIFY(dx(lo) * dx(hi) < 0);
      for (int i = 0; i < 60; ++i)
        ((dx(lo) > 0) == (dx(0.5 * (lo + hi)) > 0) ? lo : hi) = 0.5 * (lo + hi);
      const double root = 0.5 * (lo + hi);
      // The crest is not symmetric: over +-w (x within 5 % of its height h: w = sqrt(0.1 h / k),
      // k = |x''|) the cubic term x''' u^3 / 6 projects onto u as (3/5) w^2 u, which moves the
      // least-squares vertex by (3/5) |x'''| w^2 / (6 k); plus 1e-3 s for the 10 Hz sampling.
      const double k = std::fabs(ddx(root)), w2 = 0.1 * std::fabs(x(root)) / k;
      const double shift = 0.6 * std::fabs(dddx(root)) / 6 * w2 / k;
      QVERIFY2(std::fabs(p.time_s - root) < shift + 1e-3,
               qPrintable(QString("%1 vs %2 (%3)").arg(p.time_s).arg(root).arg(shift)));
      QVERIFY(std::fabs(p.heel_deg - x(root)) < 1e-3);
    }
    // Periods vary from cycle to cycle, as at sea.
    double shortest = 1e9, longest = 0;
    for (const auto& p : c.periods) {
      shortest = std::min(shortest, p.period_s);
      longest = std::max(longest, p.period_s);
    }
    QVERIFY2(longest - shortest > 1.0, qPrintable(QString("%1..%2").arg(shortest).arg(longest)));
  }

  void refusesBadRecords() {
    dsp::TimedSeries s;
    s.time_s = {0, 1, 2};
    s.value = {0, 1, 0};
    QVERIFY_THROWS_EXCEPTION(rb::Error, program::rollCycles(s));
    auto t = sample([](double tt) { return std::sin(tt); }, 10, 10);
    t.time_s[5] = t.time_s[4];
    try {
      program::rollCycles(t);
      QFAIL("no exception");
    } catch (const rb::Error& e) {
      QVERIFY2(QString(e.what()).contains("sample 6"), e.what());
    }
  }
};

QTEST_APPLESS_MAIN(TestRollCycles)
#include "tst_roll_cycles.moc"
