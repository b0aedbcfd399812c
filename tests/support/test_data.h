#pragma once
// The real data in tests/data (see its README and PROVENANCE files), for every test that reads
// it. A missing or unreadable file fails the test with a message naming the file; an exception
// from a reader fails the test with the reader's message; neither ever aborts the executable.
#include <QFileInfo>
#include <QString>
#include <QTest>
#include <exception>
#include <string>

namespace rb::test {

// The absolute path of `relative` inside tests/data.
inline QString dataPath(const QString& relative) {
  return QStringLiteral(ROLLBENCH_TEST_DATA) + QLatin1Char('/') + relative;
}

inline QString missingDataMessage(const QString& path) {
  return QStringLiteral("test data file missing or unreadable: ") + path;
}

}  // namespace rb::test

// Fails the current test function, naming the file, unless it exists and is readable.
#define RB_REQUIRE_DATA(path)                                                   \
  do {                                                                          \
    const QFileInfo rbDataFile_(path);                                          \
    QVERIFY2(rbDataFile_.isFile() && rbDataFile_.isReadable(),                  \
             qPrintable(rb::test::missingDataMessage(rbDataFile_.filePath()))); \
  } while (false)

// Declares `var` = `expr` (a default-constructible value); an exception out of `expr` fails the
// current test function with its message (the readers' messages name the file and line).
#define RB_LOAD(var, expr)                       \
  decltype(expr) var;                            \
  try {                                          \
    var = (expr);                                \
  } catch (const std::exception& rbLoadError_) { \
    QFAIL(rbLoadError_.what());                  \
  }
