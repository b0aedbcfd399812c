// CSV import: the variants labs produce, and every kind of bad input the issue names.
#include <sys/stat.h>
#include <QtTest>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <random>
#include <thread>

#include "io/csv_reader.h"
#include "test_data.h"

using namespace rb;

namespace {

void writeFile(const QString& path, const QByteArray& text) {
  QFile f(path);
  QVERIFY(f.open(QIODevice::WriteOnly));
  QCOMPARE(f.write(text), text.size());
}

}  // namespace

class TestCsvReader : public QObject {
  Q_OBJECT
 private slots:
  void readsVariants_data() {
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<QString>("column");
    QTest::addColumn<double>("secondTime");
    QTest::addColumn<double>("secondValue");
    QTest::newRow("comma, seconds")
        << QByteArray("time_s,roll_deg\n0,1.5\n0.1,-2.25\n") << "" << 0.1 << -2.25;
    QTest::newRow("semicolon, decimal comma")
        << QByteArray("t;roll\n0,0;1,5\n0,1;-2,25\n") << "" << 0.1 << -2.25;
    QTest::newRow("tab, CRLF, BOM")
        << QByteArray("\xEF\xBB\xBFtime\troll\r\n0\t1\r\n0.5\t2\r\n") << "" << 0.5 << 2.0;
    QTest::newRow("ISO time, skips t_rel_s")
        << QByteArray(
               "utc_iso,t_rel_s,roll_deg\n2014-08-01T00:00:00.951000Z,0,0.58\n"
               "2014-08-01T00:00:01.951000Z,1,0.5\n")
        << "" << 1406851201.951 << 0.5;
    QTest::newRow("named column, quoted header")
        << QByteArray("\"time\",\"pitch\",\"roll\"\n0,9,1\n1,9,2\n") << "roll" << 1.0 << 2.0;
    QTest::newRow("ISO with offset")
        << QByteArray("time,roll\n2020-01-01 03:00:00+03:00,1\n2020-01-01T00:00:02Z,2\n") << ""
        << 1577836802.0 << 2.0;
    QTest::newRow("blank trailing lines")
        << QByteArray("time,roll\n0,1\n1,2\n\n\n") << "" << 1.0 << 2.0;
  }
  void readsVariants() {
    QFETCH(QByteArray, text);
    QFETCH(QString, column);
    QFETCH(double, secondTime);
    QFETCH(double, secondValue);
    io::CsvOptions o;
    o.valueColumn = column.toStdString();
    const auto r = io::parseAngleRecord(text.toStdString(), "test.csv", o);
    QCOMPARE(r.series.size(), std::size_t(2));
    QVERIFY(std::fabs(r.series.time_s[1] - secondTime) < 1e-6);
    QCOMPARE(r.series.value[1], secondValue);
  }

  void rejectsBadInput_data() {
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<QString>("message");
    QTest::newRow("empty") << QByteArray() << "bad.csv: the file is empty";
    QTest::newRow("only blank lines") << QByteArray("\n\n") << "bad.csv: the file is empty";
    QTest::newRow("header only") << QByteArray("time,roll\n") << "bad.csv:2: no data rows";
    QTest::newRow("no header") << QByteArray("0,1\n1,2\n") << "bad.csv:1: expected a header row";
    QTest::newRow("NaN") << QByteArray("time,roll\n0,1\n1,nan\n")
                         << "bad.csv:3: column 'roll': 'nan' is not a finite";
    QTest::newRow("text in numeric column") << QByteArray("time,roll\n0,1\n1,abc\n")
                                            << "bad.csv:3: column 'roll': 'abc' is not a number";
    QTest::newRow("non-monotonic time")
        << QByteArray("time,roll\n0,1\n2,1\n1,1\n") << "bad.csv:4: time 1 s is not after";
    QTest::newRow("binary garbage") << QByteArray("\x7f\x45\x4c\x46\x02\x01\x00\x00garbage", 16)
                                    << "bad.csv: not a text file (NUL byte at offset 6)";
    QTest::newRow("absurd value") << QByteArray("time,roll\n0,1\n1,1e30\n")
                                  << "bad.csv:3: column 'roll': 1e+30 is outside";
    QTest::newRow("short row") << QByteArray("time,roll,pitch\n0,1,2\n1,2\n")
                               << "bad.csv:3: 2 fields, but the header has 3";
    QTest::newRow("unknown column") << QByteArray("time,roll\n0,1\n") << "no column named 'heave'";
    QTest::newRow("no numeric column")
        << QByteArray("time,name\n0,abc\n") << "bad.csv:2: no numeric angle column";
    QTest::newRow("bad ISO later") << QByteArray("time,roll\n2020-01-01T00:00:00Z,1\nyesterday,2\n")
                                   << "bad.csv:3: column 'time': 'yesterday' is not an ISO-8601";
  }
  void rejectsBadInput() {
    QFETCH(QByteArray, text);
    QFETCH(QString, message);
    io::CsvOptions o;
    if (QTest::currentDataTag() == QString("unknown column")) o.valueColumn = "heave";
    try {
      io::parseAngleRecord(std::string(text.constData(), static_cast<std::size_t>(text.size())),
                           "bad.csv", o);
      QFAIL("no exception");
    } catch (const io::CsvError& e) {
      QVERIFY2(QString(e.what()).contains(message), e.what());
    }
  }

