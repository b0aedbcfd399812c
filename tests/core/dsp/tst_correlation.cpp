// FFT correlations against the direct O(N M) sums, which are the definition.
#include <QtTest>

#include "dsp/correlation.h"
#include "dsp/error.h"
#include "signals.h"

using namespace rb;

namespace {

double directCross(const std::vector<double>& x, const std::vector<double>& y, std::size_t k) {
  double s = 0.0;
  for (std::size_t n = 0; n + k < x.size(); ++n) s += x[n] * y[n + k];
  return s / static_cast<double>(x.size());
}

}  // namespace

class TestCorrelation : public QObject {
  Q_OBJECT
 private slots:
  void matchesDirectSums_data() {
    QTest::addColumn<int>("length");
    QTest::addColumn<int>("maxLag");
    QTest::addColumn<int>("minFft");
    QTest::newRow("short, fast length") << 101 << 20 << 0;
    QTest::newRow("prime length") << 997 << 300 << 0;
    QTest::newRow("lag N-1") << 64 << 63 << 0;
    QTest::newRow("padded to 4096") << 500 << 100 << 4096;
    QTest::newRow("padded to odd 3001") << 500 << 100 << 3001;
  }
  void matchesDirectSums() {
    QFETCH(int, length);
    QFETCH(int, maxLag);
    QFETCH(int, minFft);
    const auto n = static_cast<std::size_t>(length);
    const auto m = static_cast<std::size_t>(maxLag);
    const auto x = test::whiteNoise(1.0, n, 1);
    auto y = test::whiteNoise(0.5, n, 2);
    for (std::size_t i = 3; i < n; ++i) y[i] += 0.8 * x[i - 3];  // y lags x by 3 samples
    dsp::Correlator c(n, m, static_cast<std::size_t>(minFft));
    const auto set = c.correlate(x, y);
    const auto auto_x = c.autocorrelate(x);
    for (std::size_t k = 0; k <= m; ++k) {
      // Tolerance: FFT round-off, ~1e-15 relative to R(0) per log2(L) stage.
      QVERIFY(std::fabs(set.rx[k] - directCross(x, x, k)) < 1e-12);
      QVERIFY(std::fabs(auto_x[k] - directCross(x, x, k)) < 1e-12);
      QVERIFY(std::fabs(set.ry[k] - directCross(y, y, k)) < 1e-12);
      QVERIFY(std::fabs(set.rxy[k] - directCross(x, y, k)) < 1e-12);
      QVERIFY(std::fabs(set.ryx[k] - directCross(y, x, k)) < 1e-12);
    }
    // The known 3-sample lag is where the cross-correlation peaks.
    const auto peak = std::max_element(set.rxy.begin(), set.rxy.end()) - set.rxy.begin();
    QCOMPARE(peak, 3);
  }

  void errorCorrelationIsAutocorrelationOfError() {
    // Eq. (2) is linear: R_y + R_x - R_xy - R_yx must equal R_e of e = y - x exactly.
    const std::size_t n = 2000, m = 150;
    const auto x = test::whiteNoise(2.0, n, 3);
    auto y = x;
    const auto noise = test::whiteNoise(0.1, n, 4);
    for (std::size_t i = 0; i < n; ++i) y[i] = 0.99 * x[i] + noise[i];
    std::vector<double> e(n);
    for (std::size_t i = 0; i < n; ++i) e[i] = y[i] - x[i];
    dsp::Correlator c(n, m);
    const auto re = c.correlate(x, y).errorCorrelation();
    const auto direct = c.autocorrelate(e);
    for (std::size_t k = 0; k <= m; ++k) QVERIFY(std::fabs(re[k] - direct[k]) < 1e-12);
  }

  void rejectsBadArguments() {
    QVERIFY_THROWS_EXCEPTION(rb::Error, dsp::Correlator(1, 0));
    QVERIFY_THROWS_EXCEPTION(rb::Error, dsp::Correlator(10, 10));
    dsp::Correlator c(10, 3);
    const std::vector<double> shorter(9, 0.0), ok(10, 0.0);
    QVERIFY_THROWS_EXCEPTION(rb::Error, c.correlate(shorter, ok));
  }
};

QTEST_APPLESS_MAIN(TestCorrelation)
#include "tst_correlation.moc"
