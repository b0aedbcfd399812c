// Sensor frame parsing on the real fixtures and logs, framing invariance and a corruption fuzz.
#include <QFile>
#include <QTest>
#include <cmath>
#include <cstring>
#include <random>

#include "frames/frame_encoder.h"
#include "frames/frame_parser.h"
#include "frames/frame_reader.h"
#include "frames/nmea.h"
#include "test_data.h"

using namespace rb::hw;

namespace {

QString data(const char* path) {
  return rb::test::dataPath(QString::fromUtf8(path));
}

// Empty when the file cannot be read: each test checks its files first with RB_REQUIRE_DATA.
QByteArray readAll(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

std::vector<SensorFrame> decode(const QByteArray& bytes, SensorFormat format,
                                FrameCounters* counters = nullptr, std::size_t piece = 0) {
  ParserOptions o;
  o.format = format;
  FrameReader reader(o);
  std::vector<SensorFrame> frames;
  auto take = [&](const SensorFrame& f, std::size_t) { frames.push_back(f); };
  const std::string_view all(bytes.constData(), bytes.size());
  if (piece == 0) reader.feed(all, take);
  for (std::size_t i = 0; piece && i < all.size(); i += piece)
    reader.feed(all.substr(i, piece), take);
  if (counters) *counters = reader.counters();
  return frames;
}

// The CSV column `name` of a tests/data file, as numbers (rows of the extraction scripts).
std::vector<double> csvColumn(const QString& path, const QString& name) {
  const auto lines = QString::fromUtf8(readAll(path)).split('\n', Qt::SkipEmptyParts);
  if (lines.isEmpty()) return {};
  const int column = lines.first().split(',').indexOf(name);
  std::vector<double> values;
  for (qsizetype i = 1; i < lines.size(); ++i)
    values.push_back(lines[i].split(',').value(column).toDouble());
  return values;
}

}  // namespace

class TestFrames : public QObject {
  Q_OBJECT
 private slots:
  void pynmeaFixtures_data();
  void pynmeaFixtures();
  void tss1Layout();
  void realSeapathLogs_data();
  void realSeapathLogs();
  void pashrCapture();
  void xdrHeelTrim();
  void tntXdrPitchRoll();
  void bytewiseEqualsOneWrite_data();
  void bytewiseEqualsOneWrite();
  void encodeParseRoundTrip_data();
  void encodeParseRoundTrip();
  void corruptedFramesNeverAccepted_data();
  void corruptedFramesNeverAccepted();
  void garbageNeverCrashes();
  void axisOptions();
};

void TestFrames::pynmeaFixtures_data() {
  QTest::addColumn<int>("format");
  QTest::addColumn<QString>("sentence");
  QTest::addColumn<double>("roll");
  QTest::addColumn<double>("pitch");
  QTest::addColumn<double>("heading");
  // Expected fields transcribed in attitude_fixtures.csv (pynmea2's asserts).
  QTest::newRow("PASHR") << int(SensorFormat::Pashr)
                         << "$PASHR,130533.620,0.311,T,-80.467,-1.395,0.25,0.066,0.067,0.215,2,3*12"
                         << -80.467 << -1.395 << 0.311;
  QTest::newRow("PASHR empty heave")
      << int(SensorFormat::Pashr)
      << "$PASHR,130533.620,0.311,T,-80.467,-1.395,,0.066,0.067,0.215,2,3*0B" << -80.467 << -1.395
      << 0.311;
  QTest::newRow("PASHR 2-decimal time")
      << int(SensorFormat::Pashr)
      << "$PASHR,130533.62,0.311,T,-80.467,-1.395,,0.066,0.067,0.215,2,3*3B" << -80.467 << -1.395
      << 0.311;
  QTest::newRow("PRDID pitch first")
      << int(SensorFormat::Prdid) << "$PRDID,-1.31,7.81,47.31*68" << 7.81 << -1.31 << 47.31;
  QTest::newRow("PSXN,23") << int(SensorFormat::Psxn23) << "$PSXN,23,0.30,-0.97,298.57,0.13*1B"
                           << 0.30 << -0.97 << 298.57;
}

void TestFrames::pynmeaFixtures() {
  QFETCH(int, format);
  QFETCH(QString, sentence);
  QFETCH(double, roll);
  QFETCH(double, pitch);
  QFETCH(double, heading);
  ParserOptions o;
  o.format = SensorFormat(format);
  const auto r = parseSensorLine(sentence.toStdString(), o);
  QCOMPARE(int(r.status), int(ParseStatus::Frame));
  QCOMPARE(r.frame.roll_deg, roll);  // decimal text -> nearest double, exactly as the literal
  QCOMPARE(r.frame.pitch_deg, pitch);
  QCOMPARE(r.frame.heading_deg, heading);
  // One changed checksum digit: refused. Another sentence of the stream: ignored, not bad.
  std::string damaged = sentence.toStdString();
  damaged.back() = damaged.back() == '0' ? '1' : '0';
  QCOMPARE(int(parseSensorLine(damaged, o).status), int(ParseStatus::Bad));
  QCOMPARE(int(parseSensorLine("$PASHR,LTN,3*3D", o).status), int(ParseStatus::Ignored));
  QCOMPARE(int(parseSensorLine("$PSXN,20,0,0,0,0*3B", o).status), int(ParseStatus::Ignored));
}

void TestFrames::tss1Layout() {
  ParserOptions o;  // TSS1 is the default format
  const auto r = parseSensorLine(":00FF00 -0012G 0345 -0123", o);
  QCOMPARE(int(r.status), int(ParseStatus::Frame));
  QCOMPARE(r.frame.roll_deg, 3.45);
  QCOMPARE(r.frame.pitch_deg, -1.23);
  QCOMPARE(r.frame.heave_m, -0.12);
  QCOMPARE(r.frame.status, 'G');
  QCOMPARE(int(parseSensorLine(":00FF00 -0012G 0345 -012", o).status),
           int(ParseStatus::Bad));  // 24 chars
  QCOMPARE(int(parseSensorLine(":00FF00 -0012G 03x5 -0123", o).status),
           int(ParseStatus::Bad));  // bad digit
  QCOMPARE(int(parseSensorLine(":00FF00 -0012G 0345  0123", o).status), int(ParseStatus::Frame));
}

void TestFrames::realSeapathLogs_data() {
  QTest::addColumn<QString>("raw");
  QTest::addColumn<QString>("csv");
  QTest::addColumn<int>("rows");  // from PROVENANCE.txt
  const char* dirs[][2] = {
      {"openrvdas_LMG1903_seapath", "LMG1903_lsep.d085.raw.txt"},
      {"openrvdas_NBP1406_seapath200", "NBP1406_seap-2014-08-01.raw.txt"},
      {"openrvdas_NBP1406_seapath330", "NBP1406_s330-2014-08-01.raw.txt"},
      {"openrvdas_SKQ201822S_seapath", "SKQ201822S_ins_seapath_position-2018-12-06.raw.txt"}};
  const int rows[] = {2000, 714, 625, 500};
  for (int i = 0; i < 4; ++i)
    QTest::newRow(dirs[i][0]) << data("field/") + dirs[i][0] + "/" + dirs[i][1]
                              << data("field/") + dirs[i][0] +
                                     "/psxn23_roll_pitch_heading_heave.csv"
                              << rows[i];
}

void TestFrames::realSeapathLogs() {
  QFETCH(QString, raw);
  QFETCH(QString, csv);
  QFETCH(int, rows);
  RB_REQUIRE_DATA(raw);
  RB_REQUIRE_DATA(csv);
  FrameCounters c;
  const auto frames = decode(readAll(raw), SensorFormat::Psxn23, &c);
  QCOMPARE(int(frames.size()), rows);
  QCOMPARE(c.bad, 0u);  // PROVENANCE: checksum_fail=0
  QVERIFY(c.ignored > 0);
  const auto roll = csvColumn(csv, "roll_deg"), pitch = csvColumn(csv, "pitch_deg"),
             heave = csvColumn(csv, "heave_m"), t = csvColumn(csv, "t_rel_s");
  QCOMPARE(int(roll.size()), rows);
  for (int i = 0; i < rows; ++i) {
    QCOMPARE(frames[i].roll_deg, roll[i]);
    QCOMPARE(frames[i].pitch_deg, pitch[i]);
    QVERIFY(std::fabs(frames[i].heave_m - heave[i]) < 1e-12);  // "-0.00" vs "-0.0"
    QVERIFY(frames[i].loggerTime_s);
    // The CSV's t_rel_s is rounded to the millisecond; the logger stamps have 0.1-1 ms digits.
    QVERIFY2(std::fabs(*frames[i].loggerTime_s - *frames[0].loggerTime_s - t[i]) < 1e-3 + 1e-9,
             qPrintable(QString::number(i)));
  }
}

void TestFrames::pashrCapture() {
  const QString log = data("formats/gpsd_oxts_PASHR_rst39/rst39.log");
  const QString csv = data("formats/gpsd_oxts_PASHR_rst39/pashr_parsed.csv");
  RB_REQUIRE_DATA(log);
  RB_REQUIRE_DATA(csv);
  FrameCounters c;
  const auto frames = decode(readAll(log), SensorFormat::Pashr, &c);
  const auto roll = csvColumn(csv, "roll_deg"), pitch = csvColumn(csv, "pitch_deg"),
             heading = csvColumn(csv, "heading_true_deg"), heave = csvColumn(csv, "heave_m");
  QCOMPARE(frames.size(), std::size_t(100));
  QCOMPARE(roll.size(), frames.size());
  QCOMPARE(c.bad, 0u);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    QCOMPARE(frames[i].roll_deg, roll[i]);
    QCOMPARE(frames[i].pitch_deg, pitch[i]);
    QCOMPARE(frames[i].heading_deg, heading[i]);
    QCOMPARE(frames[i].heave_m, heave[i]);
    if (i)
      QVERIFY(std::fabs(*frames[i].deviceTime_s - *frames[i - 1].deviceTime_s - 0.040) <
              1e-9);  // 25 Hz
  }
  QCOMPARE(*frames[0].deviceTime_s, 20 * 3600 + 41 * 60 + 32.0);
}