  void missingFileNamesTheFile() {
    try {
      io::readAngleRecord("/nonexistent/dir/missing.csv");
      QFAIL("no exception");
    } catch (const io::CsvError& e) {
      QVERIFY2(QString(e.what()).startsWith("/nonexistent/dir/missing.csv: cannot open"), e.what());
    }
  }

  // A file larger than the parser's release step (4 MB) is mapped and handed back as it is read:
  // every row still arrives, and an error near the end names its line.
  void readsALargeFileAndNamesALateLine() {
    QTemporaryDir dir;
    const QString path = dir.filePath("large.csv");
    constexpr int rows = 400000;  // about 7 MB
    QByteArray text = "time_s,roll_deg,pitch_deg\n";
    for (int i = 0; i < rows; ++i)
      text += QByteArray::number(i * 0.001, 'f', 3) + "," +
              QByteArray::number(i % 1000 * 0.01, 'f', 6) + ",0.5\n";
    writeFile(path, text);
    const auto r = io::readAngleRecord(path.toStdString());
    QCOMPARE(r.series.size(), std::size_t(rows));
    QCOMPARE(r.valueColumn, std::string("roll_deg"));
    QCOMPARE(r.series.value[rows - 1], 9.99);  // the last row: 399.999,9.990000,0.5
    QCOMPARE(r.series.time_s[rows - 1], 399.999);
    writeFile(path, text + "400.000,abc,0.5\n");
    try {
      io::readAngleRecord(path.toStdString());
      QFAIL("no exception");
    } catch (const io::CsvError& e) {
      const std::string expected = path.toStdString() + ":" + std::to_string(rows + 2) +
                                   ": column 'roll_deg': 'abc' is not a number";
      QCOMPARE(std::string(e.what()), expected);
    }
  }

  // A NUL byte megabytes into the file, where the parser meets it (in a number, in a column it
  // skips, or inside one row of 9 MB), still makes the file binary, at its exact offset, whether
  // the text is a mapped file or in memory.
  void namesALateNulByteAsBinary_data() {
    QTest::addColumn<QByteArray>("before");  // the text before the NUL byte, after the rows
    QTest::addColumn<QByteArray>("after");
    QTest::newRow("in the time") << QByteArray("600") << QByteArray(",1,a\n1000,1,a\n");
    QTest::newRow("in a skipped column") << QByteArray("600,1,a") << QByteArray("b\n1000,1,a\n");
    QTest::newRow("in a 9 MB row") << "500.000,\"" + QByteArray(9 << 20, 'x') << QByteArray("\n");
  }
  void namesALateNulByteAsBinary() {
    QFETCH(QByteArray, before);
    QFETCH(QByteArray, after);
    QByteArray text = "time_s,roll_deg,note\n";
    for (int i = 0; i < 500000; ++i)  // about 8 MB
      text += QByteArray::number(i * 0.001, 'f', 3) + ",0.25,a\n";
    text += before;
    const std::string expected =
        ": not a text file (NUL byte at offset " + std::to_string(text.size()) + ")";
    text += QByteArray(1, '\0') + after;
    QTemporaryDir dir;
    const QString path = dir.filePath("late_nul.csv");
    writeFile(path, text);
    for (bool mapped : {true, false}) {
      try {
        if (mapped)
          io::readAngleRecord(path.toStdString());
        else
          io::parseAngleRecord(std::string(text.constData(), static_cast<std::size_t>(text.size())),
                               "late_nul.csv");
        QFAIL("no exception");
      } catch (const io::CsvError& e) {
        const std::string source = mapped ? path.toStdString() : std::string("late_nul.csv");
        QCOMPARE(std::string(e.what()), source + expected);
      }
    }
  }

