// Sea spectra and the roll response against their analytic moments and limits.
#include <QTest>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "dsp/error.h"
#include "program/roll_response.h"
#include "program/sea_spectrum.h"

using namespace rb::program;

namespace {

// Simpson integral of f(x) x^order over [a, b].
template <class F>
double integrate(F f, double a, double b, int order = 0, int intervals = 200000) {
  const double h = (b - a) / intervals;
  double sum = 0.0;
  for (int i = 0; i <= intervals; ++i) {
    const double x = a + i * h;
    const double w = (i == 0 || i == intervals) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    sum += w * f(x) * std::pow(x, order);
  }
  return sum * h / 3.0;
}

}  // namespace

class TestSeaModels : public QObject {
  Q_OBJECT
 private slots:
  void piersonMoskowitzMoments_data() {
    QTest::addColumn<double>("hs");
    QTest::addColumn<double>("tp");
    QTest::newRow("Hs 1 m, Tp 6 s") << 1.0 << 6.0;
    QTest::newRow("Hs 3 m, Tp 10 s") << 3.0 << 10.0;
    QTest::newRow("Hs 8 m, Tp 15 s") << 8.0 << 15.0;
  }
  void piersonMoskowitzMoments() {
    QFETCH(double, hs);
    QFETCH(double, tp);
    const SeaSpectrum pm({SeaModel::PiersonMoskowitz, hs, tp, 1.0});
    const auto s = [&](double f) { return pm.density(f); };
    const double m0 = integrate(s, 0.0, 40.0 / tp), m2 = integrate(s, 0.0, 40.0 / tp, 2);
    // Analytic: m0 = Hs^2/16; the tail beyond 40 fp holds (1/40)^4 / 4 ~ 1e-7 of it.
    QVERIFY(std::abs(m0 / (hs * hs / 16.0) - 1.0) < 1e-5);
    // Analytic Tz = Tp / (5 pi / 4)^(1/4) = 0.7104 Tp (DNV-RP-C205 3.5.5.4 gives 0.7104 for gamma
    // 1). m2 converges slowly (tail ~ f^-3): 1e-3 relative on Tz.
    const double tz = std::sqrt(m0 / m2);
    QVERIFY2(std::abs(tz / (0.7104 * tp) - 1.0) < 1e-3, qPrintable(QString::number(tz / tp)));
    QCOMPARE_LT(std::abs(pmPeakPeriodFromZeroCrossing(0.7104 * tp) / tp - 1.0), 1e-4);
  }

  void piersonMoskowitzPeaksAtTp() {
    const double tp = 9.0;
    const SeaSpectrum pm({SeaModel::PiersonMoskowitz, 2.0, tp, 1.0});
    double best = 0.0, fBest = 0.0;
    for (double f = 0.01; f < 0.5; f += 1e-5)
      if (pm.density(f) > best) best = pm.density(f), fBest = f;
    QVERIFY(std::abs(fBest - 1.0 / tp) < 2e-5);  // the grid step
  }

  void jonswapWithGammaOneIsPiersonMoskowitz() {
    const SeaSpectrum pm({SeaModel::PiersonMoskowitz, 2.5, 8.0, 1.0});
    const SeaSpectrum j({SeaModel::Jonswap, 2.5, 8.0, 1.0});
    for (double f = 0.02; f < 1.0; f += 0.01)
      QVERIFY(std::abs(j.density(f) - pm.density(f)) <= 1e-6 * pm.density(1.0 / 8.0));
  }

  void jonswapNormalisation_data() {
    QTest::addColumn<double>("gamma");
    QTest::newRow("gamma 2") << 2.0;
    QTest::newRow("gamma 3.3 (mean JONSWAP)") << 3.3;
    QTest::newRow("gamma 5") << 5.0;
  }
  void jonswapNormalisation() {
    QFETCH(double, gamma);
    const double hs = 4.0, tp = 11.0;
    const SeaSpectrum j({SeaModel::Jonswap, hs, tp, gamma});
    // DNV-RP-C205 3.5.5.2: A_gamma = 1 - 0.287 ln(gamma) normalises JONSWAP to about 1 %.
    QVERIFY(std::abs(j.normalisation() / (1.0 - 0.287 * std::log(gamma)) - 1.0) < 0.015);
    // With the exact factor m0 = Hs^2/16 (independent integration grid, tail < 1e-6).
    const double m0 = integrate([&](double f) { return j.density(f); }, 0.0, 30.0 / tp);
    QVERIFY(std::abs(m0 / (hs * hs / 16.0) - 1.0) < 1e-5);
    // DNV-RP-C205 3.5.5.4: Tz / Tp = 0.6673 + 0.05037 g - 0.006230 g^2 + 0.0003341 g^3, a fit
    // good to ~0.2 % for 1 <= g <= 7; m2's slow tail (~f^-3) cut at 40 fp adds ~0.1 %: 5e-3.
    const double m2 = integrate([&](double f) { return j.density(f); }, 0.0, 40.0 / tp, 2);
    const double dnv =
        0.6673 + 0.05037 * gamma - 0.006230 * gamma * gamma + 0.0003341 * std::pow(gamma, 3);
    QVERIFY2(std::abs(std::sqrt(m0 / m2) / tp / dnv - 1.0) < 5e-3,
             qPrintable(QString::number(std::sqrt(m0 / m2) / tp)));
    // The peak enhancement raises the peak by gamma over PM times the normalisation.
    const SeaSpectrum pm({SeaModel::PiersonMoskowitz, hs, tp, 1.0});
    QVERIFY(std::abs(j.density(1.0 / tp) / pm.density(1.0 / tp) - gamma * j.normalisation()) <
            1e-9);
  }

