// rollbench-cli session export|reanalyze|import.
#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSaveFile>
#include <QTextStream>
#include <cstdio>

#include "cmd_session_parts.h"
#include "io/csv_reader.h"
#include "json/analysis_json.h"
#include "session/session_import.h"
#include "session/session_review.h"

namespace rb::cli {
namespace {

void save(const QString& path, const QByteArray& bytes) {
  QSaveFile f(path);
  if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size() || !f.commit())
    throw CliError(path.toStdString() + ": cannot write (" + f.errorString().toStdString() + ")");
}

QByteArray streamCsv(const dsp::TimedSeries& s) {
  QByteArray out = "time_s,value\n";
  for (std::size_t i = 0; i < s.size(); ++i)
    out += QByteArray::number(s.time_s[i], 'g', 17) + ',' +
           QByteArray::number(s.value[i], 'g', 17) + '\n';
  return out;
}

session::DynamicParameters parameters(const CommandLine& cl, session::DynamicParameters p) {
  if (cl.isSet("window")) {
    const auto w = dsp::parseLagWindow(cl.value("window").toStdString());
    if (!w) throw CliError("--window: expected tukey, parzen, bartlett or none");
    p.analysis.window = *w;
  }
  if (auto m = cl.number("max-lag")) p.analysis.maxLag_s = *m;
  if (auto f = cl.number("lowest-frequency")) p.analysis.lowestFrequency_hz = *f;
  if (auto r = cl.number("rate")) p.align.rateHz = *r;
  if (cl.isSet("span")) {
    p.span = cl.value("span");
    if (p.span != "steady" && p.span != "run")
      throw CliError("--span: expected steady (the program's steady part) or run (the whole run)");
  }
  if (cl.isSet("band")) {
    const auto [lo, hi] = parseRange("band", cl.value("band"));
    p.analysis.workingBand = dsp::Band{lo, hi};
  }
  return p;
}

}  // namespace

void declareSessionOptions(CommandLine& cl) {
  cl.addFlag("json", "print one JSON object");
  cl.addValue("out", "PATH", "export: output folder; import: the new session file");
  cl.addValue("run", "ID", "reanalyze: the run (default: the last dynamic run)");
  cl.addValue("window", "NAME", "reanalyze: lag window tukey, parzen, bartlett, none");
  cl.addValue("max-lag", "SECONDS", "reanalyze: correlation interval M");
  cl.addValue("lowest-frequency", "HZ", "reanalyze: slowest motion of interest");
  cl.addValue("band", "LO:HI", "reanalyze: working band in Hz");
  cl.addValue("rate", "HZ", "reanalyze: rate of the common grid");
  cl.addValue("span", "steady|run",
              "reanalyze: the program's steady part (default for new analyses) or the whole run");
  cl.addValue("reason", "TEXT", "reanalyze: why (stored with the revision)");
  cl.addValue("actor", "NAME", "who does it (audit trail)");
  cl.addValue("reference", "REF.csv", "import: the reference record");
  cl.addValue("device", "DEV.csv", "import: the device record");
  cl.addValue("column", "NAME", "import: angle column in both files");
  cl.addValue("time-column", "NAME", "import: time column in both files");
  cl.addValue("serial", "TEXT", "import: serial number of the device");
  cl.addValue("model", "TEXT", "import: model of the device");
  cl.addValue("lab", "TEXT", "import: laboratory name");
  cl.addValue("tolerance", "DEG", "import: specified limit of the dynamic-error RMS");
}