  // A pipe cannot be mapped: it is read to its end, with the same result as the file.
  void readsFromAPipe() {
    QTemporaryDir dir;
    const QString path = dir.filePath("fifo.csv");
    QVERIFY(::mkfifo(path.toLocal8Bit().constData(), 0600) == 0);
    const QByteArray text = "t;roll\n0,0;1,5\n0,1;-2,25\n";
    std::thread writer([&] { writeFile(path, text); });
    const auto r = io::readAngleRecord(path.toStdString());
    writer.join();
    QCOMPARE(r.series.size(), std::size_t(2));
    QCOMPARE(r.series.value[1], -2.25);
    QVERIFY(r.decimalComma);
  }

  void emptyFileIsRefused() {
    QTemporaryDir dir;
    const QString path = dir.filePath("empty.csv");
    writeFile(path, {});
    try {
      io::readAngleRecord(path.toStdString());
      QFAIL("no exception");
    } catch (const io::CsvError& e) {
      QCOMPARE(std::string(e.what()), path.toStdString() + ": the file is empty");
    }
  }

  // The reader's own path for plain decimals must give the correctly rounded double, bit for bit
  // what std::from_chars (correctly rounded, IEEE 754) gives: random digit strings around the
  // path's limits (15-18 digits, 2^53, 22 decimals), signs, a decimal comma, and the forms it
  // leaves to from_chars (exponents, '+', no digit before or after the point).
  void plainDecimalsAreCorrectlyRounded() {
    std::mt19937_64 random(20261221);
    std::vector<std::string> numbers = {"9007199254740992",
                                        "9007199254740993",
                                        "-0.0",
                                        "0.9007199254740993",
                                        "0.0000000000000000000001",
                                        "0.00000000000000000000001",
                                        "123456789012345678",
                                        "1.",
                                        ".5",
                                        "-.25",
                                        "+2.5",
                                        "1e-3",
                                        "6.02E23",
                                        "0"};
    for (int i = 0; i < 200000; ++i) {
      std::string s = random() % 2 ? "-" : "";
      const int whole = 1 + static_cast<int>(random() % 10), decimals = random() % 24;
      for (int k = 0; k < whole; ++k) s += static_cast<char>('0' + random() % 10);
      if (decimals > 0) s += '.';
      for (int k = 0; k < decimals; ++k) s += static_cast<char>('0' + random() % 10);
      numbers.push_back(s);
    }
    for (const bool comma : {false, true}) {
      std::string text = comma ? "t;roll\n" : "t,roll\n";
      for (std::size_t i = 0; i < numbers.size(); ++i) {
        std::string v = numbers[i];
        if (comma) std::replace(v.begin(), v.end(), '.', ',');
        text += std::to_string(i) + (comma ? ";" : ",") + v + "\n";
      }
      io::CsvOptions options;
      options.maxAbsValue = INFINITY;
      const auto r = io::parseAngleRecord(text, "digits.csv", options);
      QCOMPARE(r.series.size(), numbers.size());
      for (std::size_t i = 0; i < numbers.size(); ++i) {
        const std::string& s = numbers[i];
        const auto* first = s.data() + (s.front() == '+' ? 1 : 0);
        double expected = 0.0;
        const auto [end, ec] = std::from_chars(first, s.data() + s.size(), expected);
        QVERIFY2(ec == std::errc() && end == s.data() + s.size(), s.c_str());
        if (std::bit_cast<std::uint64_t>(r.series.value[i]) !=
            std::bit_cast<std::uint64_t>(expected))
          QFAIL(qPrintable(QString("%1: %2, from_chars %3")
                               .arg(QString::fromStdString(s))
                               .arg(r.series.value[i], 0, 'g', 17)
                               .arg(expected, 0, 'g', 17)));
      }
    }
  }

  void readsTheRealLoggerCsv() {
    const QString path =
        test::dataPath("field/openrvdas_LMG1903_seapath/psxn23_roll_pitch_heading_heave.csv");
    RB_REQUIRE_DATA(path);
    RB_LOAD(r, io::readAngleRecord(path.toStdString()));
    QCOMPARE(r.timeColumn, std::string("utc_iso"));
    QCOMPARE(r.valueColumn, std::string("roll_deg"));
    QCOMPARE(r.series.size(), std::size_t(2000));  // PROVENANCE.txt: 2000 sentences
    double sum = 0;
    for (double v : r.series.value) sum += v;
    QVERIFY(std::fabs(sum / 2000 - (-0.2404)) < 1e-4);  // PROVENANCE.txt: mean -0.2404
    QVERIFY(std::fabs(r.series.time_s.back() - r.series.time_s.front() - 1999.065) < 1e-3);
  }
};

QTEST_APPLESS_MAIN(TestCsvReader)
#include "tst_csv_reader.moc"
