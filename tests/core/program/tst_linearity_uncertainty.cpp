// Stage 1's uncertainties u(K) and u(phase) against Monte Carlo: harmonic runs with a known gain
// and phase plus white, or coloured (AR(1)), noise; the reported u must match the scatter of K
// and phase over the records, and K +- 2 u must cover the truth about 95 % of the time.
#include <QTest>
#include <cmath>
#include <numbers>
#include <random>

#include "program/linearity.h"

using namespace rb;
using namespace rb::program;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRate = 10.0, kPeriod = 5.0, kDuration = 200.0, kAmplitude = 5.0;
constexpr double kGain = 0.995, kPhaseDeg = -2.5;
constexpr std::size_t kRecords = 2000;  // coverage's binomial sd 0.5 %: 93..97 % is +-4 sd

// Noise of a given standard deviation: white (rho = 0) or AR(1) n_i = rho n_(i-1) + w_i, started
// from its stationary distribution.
class Noise {
 public:
  Noise(double sigma, double rho, std::uint64_t seed)
      : rho_(rho), rng_(seed), w_(0.0, sigma * std::sqrt(1.0 - rho * rho)) {
    last_ = std::normal_distribution<double>(0.0, sigma)(rng_);
  }
  double next() { return last_ = rho_ * last_ + w_(rng_); }

 private:
  double rho_, last_ = 0.0;
  std::mt19937_64 rng_;
  std::normal_distribution<double> w_;
};

struct Run {
  dsp::UniformSeries reference{0.0, kRate, {}}, device{0.0, kRate, {}};
};

Run noisyRun(Noise& referenceNoise, Noise& deviceNoise) {
  Run r;
  const double w = 2.0 * kPi / kPeriod;
  for (std::size_t i = 0; i < static_cast<std::size_t>(kDuration * kRate); ++i) {
    const double t = static_cast<double>(i) / kRate;
    r.reference.value.push_back(kAmplitude * std::sin(w * t) + referenceNoise.next());
    r.device.value.push_back(kGain * kAmplitude * std::sin(w * t + kPhaseDeg * kPi / 180.0) +
                             deviceNoise.next());
  }
  return r;
}

struct MonteCarlo {
  double sdGain = 0.0, sdPhase = 0.0;              // empirical, over the records
  double meanUGain = 0.0, meanUPhase = 0.0;        // reported, averaged
  double coverageGain = 0.0, coveragePhase = 0.0;  // |estimate - truth| <= 2 u
  double naiveUGain = 0.0;  // white-noise formula from the residual's RMS: sigma_r sqrt(2/N) / A
};

MonteCarlo monteCarlo(double sigmaReference, double sigmaDevice, double rho) {
  Noise nx(sigmaReference, rho, 11), ny(sigmaDevice, rho, 12);
  MonteCarlo mc;
  double sumK = 0.0, sumK2 = 0.0, sumP = 0.0, sumP2 = 0.0;
  for (std::size_t r = 0; r < kRecords; ++r) {
    const Run run = noisyRun(nx, ny);
    const LinearityPoint p = measureLinearity(run.reference, run.device, kPeriod, kAmplitude);
    const double dk = p.gain - kGain, dp = p.phase_deg - kPhaseDeg;
    sumK += dk, sumK2 += dk * dk, sumP += dp, sumP2 += dp * dp;
    mc.meanUGain += p.uGain, mc.meanUPhase += p.uPhase_deg;
    mc.coverageGain += std::abs(dk) <= 2.0 * p.uGain ? 1.0 : 0.0;
    mc.coveragePhase += std::abs(dp) <= 2.0 * p.uPhase_deg ? 1.0 : 0.0;
    mc.naiveUGain += p.residual_deg * std::sqrt(2.0 / (kDuration * kRate)) / kAmplitude;
  }
  const auto n = static_cast<double>(kRecords);
  mc.sdGain = std::sqrt((sumK2 - sumK * sumK / n) / (n - 1.0));
  mc.sdPhase = std::sqrt((sumP2 - sumP * sumP / n) / (n - 1.0));
  mc.meanUGain /= n, mc.meanUPhase /= n, mc.naiveUGain /= n;
  mc.coverageGain /= n, mc.coveragePhase /= n;
  return mc;
}

QString describe(const MonteCarlo& mc) {
  return QString("u(K)/sd(K) %1, u(phase)/sd(phase) %2, coverage K %3, phase %4, naive/sd %5")
      .arg(mc.meanUGain / mc.sdGain)
      .arg(mc.meanUPhase / mc.sdPhase)
      .arg(mc.coverageGain)
      .arg(mc.coveragePhase)
      .arg(mc.naiveUGain / mc.sdGain);
}

