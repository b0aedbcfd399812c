// The confidence interval of sigma checked by Monte Carlo coverage (issue 11, docs/method.md
// "The interval"): white random error, narrowband random error with a 50 s correlation time,
// and a deterministic motion-coherent error plus noise. For the random cases the 95 % interval
// must cover the process's sigma in 93-97 % of the records; for the deterministic case it must
// be within +-3 % of sigma around the exact truth, and nearly the same at M = 30 s and 300 s.
// Records are short (20 min at 2 Hz, 10 min at 10 Hz) so that 400 of each run in seconds.
#include <QtTest>

#include <cmath>
#include <functional>
#include <numbers>
#include <random>

#include "dsp/dynamic_error.h"

using namespace rb;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kRecords = 400;

// A multisine roll motion (periods that divide 600 s), its value at t.
double roll(double t) {
  const double periods[] = {6.0, 7.5, 10.0, 12.0, 15.0};
  const double amplitudes[] = {1.5, 3.0, 4.0, 2.5, 1.0};
  const double phases[] = {0.1, 1.7, 2.9, 4.1, 5.3};
  double x = 0.0;
  for (int i = 0; i < 5; ++i) x += amplitudes[i] * std::sin(2 * kPi * t / periods[i] + phases[i]);
  return x;
}

struct Case {
  std::vector<double> x, y;
};

// AR(2) resonance at f0 with poles at radius exp(-dt / tau): narrowband around f0, its envelope
// correlated over tau. Its variance is sw^2 (1 + r^2) / ((1 - r^2)((1 + r^2)^2 - 4 r^2 cos^2 th)).
struct Narrowband {
  double a1, a2, sd;
  Narrowband(double f0, double tau, double fs, double sigma) {
    const double r = std::exp(-1.0 / (tau * fs)), th = 2 * kPi * f0 / fs;
    a1 = 2 * r * std::cos(th);
    a2 = -r * r;
    const double gain = (1 + r * r) / ((1 - r * r) * ((1 + r * r) * (1 + r * r) - a1 * a1));
    sd = sigma / std::sqrt(gain);
  }
};

std::vector<double> narrowband(const Narrowband& p, std::size_t n, double fs, std::mt19937& rng) {
  std::normal_distribution<double> w(0.0, p.sd);
  const auto burnIn = static_cast<std::size_t>(20 * 50.0 * fs);
  std::vector<double> out(n);
  double e1 = 0.0, e2 = 0.0;
  for (std::size_t i = 0; i < n + burnIn; ++i) {
    const double e = p.a1 * e1 + p.a2 * e2 + w(rng);
    e2 = e1;
    e1 = e;
    if (i >= burnIn) out[i - burnIn] = e;
  }
  return out;
}

double coverage(const std::function<Case(std::mt19937&)>& make, double fs, double sigma,
                dsp::AnalysisOptions o = {}) {
  std::mt19937 rng(20261216);
  int covered = 0;
  for (int i = 0; i < kRecords; ++i) {
    const Case c = make(rng);
    const auto r = dsp::analyzeDynamicError(c.x, c.y, fs, o);
    if (r.ciLow_deg <= sigma && sigma <= r.ciHigh_deg) ++covered;
  }

  return static_cast<double>(covered) / kRecords;
}

// The deterministic case: y = 0.99 x(t - 0.05 s) + 0.01 deg white noise at 10 Hz over 600 s.
struct Deterministic {
  static constexpr double fs = 10.0, duration = 600.0, noise = 0.01;
  static std::size_t n() { return static_cast<std::size_t>(duration * fs); }
  // The exact sigma: the coherent error's RMS over the whole periods, and the noise.
  static double sigma() {
    double s = 0.0, m = 0.0;
    for (std::size_t i = 0; i < n(); ++i) {
      const double t = static_cast<double>(i) / fs, e = 0.99 * roll(t - 0.05) - roll(t);
      s += e * e;
      m += e;
    }
    const double nd = static_cast<double>(n());
    return std::sqrt(s / nd - (m / nd) * (m / nd) + noise * noise);
  }
  static Case make(std::mt19937& rng) {
    std::normal_distribution<double> w(0.0, noise);
    Case c;
    for (std::size_t i = 0; i < n(); ++i) {
      const double t = static_cast<double>(i) / fs;
      c.x.push_back(roll(t));
      c.y.push_back(0.99 * roll(t - 0.05) + w(rng));
    }
    return c;
  }
};

}  // namespace

