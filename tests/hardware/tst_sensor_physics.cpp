// The simulated sensors' physics against analytic truth (a pendulum's second-order response, the
// lever arm's apparent gain 1 + h omega^2 / g, pitch cross-coupling), and the service prediction
// for a SensorModel: H from a stand multisine, then the same model driven by the real LMG1903
// roll record itself; and over 20 stand runs, the equalised multisine's sigma and the prediction
// from its H against the field's sigma.
#include <QTest>
#include <cmath>
#include <numbers>
#include <random>
#include <span>

#include "dsp/fft.h"
#include "io/csv_reader.h"
#include "program/program_eval.h"
#include "program/record_spectrum.h"
#include "program/service_prediction.h"
#include "program/synthesis.h"
#include "sim/sensor_model.h"
#include "test_data.h"

using namespace rb;

namespace {

constexpr double kPi = std::numbers::pi;

// The model's output at `rate` for an input given at that rate, linearly interpolated at the
// model's internal steps; pitch likewise (empty: none).
std::vector<double> drive(hw::SensorModel& m, const std::vector<double>& x, double rate,
                          const std::vector<double>& pitch = {}) {
  const auto sub = static_cast<int>(std::ceil(1.0 / (rate * m.internalStep_s())));
  const double dt = 1.0 / (rate * sub);
  std::vector<double> y(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double x0 = i > 0 ? x[i - 1] : x[0];
    const double p1 = pitch.empty() ? 0.0 : pitch[i];
    const double p0 = pitch.empty() ? 0.0 : (i > 0 ? pitch[i - 1] : pitch[0]);
    for (int s = 1; s <= sub; ++s) {
      const double a = static_cast<double>(s) / sub;
      m.advance(x0 + a * (x[i] - x0), dt, p0 + a * (p1 - p0));
    }
    y[i] = m.output();
  }
  return y;
}

std::vector<double> sine(double amplitude, double f, double rate, double duration) {
  std::vector<double> x(static_cast<std::size_t>(duration * rate));
  for (std::size_t i = 0; i < x.size(); ++i)
    x[i] = amplitude * std::sin(2 * kPi * f * static_cast<double>(i) / rate);
  return x;
}

// Amplitude of the f component over the last `cycles` whole cycles (least squares on sin, cos).
double amplitudeAt(const std::vector<double>& y, double f, double rate, int cycles) {
  const auto n = static_cast<std::size_t>(std::llround(cycles * rate / f));
  double s = 0, c = 0;
  for (std::size_t i = y.size() - n; i < y.size(); ++i) {
    const double t = static_cast<double>(i) / rate;
    s += y[i] * std::sin(2 * kPi * f * t);
    c += y[i] * std::cos(2 * kPi * f * t);
  }
  return 2.0 * std::hypot(s, c) / static_cast<double>(n);
}

hw::SensorModelParams quiet(const std::string& preset) {
  auto p = hw::sensorPreset(preset);
  p.noise_deg = 0, p.resolution_deg = 0, p.randomWalk_deg_rtHz = 0;
  return p;
}

// Band-limited upsampling by zero-padding the spectrum (the record's mean removed).
std::vector<double> upsample(std::vector<double> x, std::size_t factor) {
  double mu = 0;
  for (double v : x) mu += v;
  mu /= static_cast<double>(x.size());
  for (auto& v : x) v -= mu;
  const std::size_t n = x.size(), m = n * factor;
  dsp::RealFft small(n), large(m);
  std::vector<dsp::Complex> spectrum, padded(m / 2 + 1);
  small.forward(x, spectrum);
  for (std::size_t j = 0; j < spectrum.size() && j < padded.size(); ++j) padded[j] = spectrum[j];
  if (n % 2 == 0) padded[n / 2] *= 0.5;  // the Nyquist bin splits between +- f
  std::vector<double> y;
  large.inverse(padded, y);
  for (auto& v : y) v /= static_cast<double>(n);
  return y;
}

std::vector<double> multisine(double fs, double period_s, int k0, int k1, int periods, double rms) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> phase(0.0, 2.0 * kPi);
  const double a = rms * std::sqrt(2.0 / (k1 - k0 + 1));
  std::vector<double> x(static_cast<std::size_t>(std::llround(period_s * periods * fs)), 0.0);
  for (int k = k0; k <= k1; ++k) {
    const double f = k / period_s, p = phase(rng);
    for (std::size_t i = 0; i < x.size(); ++i)
      x[i] += a * std::sin(2 * kPi * f * static_cast<double>(i) / fs + p);
  }
  return x;
}