  void rollRaoLimits() {
    const RollModel m{12.0, 0.1, 1.0};
    QVERIFY(std::abs(rollRao(m, 1e-5) - 1.0) < 1e-6);         // slow waves: roll follows the slope
    QVERIFY(std::abs(rollRao(m, 1.0 / 12.0) - 5.0) < 1e-12);  // resonance: 1 / (2 zeta)
    QVERIFY(rollRao(m, 1.0) < 0.01);                          // fast waves: ~ (T_n f)^-2 = 1/144
  }

  void rollRaoArea() {
    // Analytic: integral of |H|^2 over f equals pi f_n / (4 zeta).
    const RollModel m{10.0, 0.05, 1.0};
    const double area =
        integrate([&](double f) { return rollRao(m, f) * rollRao(m, f); }, 0.0, 20.0);
    const double exact = std::numbers::pi * 0.1 / (4.0 * 0.05);
    // The tail beyond 20 Hz holds ~ (f_n^4 / 3) 20^-3 ~ 4e-9 of the area.
    QVERIFY2(std::abs(area / exact - 1.0) < 1e-5, qPrintable(QString::number(area / exact)));
  }

  void slopeFollowingRollHasTheAnalyticVariance() {
    // A ship with a very short natural period (0.05 s) rolls with the wave slope, RAO ~ 1 below
    // 0.5 Hz. The slope of a deep-water wave is k zeta with k = (2 pi f)^2 / g, so the roll
    // variance is (180/pi mu (2 pi)^2 / g)^2 m4, and for PM (m0 = Hs^2/16) the fourth moment up
    // to F has the closed form m4 = 5/64 Hs^2 fp^4 E1(5/4 (fp/F)^4).
    const double hs = 3.0, tp = 9.0, mu = 0.9, top = 0.5, fp = 1.0 / tp;
    const SeaSpectrum sea({SeaModel::PiersonMoskowitz, hs, tp, 1.0});
    const auto s = rollSpectrum(sea, {0.05, 0.1, mu}, top, 0.001);
    QCOMPARE(s.frequency_hz.size(), std::size_t(501));
    double variance = 0.0;  // trapezoid over the returned grid
    for (std::size_t i = 0; i + 1 < s.density.size(); ++i)
      variance +=
          0.5 * (s.density[i] + s.density[i + 1]) * (s.frequency_hz[i + 1] - s.frequency_hz[i]);
    const double e1 = -std::expint(-1.25 * std::pow(fp / top, 4));  // E1(x) = -Ei(-x)
    const double m4 = 5.0 / 64.0 * hs * hs * std::pow(fp, 4) * e1;
    const double scale =
        180.0 / std::numbers::pi * mu * std::pow(2.0 * std::numbers::pi, 2) / kGravity;
    // 2e-3: the RAO's rise to 1.0013 (squared) at 0.5 Hz, weighted by the high-frequency tail,
    // plus the trapezoid's error at 0.001 Hz steps (~1e-6).
    QVERIFY2(std::abs(variance / (scale * scale * m4) - 1.0) < 2e-3,
             qPrintable(QString::number(variance / (scale * scale * m4))));
  }

  void rollPeaksAtResonanceOnASwell() {
    // A lightly damped roll (zeta 0.05) on a long swell whose peak is at the natural period:
    // the roll spectrum peaks at f_n (RAO 1 / (2 zeta) = 10 there, half-power width 2 zeta f_n =
    // 0.008 Hz, which the slope spectrum cannot shift by more than a grid step or two: 0.001 Hz).
    const SeaSpectrum sea({SeaModel::Jonswap, 2.0, 12.0, 5.0});
    const auto s = rollSpectrum(sea, {12.0, 0.05, 1.0}, 0.5, 0.0005);
    const auto peak = std::max_element(s.density.begin(), s.density.end()) - s.density.begin();
    QVERIFY2(std::abs(s.frequency_hz[std::size_t(peak)] - 1.0 / 12.0) <= 0.001,
             qPrintable(QString::number(s.frequency_hz[std::size_t(peak)])));
  }

  void badInputIsRefused() {
    QVERIFY_THROWS_EXCEPTION(rb::Error, SeaSpectrum({SeaModel::Jonswap, -1.0, 8.0, 3.3}));
    QVERIFY_THROWS_EXCEPTION(rb::Error, SeaSpectrum({SeaModel::Jonswap, 1.0, 0.0, 3.3}));
    QVERIFY_THROWS_EXCEPTION(rb::Error, SeaSpectrum({SeaModel::Jonswap, 1.0, 8.0, 0.5}));
    const SeaSpectrum sea({SeaModel::PiersonMoskowitz, 1.0, 8.0, 1.0});
    QVERIFY_THROWS_EXCEPTION(rb::Error, rollSpectrum(sea, {10.0, 1.5, 1.0}));
    QVERIFY_THROWS_EXCEPTION(rb::Error, rollSpectrum(sea, {-1.0, 0.1, 1.0}));
  }
};

QTEST_APPLESS_MAIN(TestSeaModels)
#include "tst_sea_models.moc"