void verifyAgreement(const MonteCarlo& mc) {
  qInfo("%s", qPrintable(describe(mc)));
  QVERIFY2(std::abs(mc.meanUGain / mc.sdGain - 1.0) <= 0.15, qPrintable(describe(mc)));
  QVERIFY2(std::abs(mc.meanUPhase / mc.sdPhase - 1.0) <= 0.15, qPrintable(describe(mc)));
  QVERIFY2(mc.coverageGain >= 0.93 && mc.coverageGain <= 0.97, qPrintable(describe(mc)));
  QVERIFY2(mc.coveragePhase >= 0.93 && mc.coveragePhase <= 0.97, qPrintable(describe(mc)));
}

}  // namespace

class TestLinearityUncertainty : public QObject {
  Q_OBJECT
 private slots:
  void whiteNoise() {
    // 0.02 deg on the reference, 0.05 deg on the device. Least-squares theory (N = 2000 samples
    // on 40 whole cycles): var(K) / K^2 = (2 / N) (s_x^2 / A_x^2 + s_y^2 / A_y^2).
    const double sx = 0.02, sy = 0.05, n = kDuration * kRate;
    const MonteCarlo mc = monteCarlo(sx, sy, 0.0);
    verifyAgreement(mc);
    const double theory = kGain * std::sqrt(2.0 / n *
                                            (sx * sx / (kAmplitude * kAmplitude) +
                                             sy * sy / (kGain * kGain * kAmplitude * kAmplitude)));
    QVERIFY2(std::abs(mc.meanUGain / theory - 1.0) < 0.05,
             qPrintable(QString::number(mc.meanUGain / theory)));
    // The phase's u in rad equals K's relative u (circular noise).
    QVERIFY(std::abs(mc.meanUPhase * kPi / 180.0 / (mc.meanUGain / kGain) - 1.0) < 0.02);
  }

  void colouredNoise() {
    // AR(1), rho = 0.9 at 10 Hz (correlation time 1 s): at 0.2 Hz its spectral level is 7.9
    // times the white level of the same variance, (1 - rho^2) / |1 - rho e^(-j w)|^2, so the
    // white-noise u (from the residual's RMS over N samples) is 2.8 times too small; the
    // spectral level near f0 gets it right.
    const MonteCarlo mc = monteCarlo(0.0, 0.05, 0.9);
    verifyAgreement(mc);
    QVERIFY2(mc.naiveUGain / mc.sdGain < 0.85, qPrintable(describe(mc)));
  }

  void commonNoiseIsNoErrorOfK() {
    // Motion the encoder and the sensor both see (here coloured noise on the stand's angle,
    // passed by the device with its gain and a 0.2 s delay) is not an error of K: the residuals'
    // cross-spectrum takes it out of u(K), which would otherwise be sqrt(2) times the level.
    Noise n(0.05, 0.9, 5);
    const std::size_t delay = static_cast<std::size_t>(0.2 * kRate);
    std::vector<double> stand;
    const double w = 2.0 * kPi / kPeriod;
    for (std::size_t i = 0; i < static_cast<std::size_t>(kDuration * kRate) + delay; ++i)
      stand.push_back(kAmplitude * std::sin(w * static_cast<double>(i) / kRate) + n.next());
    Run r;
    r.reference.value.assign(stand.begin() + static_cast<std::ptrdiff_t>(delay), stand.end());
    for (std::size_t i = 0; i + delay < stand.size(); ++i)
      r.device.value.push_back(kGain * stand[i]);
    const LinearityPoint p = measureLinearity(r.reference, r.device, kPeriod, kAmplitude);
    // The reference's residual level; the device's is K^2 times it. Taken as uncorrelated:
    // var(K) = K^2 (2 / N) (P / A^2 + K^2 P / (K A)^2).
    const SineFit fx = fitSine(r.reference, 1.0 / kPeriod);
    double level = 0.0;
    for (const auto& v : fx.components[0].residualSpectrum) level += std::norm(v);
    level /= static_cast<double>(fx.components[0].residualSpectrum.size());
    const double uncorrelated = kGain * std::sqrt(2.0 * level * 2.0 / (kDuration * kRate)) /
                                kAmplitude;  // reference and device alike
    QVERIFY2(std::abs(p.gain - kGain) < 0.1 * uncorrelated,
             qPrintable(QString("K %1, u %2").arg(p.gain).arg(uncorrelated)));
    QVERIFY2(p.uGain < 0.1 * uncorrelated,
             qPrintable(QString("u(K) %1, uncorrelated %2").arg(p.uGain).arg(uncorrelated)));
  }

  void noiseFreeRunHasZeroUncertainty() {
    Noise none(0.0, 0.0, 1);
    const Run run = noisyRun(none, none);
    const LinearityPoint p = measureLinearity(run.reference, run.device, kPeriod, kAmplitude);
    QVERIFY(p.uGain < 1e-12 && p.uPhase_deg < 1e-10);
    QCOMPARE(p.uDof, 2.0 * static_cast<double>(kNeighbourBins));
    QCOMPARE(p.decision, dsp::Decision::Pass);
  }
};

QTEST_APPLESS_MAIN(TestLinearityUncertainty)
#include "tst_linearity_uncertainty.moc"
