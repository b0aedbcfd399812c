// Robustness of the CSV import and the record analysis behind it: a real Seapath record
// (NBP1406, unit 330) is mutated at random, with a fixed seed, and every mutant must either
// parse into a usable record or be refused with a CsvError naming its source. Every record
// that parses is then analysed against the real unit-200 record: a finite sigma or rb::Error.
#include <QtTest>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "dsp/error.h"
#include "dsp/record_analysis.h"
#include "io/csv_reader.h"
#include "test_data.h"

using namespace rb;

namespace {

const QString kReference =
    test::dataPath("field/openrvdas_NBP1406_seapath330/psxn23_roll_pitch_heading_heave.csv");
const QString kDevice =
    test::dataPath("field/openrvdas_NBP1406_seapath200/psxn23_roll_pitch_heading_heave.csv");

std::string readText(const QString& path) {
  std::ifstream in(path.toStdString(), std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class Mutator {
 public:
  explicit Mutator(std::uint64_t seed) : rng_(seed) {}

  std::string mutate(std::string text) {
    const std::size_t count = 1 + pick(3);
    for (std::size_t i = 0; i < count && !text.empty(); ++i) applyOne(text);
    return text;
  }

  std::size_t pick(std::size_t n) {
    return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_);
  }

 private:
  // Bytes that matter to a CSV parser, and arbitrary ones.
  char interestingByte() {
    static const std::string special =
        std::string("\0\"',;\t\n\r .-+eE0123456789:TZ\xEF\xBB\xBF", 30);
    return pick(3) == 0 ? static_cast<char>(pick(256)) : special[pick(special.size())];
  }

  std::size_t lineStart(const std::string& t, std::size_t at) const {
    const auto p = t.rfind('\n', at == 0 ? 0 : at - 1);
    return p == std::string::npos || at == 0 ? 0 : p + 1;
  }

  // The line holding offset `at`, with its newline: [begin, end).
  std::pair<std::size_t, std::size_t> lineAround(const std::string& t, std::size_t at) const {
    const std::size_t begin = lineStart(t, at);
    const auto nl = t.find('\n', at);
    return {begin, nl == std::string::npos ? t.size() : nl + 1};
  }

  void applyOne(std::string& t) {
    const std::size_t at = pick(t.size());
    switch (pick(8)) {
      case 0:
        t[at] = static_cast<char>(t[at] ^ (1 << pick(8)));
        break;  // bit flip
      case 1:
        t[at] = interestingByte();
        break;
      case 2: {
        std::string bytes(1 + pick(6), '\0');
        for (char& c : bytes) c = interestingByte();
        t.insert(at, bytes);
        break;
      }
      case 3:
        t.erase(at, 1 + pick(12));
        break;
      case 4:
        truncate(t, at);
        break;
      case 5: {
        const auto [b, e] = lineAround(t, at);
        t.insert(e, t.substr(b, e - b));  // duplicated line
        break;
      }
      case 6:
        swapLines(t, at, pick(t.size()));
        break;
      default:
        t.insert(at, 1, pick(2) ? '\n' : '\r');
        break;
    }
  }

  // Truncation at every kind of offset: anywhere, at a line start, just before a newline,
  // just after a delimiter.
  void truncate(std::string& t, std::size_t at) {
    switch (pick(4)) {
      case 0:
        t.resize(at);
        break;
      case 1:
        t.resize(lineStart(t, at));
        break;
      case 2:
        t.resize(lineAround(t, at).second - 1);
        break;
      default: {
        const auto comma = t.find(',', at);
        t.resize(comma == std::string::npos ? at : comma + 1);
      }
    }
  }

  void swapLines(std::string& t, std::size_t a, std::size_t b) {
    auto [a0, a1] = lineAround(t, std::min(a, b));
    auto [b0, b1] = lineAround(t, std::max(a, b));
    if (a0 == b0 || a1 > b0) return;
    const std::string first = t.substr(a0, a1 - a0), second = t.substr(b0, b1 - b0);
    t.replace(b0, b1 - b0, first);
    t.replace(a0, a1 - a0, second);
  }

  std::mt19937_64 rng_;
};

// Empty when the parsed record is usable; else what is wrong with it.
std::string recordProblem(const io::AngleRecord& r) {
  const auto& s = r.series;
  if (s.time_s.size() != s.value.size() || s.value.empty()) return "time and value counts differ";
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!std::isfinite(s.time_s[i]) || !std::isfinite(s.value[i])) return "non-finite sample";
    if (std::fabs(s.value[i]) > 360.0) return "angle beyond 360 deg";
    if (i > 0 && !(s.time_s[i] > s.time_s[i - 1])) return "time not increasing";
  }
  return {};
}