void TestFrames::xdrHeelTrim() {
  const QString log = data("formats/gpsd_bandg_zeus9_XDR_heel_trim/bundg_zeus_9.log");
  const QString csv = data("formats/gpsd_bandg_zeus9_XDR_heel_trim/xdr_heel_trim_parsed.csv");
  RB_REQUIRE_DATA(log);
  RB_REQUIRE_DATA(csv);
  FrameCounters c;
  const auto frames = decode(readAll(log), SensorFormat::Xdr, &c);
  const auto heel = csvColumn(csv, "heel_deg"), trim = csvColumn(csv, "trim_deg");
  QCOMPARE(frames.size(), std::size_t(148));
  QCOMPARE(heel.size(), frames.size());
  QCOMPARE(c.bad, 0u);  // all 5007 lines have valid checksums
  for (std::size_t i = 0; i < frames.size(); ++i) {
    QCOMPARE(frames[i].roll_deg, heel[i]);
    QCOMPARE(frames[i].pitch_deg, trim[i]);
  }
}

void TestFrames::tntXdrPitchRoll() {
  const QString path = data("formats/gpsd_tnt_revolution_PTNTHTM_XDR/tnt-revolution.log");
  RB_REQUIRE_DATA(path);
  const QByteArray log = readAll(path);
  const auto frames = decode(log, SensorFormat::Xdr);
  QCOMPARE(frames.size(), std::size_t(10));
  QCOMPARE(frames[0].pitch_deg, 171.0);  // raw units, see PROVENANCE.txt
  QCOMPARE(frames[0].roll_deg, -37.0);
  FrameCounters c;
  QCOMPARE(decode(log, SensorFormat::Ptnthpr, &c).size(),
           std::size_t(0));  // PTNTHTM is not PTNTHPR
  QCOMPARE(c.bad, 0u);
}

