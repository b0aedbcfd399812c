// The deviations, their noise identification and 68.3 % intervals against Stable32 1.60 on the
// two records AllanTools tests with (tests/data/oracles, PROVENANCE.txt there): PHASE.DAT (phase
// data, 1001 points) and a real 10 MHz OCXO (frequency data, 19982 points at 1 s).
// Tolerances, from the issue and the oracle's own precision (5 significant digits printed):
//   sigma relative 2e-4; interval bounds relative 1e-2.
#include <QtTest>
#include <cmath>
#include <fstream>
#include <sstream>

#include "io/column_text.h"
#include "io/csv_reader.h"
#include "noise/deviations.h"
#include "noise/edf.h"
#include "noise/noise_id.h"

using namespace rb::noise;

namespace {

struct Row {
  int m;
  double tau;
  long n;
  int alpha;
  double lower, sigma, upper;
};

QString oracle(const char* relative) {
  return QStringLiteral(ROLLBENCH_TEST_DATA "/oracles/") + relative;
}

// Stable32's result table: '#' lines, then AF Tau # Alpha MinSigma Sigma MaxSigma.
std::vector<Row> readStable32(const QString& path) {
  std::ifstream in(path.toStdString());
  std::vector<Row> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    Row r{};
    if (s >> r.m >> r.tau >> r.n >> r.alpha >> r.lower >> r.sigma >> r.upper) rows.push_back(r);
  }
  return rows;
}

bool close(double a, double b, double rel) {
  return std::fabs(a - b) <= rel * std::fabs(b);
}

struct Record {
  std::vector<double> data, phase;
  DataKind kind;
};

Record loadPhaseDat() {
  Record r;
  r.data = rb::io::readColumnText(oracle("allantools_phasedat_stable32/PHASE.DAT").toStdString());
  r.phase = r.data;
  r.kind = DataKind::Phase;
  return r;
}

Record loadOcxo() {
  Record r;
  auto hz = rb::io::readColumnText(
      oracle("allantools_ocxo_real_stable32/ocxo_frequency.txt").toStdString());
  for (double f : hz) r.data.push_back((f - 1.0e7) / 1.0e7);  // fractional frequency
  r.phase = frequencyToPhase(r.data, 1.0);
  r.kind = DataKind::Frequency;
  return r;
}

int maxDifferences(Deviation d) {
  return d == Deviation::Hdev || d == Deviation::Ohdev ? 3 : 2;
}

}  // namespace

class TestAllanStable32 : public QObject {
  Q_OBJECT

 private:
  int b1Differences_ = 0, intervalsChecked_ = 0;

