#pragma once
// QA review of sessions: analyse a run from its stored raw streams, re-analyse with other
// parameters (a new revision; the original is kept), check that the stored results are
// reproduced from the raw data, and compare sessions (sigma across serial numbers).
// All analysis goes through rb::dsp::analyzeRecords, as in the CLI and the GUI.
#include <QJsonObject>
#include <QStringList>
#include <optional>
#include <vector>

#include "dsp/record_analysis.h"
#include "session/session_reader.h"
#include "session/session_writer.h"

namespace rb::session {

// Parameters of a dynamic-error analysis, as stored in analyses.parameters_json:
// {"align": {"rate_hz"?: number, "gap_factor": number}, "analysis": rb::json::optionsToJson}.
struct DynamicParameters {
  dsp::AlignOptions align;
  dsp::AnalysisOptions analysis;
  // Stage 2 analyses the steady part of the program only: from the end of its ramp in to the
  // start of its ramp out (whole periods of a periodic program), "steady". "run" is the whole
  // run's window, ramps included: what analyses stored before "span" existed used.
  QString span = QStringLiteral("steady");
  // > 0: the steady span ends this long after the end of the ramp in ("steady_until_s"): the
  // whole program periods before an adaptive stop, not the stop's ramp down after them.
  double steadyUntil_s = 0.0;
  // Without analysis.restNoise, read the session's noise at rest (restNoiseOf) into the budget;
  // false: only what the parameters hold (a stored analysis recomputed, checkReproduction).
  // Not stored: the noise used is, as analysis.rest_noise.
  bool sessionRestNoise = true;
};
QJsonObject parametersToJson(const DynamicParameters& parameters);
DynamicParameters parametersFromJson(const QJsonObject& json);

// The time window a run is analysed over (DynamicParameters::span): the program's steady part
// from the run's start, or the whole run (also when the run's program has no duration_s and
// ramp_s, as an imported record's may not).
TimeWindow analysedWindow(const RunInfo& run, const QString& span);
// The same, the steady span cut at parameters.steadyUntil_s when it is set.
TimeWindow analysedWindow(const RunInfo& run, const DynamicParameters& parameters);

// Where the stand rests around a run: from the end of the previous run (or the recording's
// start) to the run's start, and from the run's end to the next run. The device's static offset
// for the dynamic bias is measured there (dsp::measureStaticOffset).
std::vector<TimeWindow> restWindows(const std::vector<RunInfo>& runs, const RunInfo& run);

// The streams a run is analysed on: by name, or the first reference / device stream.
struct RunStreams {
  QString reference, device;
};

// The sensor's noise at rest that enters the budget ("sensor drift (at rest)"): the latest
// "noise" analysis of the session's last rest run (kind "rest"); nullopt without one, or when it
// is not an Allan deviation of the angle (json::restNoiseFromStability).
std::optional<dsp::RestNoise> restNoiseOf(const SessionReader& reader);

// Analyses a dynamic run from the stored streams, restricted to the run's time window. Without
// a rest noise in the parameters, the session's (restNoiseOf) is used unless
// parameters.sessionRestNoise is false.
// Throws SessionError (no such run, no streams) or rb::Error (unusable data).
dsp::RecordAnalysis analyzeRun(const SessionReader& reader, qint64 runId,
                               const DynamicParameters& parameters, RunStreams* streams = nullptr);

// Analyses the run from the stored raw streams and stores the result as the next revision of
// its dynamic analysis (revision 1 the first time; otherwise parent = the latest revision,
// which is kept). The file must be closed by writers; it is resealed. Returns the new record.
// Throws SessionError, changing nothing, when the session is live (a writer holds it). A session
// whose writer died is recovered first (SessionWriter::openForAppend), so it can be re-analysed
// any number of times with the same result.
// After recording: writer->close(); reanalyze(path, run, {}, actor, "initial analysis").
AnalysisRecord reanalyze(const QString& path, qint64 runId, const DynamicParameters& parameters,
                         const QString& actor, const QString& reason, RunStreams streams = {});

// Stores an analysis computed elsewhere (a validation, a linearity table) in a closed session as
// the next revision of its kind on its run; resealed. Throws SessionError, changing nothing, when
// the session is live. Returns the new record.
AnalysisRecord storeAnalysis(const QString& path, const NewAnalysis& analysis,
                             const QString& actor);

// Recomputes a stored dynamic analysis from the raw streams with its stored parameters and
// compares every number of the result (recursively) by relative deviation.
struct ReproductionCheck {
  double maxRelativeDeviation = 0.0;
  QString worstKey;  // JSON path of the worst number, e.g. "psd.density_deg2_per_hz[12]"
  int numbersCompared = 0;
  QStringList mismatchedKeys;  // keys present in one result only, or of different type
  bool reproduces(double tolerance = 1e-12) const;
};
ReproductionCheck checkReproduction(const SessionReader& reader, const AnalysisRecord& stored);

// One row per session: the latest dynamic analysis of its last dynamic run.
struct SessionSummary {
  QString path, sessionId, deviceType, model, serial, testedUtc;
  std::optional<double> errorRms_deg, ciLow_deg, ciHigh_deg, bias_deg;
  int revision = 0;
  bool integrityOk = false;
};
struct SessionComparison {
  std::vector<SessionSummary> sessions;
  int withResult = 0;
  double meanRms_deg = NAN, stdRms_deg = NAN, minRms_deg = NAN, maxRms_deg = NAN;
};
SessionSummary summarizeSession(const QString& path);
SessionComparison compareSessions(const QStringList& paths);
QJsonObject comparisonToJson(const SessionComparison& comparison);

}  // namespace rb::session
