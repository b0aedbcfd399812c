// Chi-square quantiles against published tables (Abramowitz & Stegun, Table 26.8; NIST
// Engineering Statistics Handbook, 1.3.6.7.4), to the tables' 4-5 significant figures.
#include <QtTest>

#include "dsp/error.h"
#include "dsp/statistics.h"

using namespace rb;

class TestStatistics : public QObject {
  Q_OBJECT
 private slots:
  void chiSquareQuantiles_data() {
    QTest::addColumn<double>("nu");
    QTest::addColumn<double>("p");
    QTest::addColumn<double>("expected");
    QTest::newRow("nu=1 p=0.975") << 1.0 << 0.975 << 5.0239;
    QTest::newRow("nu=1 p=0.025") << 1.0 << 0.025 << 0.000982;
    QTest::newRow("nu=10 p=0.975") << 10.0 << 0.975 << 20.483;
    QTest::newRow("nu=10 p=0.025") << 10.0 << 0.025 << 3.247;
    QTest::newRow("nu=30 p=0.95") << 30.0 << 0.95 << 43.773;
    QTest::newRow("nu=100 p=0.975") << 100.0 << 0.975 << 129.561;
    QTest::newRow("nu=100 p=0.025") << 100.0 << 0.025 << 74.222;
  }
  void chiSquareQuantiles() {
    QFETCH(double, nu);
    QFETCH(double, p);
    QFETCH(double, expected);
    const double q = dsp::chiSquareQuantile(nu, p);
    QVERIFY2(std::fabs(q / expected - 1.0) < 5e-4, qPrintable(QString::number(q, 'g', 8)));
  }

  void gammaPIsTheExponentialCdfForAOne() {
    for (double x : {0.01, 0.5, 1.0, 3.0, 20.0})
      QVERIFY(std::fabs(dsp::regularizedGammaP(1.0, x) - (1.0 - std::exp(-x))) < 1e-13);
  }

  void momentsArePopulationMoments() {
    const std::vector<double> v{1.0, 2.0, 3.0, 4.0};
    QCOMPARE(dsp::mean(v), 2.5);
    QCOMPARE(dsp::variance(v), 1.25);
  }

  void rejectsBadArguments() {
    QVERIFY_THROWS_EXCEPTION(rb::Error, dsp::chiSquareQuantile(0.0, 0.5));
    QVERIFY_THROWS_EXCEPTION(rb::Error, dsp::chiSquareQuantile(3.0, 1.0));
  }
};

QTEST_APPLESS_MAIN(TestStatistics)
#include "tst_statistics.moc"