void TestFrames::bytewiseEqualsOneWrite_data() {
  QTest::addColumn<QString>("path");
  QTest::addColumn<int>("format");
  QTest::newRow("seapath LMG1903")
      << data("field/openrvdas_LMG1903_seapath/LMG1903_lsep.d085.raw.txt")
      << int(SensorFormat::Psxn23);
  QTest::newRow("oxts pashr") << data("formats/gpsd_oxts_PASHR_rst39/rst39.log")
                              << int(SensorFormat::Pashr);
  QTest::newRow("b&g xdr") << data("formats/gpsd_bandg_zeus9_XDR_heel_trim/bundg_zeus_9.log")
                           << int(SensorFormat::Xdr);
}

void TestFrames::bytewiseEqualsOneWrite() {
  QFETCH(QString, path);
  QFETCH(int, format);
  RB_REQUIRE_DATA(path);
  const QByteArray bytes = readAll(path);
  FrameCounters whole, single, odd;
  const auto a = decode(bytes, SensorFormat(format), &whole);
  const auto b = decode(bytes, SensorFormat(format), &single, 1);
  const auto c = decode(bytes, SensorFormat(format), &odd, 7);
  QVERIFY(!a.empty());
  QCOMPARE(b.size(), a.size());
  QCOMPARE(c.size(), a.size());
  QCOMPARE(single.bad, whole.bad);
  QCOMPARE(single.ignored, whole.ignored);
  for (std::size_t i = 0; i < a.size(); ++i) {
    QVERIFY(std::memcmp(&a[i].roll_deg, &b[i].roll_deg, sizeof(double) * 4) == 0);
    QVERIFY(std::memcmp(&a[i].roll_deg, &c[i].roll_deg, sizeof(double) * 4) == 0);
    QCOMPARE(a[i].loggerTime_s, b[i].loggerTime_s);
  }
}

void TestFrames::encodeParseRoundTrip_data() {
  QTest::addColumn<int>("format");
  for (auto f : allFormats()) QTest::newRow(formatName(f).c_str()) << int(f);
}

