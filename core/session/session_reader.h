#pragma once
// Reading a .rbsession file, read-only: nothing is ever written to it, so QA can open the
// original. Opening checks the whole-file seal and SQLite's quick check (openReport()); verify()
// runs the full check: integrity_check, CRC-32 of every chunk, the audit hash chain, runs.
// A damaged file still opens if SQLite can read its schema: readStream() returns the complete
// chunks whose CRC matches (in order) and skips the others; the report says what was skipped.
// A session interrupted while recording (kill -9, power cut) opens too: its last committed
// samples are read from the WAL, and runs left "running" read as interrupted.
// A live session (a writer holds its LiveLock: still recording, or open for review) opens as a
// snapshot: read-only like any other, its runs still running read as running, and the report
// says "recording in progress" instead of an interruption. The reader never checkpoints the
// WAL, never recovers anything into the file and never waits for the writer.
// Use a reader on one thread (its SQLite connection is created on the constructing thread).
#include <QString>
#include <memory>
#include <optional>
#include <vector>

#include "dsp/series.h"
#include "session/session_types.h"

namespace rb::session {

struct TimeWindow {
  double start_s = -INFINITY, end_s = INFINITY;  // host clock, inclusive
};

struct ChunkReadStats {
  qint64 chunksRead = 0, chunksSkipped = 0;
  std::vector<QString> problems;
};

class SessionReader {
 public:
  // Throws SessionError naming the file when it is missing, not SQLite, not a session, or
  // damaged beyond reading its schema.
  explicit SessionReader(const QString& path);
  ~SessionReader();
  SessionReader(const SessionReader&) = delete;
  SessionReader& operator=(const SessionReader&) = delete;

  const QString& path() const;
  int schemaVersion() const;
  bool closedCleanly() const;  // false: recording was interrupted (or the file is damaged)
  bool live() const;           // a writer held the session open when it was opened
  const IntegrityReport& openReport() const;
  IntegrityReport verify() const;

  SessionMetadata metadata() const;
  std::vector<StreamInfo> streams() const;
  std::optional<StreamInfo> stream(const QString& name) const;
  std::optional<StreamInfo> streamByRole(StreamRole role) const;  // the first with that role

  // Valid chunks only, in time order, restricted to the window.
  dsp::TimedSeries readStream(qint64 streamId, const TimeWindow& window = {},
                              ChunkReadStats* stats = nullptr) const;

  std::vector<RunInfo> runs() const;
  std::optional<RunInfo> run(qint64 id) const;
  std::optional<RunInfo> lastRun(RunKind kind) const;  // latest by start time

  // What of an analysis is read: all of it, or all but its result (left empty): a 1 kHz
  // result is ~20 MB of JSON, not worth parsing for its parameters or its revision.
  enum class Part { Whole, WithoutResult };
  std::vector<AnalysisRecord> analyses(Part part = Part::Whole) const;  // all revisions, by id
  std::optional<AnalysisRecord> latestAnalysis(qint64 runId, const QString& kind,
                                               Part part = Part::Whole) const;
  // Of any run: the newest revision of the last run (by id) with an analysis of this kind.
  std::optional<AnalysisRecord> latestAnalysisOfKind(const QString& kind) const;
  std::optional<AnalysisRecord> analysis(qint64 id, Part part = Part::Whole) const;

  // The content digest of the evidence (content_digest.h; docs/session-format.md defines it byte
  // for byte): as the last close stored it (64 lowercase hex; empty when the file was never
  // closed or predates schema version 2), and recomputed from the file's bytes now over every
  // analysis in it or through analysis id `throughAnalysis` (what a protocol states). After a
  // clean close, recomputeContentDigest() == contentDigest(). Throws SessionError if unreadable.
  QString contentDigest() const;
  qint64 contentDigestAnalysesThrough() const;  // the newest analysis id the stored one covers
  QString recomputeContentDigest() const;
  QString recomputeContentDigest(qint64 throughAnalysis) const;

  std::vector<AuditEntry> audit() const;
  std::vector<ProtocolRecord> protocols() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> d_;
};

}  // namespace rb::session
