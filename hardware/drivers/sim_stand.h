#pragma once
// SimStand: the stand as an in-process driver over StandModel (servo dynamics following the
// program, encoder quantisation, limits, fault injection), stepped by a timer at 1 kHz of device
// time; `speed` compresses time. Also a MotionSource, so a SimSensor can sit on it.
// Settings: speed, feedback_hz, servo_hz, servo_damping, encoder_step, max_angle, max_rate,
// max_acc, min_frequency, max_frequency, fault_at_s (inject a drive fault, <0: none).
#include <QElapsedTimer>
#include <QTimer>
#include <memory>
#include <mutex>

#include "drivers/stand.h"
#include "sim/motion_source.h"
#include "sim/stand_model.h"

namespace rb::hw {

class SimStand : public Stand, public MotionSource {
  Q_OBJECT
 public:
  explicit SimStand(QObject* parent = nullptr);
  ~SimStand() override;
  QString kind() const override { return "sim"; }
  SettingsSchema settingsSchema() const override;
  QString description() const override;
  double angleAt(double host_s) const override;  // MotionSource: the true servo angle
  double simulatedUntil_s() const override;      // MotionSource: the newest simulated host time
  void injectFault();

 signals:
  void motionAdvanced();  // after each tick that simulated new motion

 public slots:
  void open() override;
  void close() override;
  void uploadProgram(const rb::program::StandProgram& p) override;
  void run() override;
  void stop() override;
  void emergencyStop() override;
  void setFeedbackRate(double hz) override;
  void requestStatus() override;

 private:
  void tick();
  void emitEvents(const StandEvents& e);
  std::unique_ptr<StandModel> model_;
  QTimer timer_{this};  // a child: it moves with the object
  double speed_ = 1.0, feedbackHz_ = 0.0, hostStart_ = 0.0, nextFeedback_ = 0.0;
  double faultAt_ = -1.0;
  std::uint32_t seq_ = 0;
  mutable std::mutex historyMutex_;  // guards the three below: a sensor may read from its thread
  MotionHistory history_;
  double historyStart_ = 0.0;  // host time of device time 0: the stand is at rest before it
  bool simulating_ = false;    // open: time advances only as far as tick() has simulated
};

}  // namespace rb::hw