class TestErrorInterval : public QObject {
  Q_OBJECT
 private slots:
  void whiteErrorIsCovered() {
    constexpr double fs = 2.0, sigma = 0.05;
    const std::size_t n = 2400;
    const double cov = coverage(
        [&](std::mt19937& rng) {
          std::normal_distribution<double> w(0.0, sigma);
          Case c;
          for (std::size_t i = 0; i < n; ++i) {
            const double x = roll(static_cast<double>(i) / fs);
            c.x.push_back(x);
            c.y.push_back(x + w(rng));
          }
          return c;
        },
        fs, sigma);
    qInfo("white error: coverage %.1f %% of %d records", 100 * cov, kRecords);
    QVERIFY2(cov >= 0.93 && cov <= 0.97, qPrintable(QString::number(cov)));
  }

  void narrowbandErrorIsCovered() {
    constexpr double fs = 2.0, sigma = 0.1;
    const std::size_t n = 2400;
    const Narrowband p(0.1, 50.0, fs, sigma);
    const double cov = coverage(
        [&](std::mt19937& rng) {
          const auto e = narrowband(p, n, fs, rng);
          Case c;
          for (std::size_t i = 0; i < n; ++i) {
            const double x = roll(static_cast<double>(i) / fs);
            c.x.push_back(x);
            c.y.push_back(x + e[i]);
          }
          return c;
        },
        fs, sigma);
    qInfo("narrowband error, 50 s: coverage %.1f %% of %d records", 100 * cov, kRecords);
    // 92.7 % before nu^ was corrected for its own randomness (error_split.cpp); 94.0 % now.
    QVERIFY2(cov >= 0.93 && cov <= 0.97, qPrintable(QString::number(cov)));
  }

  // Issue 11's case read [0.230, 0.335] at M = 60 s, [0.239, 0.318] at 30 s and [0.202, 0.420]
  // at 300 s around a true 0.273 deg.
  void deterministicErrorIsNarrowAroundTheTruth() {
    const double truth = Deterministic::sigma();
    std::mt19937 rng(5);
    const Case c = Deterministic::make(rng);
    double widths[2];
    int i = 0;
    for (double m : {30.0, 300.0}) {
      dsp::AnalysisOptions o;
      o.maxLag_s = m;
      const auto r = dsp::analyzeDynamicError(c.x, c.y, Deterministic::fs, o);
      const QString what = QString("M %1 s: sigma %2, CI [%3, %4], truth %5")
                               .arg(m)
                               .arg(r.errorRms_deg, 0, 'f', 5)
                               .arg(r.ciLow_deg, 0, 'f', 5)
                               .arg(r.ciHigh_deg, 0, 'f', 5)
                               .arg(truth, 0, 'f', 5);
      qInfo("%s", qPrintable(what));
      QVERIFY2(r.ciLow_deg <= truth && truth <= r.ciHigh_deg, qPrintable(what));
      QVERIFY2(r.ciLow_deg >= 0.97 * r.errorRms_deg && r.ciHigh_deg <= 1.03 * r.errorRms_deg,
               qPrintable(what));
      widths[i++] = r.ciHigh_deg - r.ciLow_deg;
    }
    QVERIFY2(std::fabs(widths[1] / widths[0] - 1.0) < 0.2,
             qPrintable(QString("%1 vs %2").arg(widths[0]).arg(widths[1])));
    const double cov = coverage(Deterministic::make, Deterministic::fs, truth);
    qInfo("deterministic error: coverage %.1f %% of %d records", 100 * cov, kRecords);
    QVERIFY2(cov >= 0.9, qPrintable(QString::number(cov)));
  }
};

QTEST_APPLESS_MAIN(TestErrorInterval)
#include "tst_error_interval.moc"
