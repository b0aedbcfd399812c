// Damaged session files: random bit flips are all detected without a crash; a file truncated at
// any offset recovers a prefix of its samples (and any later chunk still readable, with the gap
// reported) or fails with a clear error; a full disk stops the
// recording safely with what was recorded valid.
#include <QFile>
#include <QRandomGenerator>
#include <QTemporaryDir>
#include <QtTest>

#include "session/session_reader.h"
#include "session_fixture.h"

using namespace rb::session;

class SessionDamageTest : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir dir_;
  QString original_;
  testing::Recording recording_;
  QString copyOriginal(const QString& name);

 private slots:
  void initTestCase();
  void bitFlipsAreAllDetected();
  void truncationRecoversPrefixOrFailsClearly();
  void diskFullStopsSafely();
};

QString SessionDamageTest::copyOriginal(const QString& name) {
  const QString path = dir_.filePath(name);
  QFile::remove(path);
  if (!QFile::copy(original_, path)) qFatal("cannot copy %s", qPrintable(original_));
  QFile(path).setPermissions(QFileDevice::ReadOwner | QFileDevice::WriteOwner);
  return path;
}

void SessionDamageTest::initTestCase() {
  recording_ = testing::makeRecording(600, 50, 0.1, 5);
  original_ = dir_.filePath("original.rbsession");
  auto w = SessionWriter::create(original_, testing::exampleMetadata());
  const StreamId ref = w->addStream({"stand", StreamRole::Reference, "deg", "sim", 50});
  const RunId run = w->beginRun(RunKind::Dynamic, "dynamic", {}, 0.0);
  for (std::size_t i = 0; i < recording_.reference.size(); i += 10)
    w->append(ref, std::span(recording_.reference.time_s).subspan(i, 10),
              std::span(recording_.reference.value).subspan(i, 10));
  w->endRun(run, RunStatus::Completed, recording_.reference.time_s.back());
  w->close();
  QVERIFY(!w->failed());
  QVERIFY(SessionReader(original_).verify().ok());
}

void SessionDamageTest::bitFlipsAreAllDetected() {
  const qint64 size = QFileInfo(original_).size();
  QRandomGenerator rng(17);  // fixed seed: reproducible offsets
  constexpr int kFlips = 300;
  int detected = 0, refused = 0;
  for (int i = 0; i < kFlips; ++i) {
    const QString path = copyOriginal("flip.rbsession");
    const qint64 offset = rng.bounded(size);
    const int bit = rng.bounded(8);
    {
      QFile f(path);
      QVERIFY(f.open(QIODevice::ReadWrite));
      f.seek(offset);
      char byte = 0;
      f.getChar(&byte);
      byte = static_cast<char>(byte ^ (1 << bit));
      f.seek(offset);
      f.putChar(byte);
    }
    try {
      const SessionReader reader(path);
      const IntegrityReport report = reader.verify();
      if (!report.ok() && !reader.openReport().ok())
        ++detected;
      else
        qWarning("flip at byte %lld bit %d not detected", offset, bit);
      if (const auto s = reader.stream("stand")) reader.readStream(s->id);  // must not crash
    } catch (const SessionError& e) {
      QVERIFY(QString::fromUtf8(e.what()).startsWith(path));  // a clear error names the file
      ++detected, ++refused;
    }
  }
  qInfo("%d of %d flips detected (%d refused on open)", detected, kFlips, refused);
  QCOMPARE(detected, kFlips);
}

void SessionDamageTest::truncationRecoversPrefixOrFailsClearly() {
  const qint64 size = QFileInfo(original_).size();
  std::vector<qint64> offsets{0,    1,    16,   99,       100,         101,     1024,
                              4095, 4096, 4097, size / 2, size - 4096, size - 1};
  for (qint64 o = size / 40 + 123; o < size; o += size / 40) offsets.push_back(o);
  int recoveredSome = 0;
  for (qint64 offset : offsets) {
    const QString path = copyOriginal("cut.rbsession");
    QVERIFY(QFile::resize(path, offset));
    try {
      const SessionReader reader(path);
      QVERIFY2(!reader.openReport().ok(),
               qPrintable(QStringLiteral("truncation at %1 not reported").arg(offset)));
      const auto stream = reader.stream("stand");
      if (!stream) continue;
      ChunkReadStats stats;
      const auto series = reader.readStream(stream->id, {}, &stats);
      // Every recovered sample is a recorded one, bit for bit and in order: the prefix before
      // the cut, and whatever chunks on pages before the cut stay reachable after a lost page.
      const auto& rec = recording_.reference;
      std::size_t j = 0, prefix = 0;
      for (std::size_t k = 0; k < series.size(); ++k, ++j) {
        while (j < rec.size() && rec.time_s[j] != series.time_s[k]) ++j;
        QVERIFY2(j < rec.size(), "a recovered sample that was never recorded");
        QCOMPARE(series.value[k], rec.value[j]);
        if (j == k) prefix = k + 1;
      }
      if (series.size() > prefix) QVERIFY(!stats.problems.empty());  // the gap is reported
      if (prefix > 0) ++recoveredSome;
    } catch (const SessionError& e) {
      const QString message = QString::fromUtf8(e.what());
      QVERIFY2(message.startsWith(path) && message.size() > path.size() + 10, qPrintable(message));
    }
  }
  qInfo("%d of %zu truncations recovered a prefix of the samples", recoveredSome, offsets.size());
  QVERIFY(recoveredSome > 0);
}

void SessionDamageTest::diskFullStopsSafely() {
  const QString path = dir_.filePath("full.rbsession");
  WriterOptions options;
  options.maxFileBytes = 1024 * 1024;  // a "disk" of 1 MiB
  QStringList failures;
  options.onFailure = [&](const QString& why) { failures << why; };
  auto w = SessionWriter::create(path, testing::exampleMetadata(), options);
  const StreamId ref = w->addStream({"stand", StreamRole::Reference, "deg", "sim", 1000});
  const RunId run = w->beginRun(RunKind::Dynamic, "dynamic", {}, 0.0);
  const auto rec = testing::makeRecording(1200, 100, 0.1, 9);  // 1.9 MB of samples
  std::size_t handed = 0;
  for (; handed < rec.reference.size(); handed += 10)
    if (!w->append(ref, std::span(rec.reference.time_s).subspan(handed, 10),
                   std::span(rec.reference.value).subspan(handed, 10)))
      break;
  QVERIFY2(handed < rec.reference.size(), "the size limit was never reached");
  QCOMPARE(failures.size(), 1);
  QVERIFY2(failures.front().contains("full"), qPrintable(failures.front()));
  QVERIFY(!w->append(ref, 1e9, 0.0));  // stays stopped
  w->endRun(run, RunStatus::Failed, rec.reference.time_s[handed], "disk full");
  w->close();

  const SessionReader reader(path);
  QVERIFY(reader.verify().ok());
  const auto series = reader.readStream(reader.stream("stand")->id);
  QVERIFY(series.size() > 0 && series.size() <= handed);
  for (std::size_t k = 0; k < series.size(); ++k) QCOMPARE(series.value[k], rec.reference.value[k]);
  // Lost: only what was not yet committed, at most one commit interval (50 ms) at 100 Hz.
  QVERIFY(handed - series.size() <= 10 + 5);
  QCOMPARE(reader.runs().front().status, RunStatus::Interrupted);
  QVERIFY(reader.runs().front().statusDetail.contains("full"));
}

QTEST_APPLESS_MAIN(SessionDamageTest)
#include "tst_session_damage.moc"