  // Every row of a Stable32 table: n exactly, sigma (when checkSigma) to 2e-4, the noise type,
  // and the 68.3 % interval to 1e-2.
  void checkTable(const Record& rec, Deviation d, const QString& file, bool checkSigma,
                  bool intervalRelativeToSigma) {
    QVERIFY2(QFile::exists(file), qPrintable("missing oracle file " + file));
    const auto rows = readStable32(file);
    QVERIFY2(!rows.empty(), qPrintable("no rows in " + file));
    for (const auto& row : rows) {
      const auto v = deviation(d, rec.phase, 1.0, row.m);
      const QString where = QStringLiteral("%1 m=%2").arg(file.section('/', -1)).arg(row.m);
      QVERIFY2(v.n == row.n,
               qPrintable(where + QStringLiteral(": n %1, Stable32 %2").arg(v.n).arg(row.n)));
      if (checkSigma)
        QVERIFY2(close(v.sigma, row.sigma, 2e-4),
                 qPrintable(where +
                            QStringLiteral(": sigma %1, Stable32 %2").arg(v.sigma).arg(row.sigma)));
      if (row.lower <= 0) continue;  // Stable32 gave no interval here
      // Noise type: where at least 30 averages remain, Stable32 and we both use the lag-1
      // autocorrelation and must agree exactly. Below that Stable32 falls back to B1 / R(n),
      // whose choices on so few points also depend on the deviation type in ways its manual does
      // not state; there the interval is checked with Stable32's alpha (as AllanTools does) and
      // a differing alpha of ours is only counted.
      const auto id = identifyNoise(rec.data, rec.kind, rec.phase, 1.0, row.m, maxDifferences(d));
      int alpha = id.alpha;
      if (id.method == NoiseIdMethod::Lag1Acf) {
        QVERIFY2(
            id.alpha == row.alpha,
            qPrintable(where +
                       QStringLiteral(": alpha %1, Stable32 %2").arg(id.alpha).arg(row.alpha)));
      } else if (id.alpha != row.alpha) {
        ++b1Differences_;
        alpha = row.alpha;
      }
      ++intervalsChecked_;
      const double edf = equivalentDegreesOfFreedom(d, alpha, row.m, rec.phase.size());
      const auto ci = chiSquareInterval(v.sigma, edf, kOneSigmaConfidence);
      // TOTDEV: Stable32 prints a bias-corrected sigma beside its interval; compare the bounds
      // relative to each side's own sigma.
      const double lo = intervalRelativeToSigma ? ci.lower / v.sigma * row.sigma : ci.lower;
      const double hi = intervalRelativeToSigma ? ci.upper / v.sigma * row.sigma : ci.upper;
      QVERIFY2(
          close(lo, row.lower, 1e-2),
          qPrintable(where + QStringLiteral(": lower %1, Stable32 %2").arg(lo).arg(row.lower)));
      QVERIFY2(
          close(hi, row.upper, 1e-2),
          qPrintable(where + QStringLiteral(": upper %1, Stable32 %2").arg(hi).arg(row.upper)));
    }
  }

 private slots:
  void cleanupTestCase() {
    qInfo("%d intervals checked; %d taus in the B1 region where our alpha differs from Stable32's",
          intervalsChecked_, b1Differences_);
  }

  void phaseDat_data() {
    QTest::addColumn<QString>("name");
    for (const char* n : {"adev", "oadev", "mdev", "tdev", "hdev", "ohdev", "totdev"})
      QTest::newRow(n) << QString(n);
  }
  void phaseDat() {
    QFETCH(QString, name);
    const auto d = deviationFromName(name.toStdString());
    Record rec;
    try {
      rec = loadPhaseDat();
    } catch (const std::exception& e) {
      QFAIL(e.what());
    }
    QCOMPARE(rec.data.size(), std::size_t(1001));  // PROVENANCE.txt: 1001 phase values
    checkTable(rec, d,
               oracle("allantools_phasedat_stable32/phase_dat_" + name.toLatin1() + "_octave.txt"),
               true, false);
    checkTable(rec, d, oracle("allantools_phasedat_stable32/phase_dat_" + name.toLatin1() + ".txt"),
               true, false);
  }

  void ocxo_data() {
    QTest::addColumn<QString>("name");
    for (const char* n : {"adev", "oadev", "mdev", "tdev", "hdev", "ohdev", "totdev"})
      QTest::newRow(n) << QString(n);
  }
  void ocxo() {
    QFETCH(QString, name);
    const auto d = deviationFromName(name.toStdString());
    Record rec;
    try {
      rec = loadOcxo();
    } catch (const std::exception& e) {
      QFAIL(e.what());
    }
    QCOMPARE(rec.data.size(), std::size_t(19982));  // PROVENANCE.txt: 19982 samples
    // The all-tau tables are the oracle of sigma. Stable32's octave runs with intervals printed
    // sigma 5e-4 higher for OADEV, MDEV, TDEV, OHDEV and TOTDEV (AllanTools compares those at
    // 2e-3): there the bounds are compared relative to each side's own sigma.
    const bool sameSigma = d == Deviation::Adev || d == Deviation::Hdev;
    checkTable(rec, d,
               oracle("allantools_ocxo_real_stable32/stable32_" + name.toLatin1() + "_alltau.txt"),
               true, false);
    checkTable(rec, d, oracle("allantools_ocxo_real_stable32/" + name.toLatin1() + "_octave.txt"),
               sameSigma, !sameSigma);
  }
};

QTEST_APPLESS_MAIN(TestAllanStable32)
#include "tst_allan_stable32.moc"