// Empty when the analysis gave a finite sigma or refused the pair with rb::Error.
std::string analysisProblem(const dsp::TimedSeries& reference, const dsp::TimedSeries& device) {
  try {
    const auto a = dsp::analyzeRecords(reference, device);
    return std::isfinite(a.result.errorRms_deg) ? "" : "non-finite sigma";
  } catch (const rb::Error&) {
    return {};
  }
}

}  // namespace

class TestCsvFuzz : public QObject {
  Q_OBJECT
 private slots:
  void mutantsParseOrFailCleanly() {
    RB_REQUIRE_DATA(kReference);
    const std::string original = readText(kReference);
    RB_LOAD(device, io::readAngleRecord(kDevice.toStdString()).series);
    QVERIFY2(original.size() > 10000, "the real NBP1406 record is present");
    QVERIFY(recordProblem(io::parseAngleRecord(original, "original.csv")).empty());

    constexpr std::size_t kMutants = 20000;
    Mutator mutator(20140801);
    std::size_t parsed = 0, refused = 0, analysed = 0;
    for (std::size_t i = 0; i < kMutants; ++i) {
      const std::string source = "mutant-" + std::to_string(i) + ".csv";
      const std::string text = mutator.mutate(original);
      std::string problem;
      try {
        const auto record = io::parseAngleRecord(text, source);
        ++parsed;
        problem = recordProblem(record);
        if (problem.empty()) {
          // Alternate the mutant's role: reference against the device, or device against it.
          problem = i % 2 ? analysisProblem(record.series, device)
                          : analysisProblem(device, record.series);
          ++analysed;
        }
      } catch (const io::CsvError& e) {
        ++refused;
        if (!std::string_view(e.what()).starts_with(source + ":"))
          problem = std::string("message does not start with the source: ") + e.what();
      } catch (const std::exception& e) {
        problem = std::string("unexpected exception: ") + e.what();
      }
      if (!problem.empty()) QFAIL(qPrintable(QString::fromStdString(source + ": " + problem)));
    }
    QCOMPARE(parsed + refused, kMutants);
    // Both outcomes must be exercised, or the mutations test nothing (seeded: deterministic).
    QVERIFY(parsed > kMutants / 10 && refused > kMutants / 10);
    QVERIFY(analysed == parsed);
    qInfo("%zu mutants: %zu parsed and analysed, %zu refused", kMutants, parsed, refused);
  }

  // Truncation at every offset of the first lines, where header and first row are decided.
  void everyEarlyTruncationParsesOrFailsCleanly() {
    RB_REQUIRE_DATA(kReference);
    const std::string original = readText(kReference);
    for (std::size_t cut = 0; cut <= 2048 && cut <= original.size(); ++cut) {
      const std::string source = "cut-" + std::to_string(cut) + ".csv";
      try {
        QVERIFY2(recordProblem(io::parseAngleRecord(original.substr(0, cut), source)).empty(),
                 qPrintable(QString::fromStdString(source)));
      } catch (const io::CsvError& e) {
        QVERIFY2(std::string_view(e.what()).starts_with(source + ":"), e.what());
      }
    }
  }
};

QTEST_APPLESS_MAIN(TestCsvFuzz)
#include "tst_csv_fuzz.moc"
