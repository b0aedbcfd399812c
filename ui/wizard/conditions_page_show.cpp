// The conditions page's results (plots and key figures) and the "measure now" source.
#include <QTimer>
#include <array>

#include "common/retranslate.h"
#include "wizard/conditions_page.h"
#include "wizard/run_controller.h"

namespace rb::ui {

void ConditionsPage::show(OperatingConditions c) {
  busy_ = false;
  compute_->setEnabled(true);
  const program::RecordSpectrum& s = c.spectrum;
  amplitude_->removeCurves();
  amplitude_->setCurve([] { return tr("amplitude"); }, QColor(31, 119, 180), s.psd.frequency_hz,
                       s.amplitude_deg);
  amplitude_->setBand(s.varianceBand);
  amplitude_->fitToData();
  amplitude_->replot();
  psd_->removeCurves();
  psd_->setCurve([] { return tr("PSD"); }, QColor(31, 119, 180), s.psd);
  psd_->setBand(s.varianceBand);
  psd_->fitToData();
  psd_->replot();
  // Re-rendered from the figures on a language change (and in the new locale's numbers).
  const std::array<double, 6> f{
      s.significantAmplitude_deg, std::sqrt(s.variance_deg2), s.peakPeriod_s, s.meanPeriod_s,
      s.varianceBand.low_hz,      s.varianceBand.high_hz};
  bindText(figures_, [source = c.source, f] {
    const QLocale locale;
    return tr("%1 — significant amplitude 2√m0 = %2°, σ = %3°, peak period %4 s, mean period "
              "%5 s, 95 % of the variance in %6–%7 Hz")
        .arg(source, locale.toString(f[0], 'f', 2), locale.toString(f[1], 'f', 3),
             locale.toString(f[2], 'f', 1), locale.toString(f[3], 'f', 1),
             locale.toString(f[4], 'f', 3), locale.toString(f[5], 'f', 3));
  });
  context_.conditions = std::move(c);
  // A new target invalidates a program made for the old one.
  context_.program.reset();
  emit completeChanged();
}

void ConditionsPage::measureNow() {
  std::shared_ptr<hw::AngleSensor> sensor;
  if (!attempt(tr("Measure now"), [&] { sensor = makeSensorFor(context_.connections); })) return;
  busy_ = true;
  compute_->setEnabled(false);
  emit completeChanged();
  const double rate = sensor->nominalRate_hz();
  const auto wanted = static_cast<std::size_t>(measureDuration_->value() * rate);
  auto record = std::make_shared<dsp::TimedSeries>();
  // Time from the frame index on the sensor's grid, so a compressed simulation keeps its rate.
  connect(sensor.get(), &hw::AngleSensor::samplesReady, this,
          [this, sensor, record, rate, wanted](const hw::SensorBlockPtr& block) {
            for (const auto& s : block->samples) {
              if (record->size() >= wanted || !std::isfinite(s.roll_deg)) continue;
              record->time_s.push_back(static_cast<double>(s.index) / rate);
              record->value.push_back(s.roll_deg);
            }
            if (record->size() < wanted || !sensor->property("open").toBool()) return;
            sensor->setProperty("open", false);
            sensor->close();
            QTimer::singleShot(0, this, [this, sensor, record] {
              busy_ = false;
              compute_->setEnabled(true);
              attempt(tr("Measure now"), [&] {
                OperatingConditions c;
                c.source = tr("measured now with %1").arg(sensor->description());
                c.spectrum = recordSpectrum(*record, tr("measured now"));
                c.record = *record;
                show(std::move(c));
              });
              sensor->disconnect(this);
              emit completeChanged();
            });
          });
  connect(sensor.get(), &hw::AngleSensor::linkLost, this, [this](const QString& reason) {
    busy_ = false;
    compute_->setEnabled(true);
    showProblem(tr("The sensor link was lost: %1").arg(reason));
    emit completeChanged();
  });
  sensor->setProperty("open", true);
  sensor->open();
}

}  // namespace rb::ui