double errorRms(const std::vector<double>& x, const std::vector<double>& y, std::size_t from) {
  double m = 0, s = 0;
  const auto n = static_cast<double>(x.size() - from);
  for (std::size_t i = from; i < x.size(); ++i) m += y[i] - x[i];
  m /= n;
  for (std::size_t i = from; i < x.size(); ++i) s += std::pow(y[i] - x[i] - m, 2);
  return std::sqrt(s / n);
}

// One stand run of the equalised multisine: the field record's Welch spectrum synthesised with
// random phases (seed), `duration_s` with 10 s ramps, sampled at fs over its steady part.
std::vector<double> equalisedMultisine(const dsp::Spectrum& psd, double fs, double duration_s,
                                       std::uint64_t seed) {
  program::SynthesisOptions o;
  o.duration_s = duration_s;
  o.seed = seed;
  const auto program = program::synthesizeProgram(psd, program::StandLimits{}, o).program;
  std::vector<double> x;
  for (double t = o.ramp_s; t < duration_s - o.ramp_s; t += 1.0 / fs)
    x.push_back(program::evaluate(program, t).angle_deg);
  return x;
}

struct Measured {
  double sigma, expanded;
};

Measured analysed(const std::vector<double>& x, const std::vector<double>& y, std::size_t from,
                  double fs) {
  const std::span<const double> xs(x.begin() + from, x.end()), ys(y.begin() + from, y.end());
  const auto r = dsp::analyzeDynamicError(xs, ys, fs);
  return {r.errorRms_deg, r.uncertainty.expanded_deg};
}

}  // namespace

class TestSensorPhysics : public QObject {
  Q_OBJECT
 private slots:
  // The LMG1903 roll record (1 Hz) the field comparisons drive the sensors with, read once.
  void initTestCase() {
    const QString path =
        test::dataPath("field/openrvdas_LMG1903_seapath/psxn23_roll_pitch_heading_heave.csv");
    RB_REQUIRE_DATA(path);
    io::CsvOptions csv;
    csv.valueColumn = "roll_deg";
    csv.timeColumn = "t_rel_s";
    RB_LOAD(record, io::readAngleRecord(path.toStdString(), csv));
    field_ = std::move(record);
  }

  void pendulumIsSecondOrder() {
    const auto p = quiet("pendulous");
    for (double f : {0.2, 1.0, 1.5}) {
      hw::SensorModel m(p);
      const auto y = drive(m, sine(2.0, f, 50.0, 80.0), 50.0);
      const double r = f / p.bandwidth_hz;
      const double gain = 1.0 / std::hypot(1 - r * r, 2 * p.damping * r);
      const double measured = amplitudeAt(y, f, 50.0, 10) / 2.0;
      QVERIFY2(std::abs(measured / gain - 1) < 0.01,
               qPrintable(QString("%1 Hz: %2 vs %3").arg(f).arg(measured).arg(gain)));
    }
  }

  void leverArmAddsTangentialAcceleration() {
    auto p = quiet("ideal");
    p.leverZ_m = 1.0;
    const double f = 0.2, w = 2 * kPi * f;
    hw::SensorModel m(p);
    const auto y = drive(m, sine(2.0, f, 50.0, 30.0), 50.0);
    const double expected = 1.0 + p.leverZ_m * w * w / 9.80665;  // 1.161
    QVERIFY2(std::abs(amplitudeAt(y, f, 50.0, 4) / 2.0 / expected - 1) < 0.005,
             qPrintable(QString::number(amplitudeAt(y, f, 50.0, 4) / 2.0)));
    // A lateral arm: second order, at twice the frequency: the centripetal -phi'^2 r_y / g and the
    // tangential phi'' r_y along z, which turns the specific force by phi phi'' r_y / g; for
    // phi = A sin(w t) the two add to an amplitude A^2 w^2 r_y / g at 2 w.
    auto q = quiet("ideal");
    q.leverY_m = 1.0;
    hw::SensorModel lateral(q);
    const auto z = drive(lateral, sine(2.0, f, 50.0, 30.0), 50.0);
    QVERIFY(std::abs(amplitudeAt(z, f, 50.0, 4) / 2.0 - 1) < 0.005);
    const double rate = 2.0 * kPi / 180.0 * w;  // peak rate, rad/s
    const double centripetal = rate * rate * q.leverY_m / 9.80665 * 180.0 / kPi;
    QVERIFY(std::abs(amplitudeAt(z, 2 * f, 50.0, 8) - centripetal) < 0.1 * centripetal);
  }

