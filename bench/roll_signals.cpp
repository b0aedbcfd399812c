#include "roll_signals.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>

#include "dsp/correlation.h"
#include "dsp/dynamic_error.h"
#include "dsp/error.h"

namespace rb::bench {
namespace {

struct RollComponent {
  double period_s;
  double amplitude_deg;
  double phase_rad;
};

// Roll spectrum of a mid-size ship: the natural period (~14.7 s, as in the Gould record of
// tests/data) dominates; wave-encounter and slow yaw-coupled components ride on it.
constexpr std::array<RollComponent, 5> kRoll = {
    {{14.7, 10.0, 0.3}, {9.5, 4.0, 1.9}, {6.2, 2.0, 4.1}, {21.0, 3.0, 2.6}, {3.1, 0.5, 5.5}}};

std::vector<double> multisine(std::size_t n, double fs) {
  std::vector<double> x(n, 0.0);
  for (const auto& c : kRoll) {
    const double w = 2.0 * std::numbers::pi / (c.period_s * fs);
    for (std::size_t i = 0; i < n; ++i)
      x[i] += c.amplitude_deg * std::sin(w * static_cast<double>(i) + c.phase_rad);
  }
  return x;
}

void writeOrThrow(std::ofstream& out, const std::string& path) {
  if (!out) throw Error("exportReferenceData(): cannot write " + path);
}

void exportOne(const std::string& directory, std::size_t n) {
  const RollPair p = makeRollPair(n, kSampleRate_hz);
  const std::string stem = directory + "/";
  const std::string dataPath = stem + "roll_" + std::to_string(n) + ".f64";
  std::ofstream data(dataPath, std::ios::binary);
  const auto bytes = static_cast<std::streamsize>(n * sizeof(double));
  data.write(reinterpret_cast<const char*>(p.reference.data()), bytes);
  data.write(reinterpret_cast<const char*>(p.device.data()), bytes);
  writeOrThrow(data, dataPath);

  const auto r = dsp::analyzeDynamicError(p.reference, p.device, kSampleRate_hz);
  const dsp::Correlator correlator(n, r.maxLag);
  const std::string resultPath = stem + "ours_" + std::to_string(n) + ".txt";
  std::ofstream result(resultPath);
  result.precision(17);
  result << r.samples << ' ' << r.maxLag << ' ' << correlator.fftLength() << ' '
         << r.errorVariance_deg2 << ' ' << r.errorRms_deg << '\n';
  writeOrThrow(result, resultPath);
}

void writeCsv(const std::filesystem::path& path, const std::vector<double>& angle_deg, double fs) {
  std::ofstream out(path, std::ios::binary);
  out << "time_s,roll_deg\n";
  std::array<char, 64> line{};
  for (std::size_t i = 0; i < angle_deg.size(); ++i) {
    const int len = std::snprintf(line.data(), line.size(), "%.3f,%.6f\n",
                                  static_cast<double>(i) / fs, angle_deg[i]);
    out.write(line.data(), len);
  }
  out.flush();
  writeOrThrow(out, path.string());
}

void exportCsvPair(const std::string& directory, std::size_t n) {
  const RollPair p = makeRollPair(n, kSampleRate_hz);
  const std::filesystem::path dir(directory);
  const std::string suffix = std::to_string(n).append(".csv");
  writeCsv(dir / ("reference_" + suffix), p.reference, kSampleRate_hz);
  writeCsv(dir / ("device_" + suffix), p.device, kSampleRate_hz);
}

}  // namespace

RollPair makeRollPair(std::size_t samples, double fs) {
  constexpr double gain = 1.015, lag_s = 0.015, bias_deg = 0.1, noise_deg = 0.03;
  RollPair p;
  p.reference = multisine(samples, fs);
  p.device.resize(samples);
  std::mt19937_64 rng(20240514);
  std::normal_distribution<double> noise(0.0, noise_deg);
  const double alpha = 1.0 / (1.0 + lag_s * fs);  // discrete first-order lag, y' = (x - y) / tau
  double lagged = p.reference.front();
  for (std::size_t i = 0; i < samples; ++i) {
    lagged += alpha * (p.reference[i] - lagged);
    p.device[i] = bias_deg + gain * lagged + noise(rng);
  }
  return p;
}

void exportReferenceData(const std::string& directory) {
  for (std::size_t n : {kShortRecord, kLongRecord}) exportOne(directory, n);
  exportCsvPair(directory, kLongRecord);
}

}  // namespace rb::bench