// Everything is read before the first file is written: a session that cannot be read whole
// (damage) leaves no partial export; each file is replaced atomically (QSaveFile).
int runExport(const CommandLine& cl, const QString& path) {
  const session::SessionReader reader(path);
  const QString dir = cl.required("out");
  std::vector<std::pair<QString, QByteArray>> files;
  files.emplace_back("session.json",
                     QJsonDocument(sessionInfoJson(reader, reader.openReport())).toJson());
  for (const auto& s : reader.streams())
    files.emplace_back(s.spec.name + ".csv", streamCsv(reader.readStream(s.id)));
  QJsonArray analyses, audit;
  for (const auto& a : reader.analyses())
    analyses.append(QJsonObject{{"id", a.id},
                                {"run", a.runId},
                                {"kind", a.kind},
                                {"revision", a.revision},
                                {"parameters", a.parameters},
                                {"result", a.result},
                                {"reason", a.reason}});
  for (const auto& e : reader.audit())
    audit.append(QJsonObject{{"id", e.id},
                             {"time_utc", e.timeUtc},
                             {"actor", e.actor},
                             {"action", e.action},
                             {"detail", e.detail},
                             {"hash", QString::fromLatin1(e.hash)}});
  files.emplace_back("analyses.json", QJsonDocument(analyses).toJson());
  files.emplace_back("audit.json", QJsonDocument(audit).toJson());
  if (!QDir().mkpath(dir)) throw CliError(dir.toStdString() + ": cannot create");
  for (const auto& [name, bytes] : files) save(dir + "/" + name, bytes);
  if (cl.isSet("json"))
    printJson({{"out", dir}, {"streams", static_cast<qint64>(reader.streams().size())}});
  else
    std::printf("exported %s to %s\n", qPrintable(path), qPrintable(dir));
  return kOk;
}

int runReanalyze(const CommandLine& cl, const QString& path) {
  qint64 run = 0;
  session::DynamicParameters base;
  {
    const session::SessionReader reader(path);
    const auto last = reader.lastRun(session::RunKind::Dynamic);
    run = cl.isSet("run") ? static_cast<qint64>(*cl.number("run")) : last ? last->id : 0;
    if (const auto a = reader.latestAnalysis(run, "dynamic"))
      base = session::parametersFromJson(a->parameters);
  }
  const auto a =
      session::reanalyze(path, run, parameters(cl, base), cl.value("actor"),
                         cl.isSet("reason") ? cl.value("reason") : QStringLiteral("re-analysis"));
  if (cl.isSet("json")) {
    printJson(
        {{"analysis", a.id}, {"run", a.runId}, {"revision", a.revision}, {"result", a.result}});
  } else {
    std::printf(
        "run %lld: revision %d stored (analysis %lld); sigma %.4f deg, 95%% CI [%.4f, %.4f] deg\n",
        static_cast<long long>(a.runId), a.revision, static_cast<long long>(a.id),
        a.result["error_rms_deg"].toDouble(),
        a.result["error_rms_ci95_deg"].toArray()[0].toDouble(),
        a.result["error_rms_ci95_deg"].toArray()[1].toDouble());
  }
  return kOk;
}

int runImport(const CommandLine& cl) {
  io::CsvOptions csv;
  csv.valueColumn = cl.value("column").toStdString();
  csv.timeColumn = cl.value("time-column").toStdString();
  const auto ref = io::readAngleRecord(cl.required("reference").toStdString(), csv);
  const auto dev = io::readAngleRecord(cl.required("device").toStdString(), csv);
  session::SessionMetadata m;
  m.device.serial = cl.value("serial");
  m.device.model = cl.value("model");
  m.lab.name = cl.value("lab");
  m.operatorName = cl.value("actor");
  if (auto t = cl.number("tolerance")) m.device.tolerance_deg = *t;
  const QString out = cl.required("out");
  const qint64 run =
      session::importRecords(out, m, {ref.series, "reference", QString::fromStdString(ref.source)},
                             {dev.series, "device", QString::fromStdString(dev.source)});
  if (cl.isSet("json"))
    printJson({{"session", out}, {"run", run}});
  else
    std::printf("session %s: run %lld imported and analysed\n", qPrintable(out),
                static_cast<long long>(run));
  return kOk;
}

}  // namespace rb::cli
