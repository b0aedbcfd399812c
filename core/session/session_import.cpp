#include "session/session_import.h"

#include <QJsonObject>
#include <algorithm>

#include "session/session_writer.h"

namespace rb::session {
namespace {

void requireUsable(const ImportedRecord& r, const char* role) {
  if (r.series.size() < 2 || r.series.time_s.size() != r.series.value.size())
    throw SessionError(std::string("importRecords(): the ") + role + " record '" +
                       r.source.toStdString() + "' needs at least 2 samples with times");
}

double medianStep(const dsp::TimedSeries& s) {
  std::vector<double> steps(s.size() - 1);
  for (std::size_t i = 1; i < s.size(); ++i) steps[i - 1] = s.time_s[i] - s.time_s[i - 1];
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  return steps[steps.size() / 2];
}

StreamId addRecord(SessionWriter& writer, const ImportedRecord& r, StreamRole role) {
  const double step = medianStep(r.series);
  const StreamId id = writer.addStream(
      {r.name, role, QStringLiteral("deg"), r.source, step > 0 ? 1.0 / step : 0.0});
  writer.append(id, r.series.time_s, r.series.value);
  return id;
}

}  // namespace

qint64 importRecords(const QString& path, const SessionMetadata& metadata,
                     const ImportedRecord& reference, const ImportedRecord& device,
                     const ImportOptions& options) {
  requireUsable(reference, "reference");
  requireUsable(device, "device");
  // The run spans both records whole, so that the analysis of the stored run sees exactly the
  // samples that analysing the two files directly sees (alignment interpolates across the edges).
  const double start = std::min(reference.series.time_s.front(), device.series.time_s.front());
  const double end = std::max(reference.series.time_s.back(), device.series.time_s.back());
  const double overlapStart =
      std::max(reference.series.time_s.front(), device.series.time_s.front());
  const double overlapEnd = std::min(reference.series.time_s.back(), device.series.time_s.back());
  if (!(overlapEnd > overlapStart))
    throw SessionError("importRecords(): '" + reference.source.toStdString() + "' and '" +
                       device.source.toStdString() + "' do not overlap in time");
  WriterOptions writerOptions;
  writerOptions.actor = options.actor;
  auto writer = SessionWriter::create(path, metadata, writerOptions);
  writer->audit(QStringLiteral("session.import"),
                QStringLiteral("reference %1, device %2").arg(reference.source, device.source));
  const RunId run = writer->beginRun(RunKind::Dynamic, options.runName, QJsonObject{}, start);
  addRecord(*writer, reference, StreamRole::Reference);
  addRecord(*writer, device, StreamRole::Device);
  writer->endRun(run, RunStatus::Completed, end, QStringLiteral("imported records"));
  writer->close();
  if (writer->failed())
    throw SessionError(path.toStdString() + ": " + writer->failure().toStdString());
  reanalyze(path, run, options.parameters,
            writerOptions.actor.isEmpty() ? metadata.operatorName : options.actor,
            QStringLiteral("initial analysis of the imported records"),
            {reference.name, device.name});
  return run;
}

}  // namespace rb::session