  void pitchCouplesIn() {
    auto p = quiet("ideal");
    p.pitchCoupling = 0.01;
    hw::SensorModel m(p);
    const auto y = drive(m, std::vector<double>(1500, 0.0), 50.0, sine(3.0, 0.1, 50.0, 30.0));
    QVERIFY(std::abs(amplitudeAt(y, 0.1, 50.0, 2) - 0.03) < 1e-4);
  }

  // The pendulous preset, with its noise and quantisation, on a stand multisine; then the same
  // model driven by the LMG1903 roll record (band-limited to 10 Hz): prediction within 5 %.
  void predictionMatchesTheFieldRecord() {
    const auto& record = field_;
    const double fs = 10.0;
    const auto roll = upsample(record.series.value, 10);
    hw::SensorModel field(hw::sensorPreset("pendulous"));
    const auto yField = drive(field, roll, fs);
    const std::size_t settle = 200;  // 20 s of the pendulum's start
    const double truth = errorRms(roll, yField, settle);

    const auto x = multisine(fs, 400.0, 1, 400, 8, 1.5);  // 0.0025 .. 1 Hz, 3200 s
    hw::SensorModel standSensor(hw::sensorPreset("pendulous"));
    const auto y = drive(standSensor, x, fs);
    const auto stand = program::estimateStandResponse(x, y, fs);
    dsp::UniformSeries u{0.0, fs, std::vector<double>(roll.begin() + settle, roll.end())};
    const auto p = program::predictInService(stand, program::recordCondition(u));
    const double diff = std::abs(p.predictedRms_deg - truth);
    qInfo("pendulous: predicted %.4f deg (U %.4f), field %.4f deg (%+.2f %%), uncovered %.4f",
          p.predictedRms_deg, p.uncertainty.expanded_deg, truth,
          100 * (p.predictedRms_deg / truth - 1), p.uncoveredShare);
    QVERIFY2(diff < 0.05 * truth, qPrintable(QString::number(p.predictedRms_deg)));
    QVERIFY(diff <= p.uncertainty.expanded_deg);
  }

