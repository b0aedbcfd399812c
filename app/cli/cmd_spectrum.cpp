// rollbench-cli spectrum: the roll spectrum of a field record (PSD, amplitude spectrum, figures).
#include <QJsonArray>
#include <cmath>
#include <cstdio>

#include "cli_records.h"
#include "commands.h"
#include "json/analysis_json.h"
#include "program/record_spectrum.h"

namespace rb::cli {
namespace {

const char* kSynopsis =
    "rollbench-cli spectrum --input FILE.csv [--column NAME] [--time-column NAME] [--segments N] "
    "[--psd-out FILE.csv] [--json]";

void declareOptions(CommandLine& cl) {
  cl.addValue("input", "FILE.csv", "field record: roll or pitch angle at sea, with time");
  cl.addValue("column", "NAME", "angle column (default: detected)");
  cl.addValue("time-column", "NAME", "time column, seconds or ISO-8601 (default: detected)");
  cl.addValue("segments", "N", "Welch segments aimed at (default 8)");
  cl.addValue("psd-out", "FILE.csv", "write frequency, PSD and amplitude spectrum as CSV");
  cl.addFlag("json", "print one JSON object");
}

QJsonObject spectrumJson(const program::RecordSpectrum& r, const io::AngleRecord& record) {
  const auto& f = r.psd.frequency_hz;
  return {{"input", QJsonObject{{"file", QString::fromStdString(record.source)},
                                {"column", QString::fromStdString(record.valueColumn)},
                                {"rows", static_cast<qint64>(record.series.size())}}},
          {"sample_rate_hz", r.sampleRate_hz},
          {"duration_s", r.duration_s},
          {"segment_length", static_cast<qint64>(r.segmentLength)},
          {"variance_deg2", r.variance_deg2},
          {"significant_amplitude_deg", r.significantAmplitude_deg},
          {"peak_frequency_hz", r.peakFrequency_hz},
          {"peak_period_s", r.peakPeriod_s},
          {"mean_period_s", r.meanPeriod_s},
          {"zero_crossing_period_s", r.zeroCrossingPeriod_s},
          {"band_95",
           QJsonObject{{"low_hz", r.varianceBand.low_hz}, {"high_hz", r.varianceBand.high_hz}}},
          {"psd", QJsonObject{{"frequency_hz", json::toArray(f)},
                              {"density_deg2_per_hz", json::toArray(r.psd.density)}}},
          {"amplitude_spectrum", QJsonObject{{"frequency_hz", json::toArray(f)},
                                             {"amplitude_deg", json::toArray(r.amplitude_deg)}}}};
}

void printSummary(const program::RecordSpectrum& r, const io::AngleRecord& record) {
  std::printf("Record       %s  (column %s, %zu rows)\n", record.source.c_str(),
              record.valueColumn.c_str(), record.series.size());
  std::printf("Grid         %.6g Hz over %.1f s; Welch segments of %zu samples (%.4g Hz)\n",
              r.sampleRate_hz, r.duration_s, r.segmentLength, r.psd.step_hz());
  std::printf("Signif. amp. %.3f deg (2 sqrt(m0)); RMS %.3f deg\n", r.significantAmplitude_deg,
              std::sqrt(r.variance_deg2));
  std::printf("Peak         %.4f Hz (T = %.2f s)\n", r.peakFrequency_hz, r.peakPeriod_s);
  std::printf("Periods      mean T1 = %.2f s, zero-crossing Tz = %.2f s\n", r.meanPeriod_s,
              r.zeroCrossingPeriod_s);
  std::printf("95 %% band    %.4f - %.4f Hz\n", r.varianceBand.low_hz, r.varianceBand.high_hz);
}

}  // namespace

int runSpectrum(const QStringList& args) {
  CommandLine cl("spectrum", kSynopsis);
  declareOptions(cl);
  if (!cl.parse(args)) return kOk;
  program::RecordSpectrumOptions options;
  if (auto n = cl.number("segments")) {
    if (*n < 1 || *n != std::floor(*n))
      throw CliError("spectrum: --segments must be a whole number >= 1");
    options.segments = static_cast<std::size_t>(*n);
  }
  const auto record = loadRecord(cl, "input");
  const auto r = program::analyzeRecordSpectrum(record.series, options);
  if (cl.isSet("psd-out"))
    writeColumns(cl.value("psd-out"), {"frequency_hz", "density_deg2_per_hz", "amplitude_deg"},
                 {r.psd.frequency_hz, r.psd.density, r.amplitude_deg});
  if (cl.isSet("json")) {
    printJson(spectrumJson(r, record));
  } else {
    printSummary(r, record);
  }
  return kOk;
}

}  // namespace rb::cli
