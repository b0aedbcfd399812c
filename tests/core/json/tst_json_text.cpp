// The directly written JSON text (json_text.h) against QJsonDocument: the same values, read back
// bit for bit, and the analysis written in two parts equals analysisToJson().
#include <QJsonDocument>
#include <QtTest>
#include <bit>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "json/analysis_json.h"
#include "json/json_text.h"

using namespace rb;

namespace {

QJsonValue readBack(const std::string& text) {
  QJsonParseError error;
  const auto doc = QJsonDocument::fromJson(QByteArray::fromStdString("[" + text + "]"), &error);
  if (error.error != QJsonParseError::NoError) return QJsonValue::Undefined;
  return doc.array().at(0);
}

}  // namespace

class TestJsonText : public QObject {
  Q_OBJECT
 private slots:
  void numbersReadBackExactly_data() {
    QTest::addColumn<double>("value");
    QTest::newRow("zero") << 0.0;
    QTest::newRow("tenth") << 0.1;
    QTest::newRow("third") << 1.0 / 3.0;
    QTest::newRow("negative") << -12.345678901234567;
    QTest::newRow("tiny") << 1e-300;
    QTest::newRow("denormal") << std::numeric_limits<double>::denorm_min();
    QTest::newRow("huge") << std::numeric_limits<double>::max();
    QTest::newRow("integer") << 900000.0;
    QTest::newRow("pi") << std::numbers::pi;
  }
  void numbersReadBackExactly() {
    QFETCH(double, value);
    std::string text;
    json::appendNumber(text, value);
    const QJsonValue v = readBack(text);
    QVERIFY2(v.isDouble(), text.c_str());
    QCOMPARE(std::bit_cast<quint64>(v.toDouble()), std::bit_cast<quint64>(value));  // bit for bit
  }

  void nonFiniteIsNullAsInQt() {
    std::string text;
    json::appendNumberArray(text, std::vector<double>{1.5, std::nan(""), HUGE_VAL});
    QCOMPARE(QByteArray::fromStdString(text), QByteArray("[1.5,null,null]"));
    const QByteArray qt =
        QJsonDocument(QJsonArray{1.5, std::nan(""), HUGE_VAL}).toJson(QJsonDocument::Compact);
    QCOMPARE(QByteArray::fromStdString(text), qt);
  }

  void membersAreAddedToTheObject() {
    QCOMPARE(QByteArray::fromStdString(json::compactTextWith({}, {{"a", "[1]"}})),
             QByteArray(R"({"a":[1]})"));
    QCOMPARE(
        QByteArray::fromStdString(json::compactTextWith({{"b", 2}}, {{"a", "[1]"}, {"c", "{}"}})),
        QByteArray(R"({"b":2,"a":[1],"c":{}})"));
  }

  // Written to a file as it is made: the same bytes as the text.
  void writtenTextEqualsTheText() {
    const QJsonObject object{{"b", 2}, {"name", "x"}};
    const std::vector<json::RawMember> members{{"a", "[1,2.5]"}, {"c", "{}"}};
    std::FILE* file = std::tmpfile();
    QVERIFY(file);
    QVERIFY(json::writeCompactWith(file, object, members));
    std::rewind(file);
    std::string written(4096, '\0');
    written.resize(std::fread(written.data(), 1, written.size(), file));
    std::fclose(file);
    QCOMPARE(QByteArray::fromStdString(written),
             QByteArray::fromStdString(json::compactTextWith(object, members)));
  }

  // An analysis with every array filled: the two-part text reads back as analysisToJson().
  void analysisInTwoPartsEqualsTheWholeObject() {
    dsp::AnalysisResult r;
    r.samples = 3;
    r.sampleRate_hz = 1000.0;
    r.errorRms_deg = 0.1 / 3.0;
    r.band = dsp::Band{0.05, 0.3};
    r.diagnostics.flags = {"low-frequency drift"};
    r.diagnostics.peaks = {{0.068, 0.72}};
    const std::vector<double> f{0.0, 1.0 / 3.0, 2.0 / 3.0}, d{1e-3, 2.5e-7, std::sqrt(2.0)};
    r.psd = {f, d};
    r.welchPsd = {f, {3.0, 4.0, 5.0}};
    r.transfer = {f, {1.0, 1.015, 1.03}, {0.0, -0.1, -0.2}, {0.9, 0.99, 0.999}};
    r.errorCorrelation = {0.02, 0.01, -0.005};
    for (const bool detail : {false, true}) {
      const std::string text = json::compactTextWith(json::analysisScalarsToJson(r),
                                                     json::analysisArraysText(r, true, detail));
      const QJsonObject back = QJsonDocument::fromJson(QByteArray::fromStdString(text)).object();
      QCOMPARE(back, json::analysisToJson(r, detail));
    }
    const std::string withoutPsd = json::compactTextWith(json::analysisScalarsToJson(r),
                                                         json::analysisArraysText(r, false, false));
    QJsonObject expected = json::analysisToJson(r, false);
    expected.remove("psd");
    QCOMPARE(QJsonDocument::fromJson(QByteArray::fromStdString(withoutPsd)).object(), expected);
  }
};

QTEST_APPLESS_MAIN(TestJsonText)
#include "tst_json_text.moc"