void TestFrames::encodeParseRoundTrip() {
  QFETCH(int, format);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-30, 30);
  ParserOptions o;
  o.format = SensorFormat(format);
  for (int i = 0; i < 2000; ++i) {
    SensorFrame f;
    f.roll_deg = angle(rng);
    f.pitch_deg = angle(rng) / 3;
    const auto line = encodeSensorFrame(f, {o.format, {}, false}, 3600.0 + i * 0.01);
    const auto r = parseSensorLine(std::string_view(line).substr(0, line.size() - 2), o);
    QCOMPARE(int(r.status), int(ParseStatus::Frame));
    QVERIFY(std::fabs(r.frame.roll_deg - f.roll_deg) <=
            0.005 + 1e-9);  // every format keeps 0.01 deg
    QVERIFY(std::fabs(r.frame.pitch_deg - f.pitch_deg) <= 0.005 + 1e-9);
    const auto bad = encodeSensorFrame(f, {o.format, {}, true}, 0.0);
    QCOMPARE(int(parseSensorLine(std::string_view(bad).substr(0, bad.size() - 2), o).status),
             int(ParseStatus::Bad));
  }
}

void TestFrames::corruptedFramesNeverAccepted_data() {
  QTest::addColumn<int>("format");
  for (auto f : {SensorFormat::Phtro, SensorFormat::Ptnthpr, SensorFormat::Prdid,
                 SensorFormat::Pashr, SensorFormat::Psxn23, SensorFormat::Xdr})
    QTest::newRow(formatName(f).c_str()) << int(f);
}

// 6 formats x 17,000 = 102,000 corrupted frames. The XOR checksum catches any single
// substitution, insertion or deletion of a byte and any truncation (transpositions it cannot
// catch, so they are not generated); none may come out as a good frame with other values.
void TestFrames::corruptedFramesNeverAccepted() {
  QFETCH(int, format);
  ParserOptions o;
  o.format = SensorFormat(format);
  std::mt19937 rng(11 + format);
  std::uniform_real_distribution<double> angle(-40, 40);
  std::uniform_int_distribution<int> byte(0, 255), kind(0, 3);
  int accepted = 0;
  for (int i = 0; i < 17000; ++i) {
    SensorFrame f;
    f.roll_deg = angle(rng), f.pitch_deg = angle(rng);
    std::string line = encodeSensorFrame(f, {o.format, {}, false}, 1000.0 + i);
    line.resize(line.size() - 2);
    const std::string original = line;
    std::uniform_int_distribution<std::size_t> pos(0, line.size() - 1);
    const std::size_t p = pos(rng);
    switch (kind(rng)) {
      case 0:
        line[p] = static_cast<char>(byte(rng));
        break;
      case 1:
        line.insert(line.begin() + static_cast<long>(p), static_cast<char>(byte(rng)));
        break;
      case 2:
        line.erase(p, 1);
        break;
      default:
        line.resize(p);
        break;
    }
    if (line == original) continue;  // a substitution by the same byte
    const auto r = parseSensorLine(line, o);
    const auto truth = parseSensorLine(original, o).frame;
    // A lower-case checksum digit changes no data; anything else accepted must be the original.
    if (r.status == ParseStatus::Frame &&
        std::memcmp(&r.frame.roll_deg, &truth.roll_deg, sizeof(double) * 4) != 0)
      ++accepted;
  }
  QCOMPARE(accepted, 0);
}

void TestFrames::garbageNeverCrashes() {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> byte(0, 255);
  std::string noise(1 << 20, '\0');
  for (auto& c : noise) c = static_cast<char>(byte(rng));
  for (auto format : allFormats()) {
    ParserOptions o;
    o.format = format;
    FrameReader reader(o);
    std::size_t frames = 0;
    reader.feed(noise, [&](const SensorFrame&, std::size_t) { ++frames; });
    QCOMPARE(reader.counters().bytes, std::uint64_t(noise.size()));
    if (format != SensorFormat::Ascii && format != SensorFormat::Tss1)
      QCOMPARE(frames, std::size_t(0));
    QVERIFY(reader.counters().bad > 0);
  }
}

void TestFrames::axisOptions() {
  ParserOptions o;
  o.format = SensorFormat::Psxn23;
  o.axes = {true, true, false, 0.5, 0.0};  // swap, then invert roll, then a roll offset
  const auto r = parseSensorLine("$PSXN,23,0.30,-0.97,298.57,0.13*1B", o);
  QCOMPARE(r.frame.roll_deg, 0.97 - 0.5);
  QCOMPARE(r.frame.pitch_deg, 0.30);
  o.format = SensorFormat::Phtro;
  o.axes = {};
  const auto h = parseSensorLine(nmea::wrap("PHTRO,1.50,P,2.25,B"), o);  // bow down, port down
  QCOMPARE(h.frame.pitch_deg, -1.5);
  QCOMPARE(h.frame.roll_deg, -2.25);
}

QTEST_APPLESS_MAIN(TestFrames)
#include "tst_frames.moc"