  // Many stand runs against one field: for each linear preset, 20 runs of the equalised
  // multisine (phases and sensor noise drawn anew, 900 s each, the demo's kind of run) against
  // the same sensor driven by the whole LMG1903 record (2000 s). The targets, per run:
  // the stand's sigma within 5 % of the field's with E_n <= 1, and the prediction from the
  // run's H within 5 % of the field's. Claimed for at least 19 of the 20 runs each (a 95 %
  // statement); the stand's mean ratio within 2 %. The prediction's within 5 % only: it leaves
  // out the 0.8 % of the roll's variance outside the run's coherent band (periods under 7 s,
  // 0.096 deg RMS), reported as uncovered_share, not extrapolated; for the paper preset, whose
  // error goes with the roll rate, that part weighs most (seen: 0.954 mean, pendulous 0.988).
  void standAgreesWithTheFieldOverManyRuns() {
    const auto& record = field_;
    const double fs = 10.0;
    const std::size_t settle = 200;
    const auto roll = upsample(record.series.value, 10);
    dsp::UniformSeries u{0.0, fs, std::vector<double>(roll.begin() + settle, roll.end())};
    const auto condition = program::recordCondition(u);
    const auto psd = program::analyzeRecordSpectrum(record.series).psd;
    for (const char* preset : {"paper-inclinometer", "pendulous"}) {
      hw::SensorModel fieldSensor(hw::sensorPreset(preset));
      const auto field = analysed(roll, drive(fieldSensor, roll, fs), settle, fs);
      int standWithin = 0, standEn = 0, predictedWithin = 0, runs = 0;
      double standRatio = 0, predictedRatio = 0;
      for (std::uint64_t seed = 1; seed <= 20; ++seed, ++runs) {
        auto params = hw::sensorPreset(preset);
        params.seed = static_cast<std::uint32_t>(100 + seed);
        hw::SensorModel sensor(params);
        const auto x = equalisedMultisine(psd, fs, 900.0, seed);
        const auto y = drive(sensor, x, fs);
        const auto stand = analysed(x, y, settle, fs);
        const auto h =
            program::estimateStandResponse(std::span<const double>(x).subspan(settle),
                                           std::span<const double>(y).subspan(settle), fs);
        const double predicted = program::predictInService(h, condition).predictedRms_deg;
        standRatio += stand.sigma / field.sigma;
        predictedRatio += predicted / field.sigma;
        standWithin += std::abs(stand.sigma / field.sigma - 1) <= 0.05;
        predictedWithin += std::abs(predicted / field.sigma - 1) <= 0.05;
        standEn += program::normalisedError(stand.sigma, stand.expanded, field.sigma,
                                            field.expanded) <= 1.0;
      }
      qInfo(
          "%s: field sigma %.4f deg (U %.4f); stand / field mean %.4f, within 5 %% %d/20, "
          "E_n <= 1 %d/20; predicted / field mean %.4f, within 5 %% %d/20",
          preset, field.sigma, field.expanded, standRatio / runs, standWithin, standEn,
          predictedRatio / runs, predictedWithin);
      QVERIFY2(standWithin >= 19 && standEn >= 19 && predictedWithin >= 19, preset);
      QVERIFY2(std::abs(standRatio / runs - 1) < 0.02, preset);
      QVERIFY2(std::abs(predictedRatio / runs - 1) < 0.05, preset);
    }
  }

  // The pendulous sensor 0.2 m above the axis on the stand and 3 m above it on the ship: the
  // stand's H alone misses the ship's tangential acceleration; moved to the ship's lever arm, the
  // prediction is within 5 % of the field again.
  void leverArmDifferenceIsCorrected() {
    const auto& record = field_;
    const double fs = 10.0;
    const auto roll = upsample(record.series.value, 10);
    auto ship = hw::sensorPreset("pendulous");
    ship.leverZ_m = 3.0;
    hw::SensorModel field(ship);
    const auto yField = drive(field, roll, fs);
    const std::size_t settle = 200;
    const double truth = errorRms(roll, yField, settle);
    auto onStand = hw::sensorPreset("pendulous");
    onStand.leverZ_m = 0.2;
    hw::SensorModel standSensor(onStand);
    const auto x = multisine(fs, 400.0, 1, 400, 8, 1.5);
    auto stand = program::estimateStandResponse(x, drive(standSensor, x, fs), fs);
    dsp::UniformSeries u{0.0, fs, std::vector<double>(roll.begin() + settle, roll.end())};
    const auto condition = program::recordCondition(u);
    const double naive = program::predictInService(stand, condition).predictedRms_deg;
    program::moveLeverArm(stand, 0.2, 3.0);
    const auto p = program::predictInService(stand, condition);
    qInfo(
        "lever arm: field %.4f deg; stand's H %.4f deg (%+.1f %%), moved to 3 m %.4f deg "
        "(%+.2f %%, U %.4f)",
        truth, naive, 100 * (naive / truth - 1), p.predictedRms_deg,
        100 * (p.predictedRms_deg / truth - 1), p.uncertainty.expanded_deg);
    QVERIFY(std::abs(naive - truth) > 0.1 * truth);
    QVERIFY(std::abs(p.predictedRms_deg - truth) < 0.05 * truth);
    QVERIFY(std::abs(p.predictedRms_deg - truth) <= p.uncertainty.expanded_deg);
  }

 private:
  io::AngleRecord field_;
};

QTEST_APPLESS_MAIN(TestSensorPhysics)
#include "tst_sensor_physics.moc"
