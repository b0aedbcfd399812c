#pragma once
// Synthetic recordings for the session tests: a two-tone roll as the reference and the same
// motion plus a 0.05 deg offset and white noise of known sigma as the device, both sampled at
// the same host times (so alignment interpolates nothing and the error is exactly the noise).
#include <QString>
#include <cmath>
#include <random>

#include "dsp/series.h"
#include "session/session_writer.h"

namespace rb::session::testing {

struct Recording {
  dsp::TimedSeries reference, device;
};

inline Recording makeRecording(double duration_s, double rate_hz, double noise_deg, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_deg);
  Recording r;
  const auto n = static_cast<std::size_t>(duration_s * rate_hz);
  for (std::size_t k = 0; k < n; ++k) {
    const double t = 100.0 + k / rate_hz;
    const double x = 5.0 * std::sin(2 * M_PI * t / 9.0) + 2.0 * std::sin(2 * M_PI * t / 5.0 + 0.3);
    r.reference.time_s.push_back(t);
    r.reference.value.push_back(x);
    r.device.time_s.push_back(t);
    r.device.value.push_back(x + 0.05 + noise(rng));
  }
  return r;
}

inline SessionMetadata exampleMetadata() {
  SessionMetadata m;
  m.device.type = QStringLiteral("electronic inclinometer");
  m.device.model = QStringLiteral("IN-360");
  m.device.serial = QStringLiteral("SN-0042");
  m.device.firmware = QStringLiteral("2.1.7");
  m.device.manufacturer = QStringLiteral("Example Sensors");
  m.device.condition = QStringLiteral("no visible damage");
  m.device.receivedDate = QStringLiteral("2024-05-02");
  m.device.tolerance_deg = 0.5;
  m.device.workingBand = dsp::Band{0.02, 0.5};
  m.operatorName = QStringLiteral("A. Operator");
  m.customer = {QStringLiteral("Shipyard Ltd"), QStringLiteral("1 Dock Road, Port"), QString()};
  m.lab = {QStringLiteral("Motion Test Lab"), QStringLiteral("5 Lab Street, City"),
           QStringLiteral("lab@example.org")};
  m.stand.model = QStringLiteral("RS-2");
  m.stand.serial = QStringLiteral("ST-7");
  m.stand.calibrationCertificate = QStringLiteral("CAL-2024-118");
  m.stand.calibrationDate = QStringLiteral("2024-01-15");
  m.stand.encoderUncertainty_deg = 0.005;
  m.environment.temperature_c = 21.5;
  m.environment.humidity_pct = 40.0;
  m.profile = QStringLiteral("roll, sea state 5");
  m.extra[QStringLiteral("order")] = QStringLiteral("PO-77");
  return m;
}

}  // namespace rb::session::testing
