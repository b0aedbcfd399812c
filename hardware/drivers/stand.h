#pragma once
// A motion stand: identify, limits, program upload (harmonics or waveform), run, controlled stop,
// emergency stop, status and the feedback stream of the angle actually reached. Implemented by
// SerialStand (docs/stand-protocol.md) and SimStand (an in-process StandModel). Every program is
// checked against the stand's limits before anything of it is sent (programViolations()).
#include <QObject>
#include <QString>
#include <QVariantMap>
#include <optional>

#include "drivers/samples.h"
#include "drivers/settings.h"
#include "program/stand_program.h"

namespace rb::hw {

enum class StandState { Disconnected, Idle, Ready, Running, Stopping, Fault };
QString standStateName(StandState s);

struct StandIdentity {
  QString vendor, model, serial, firmware;  // from *IDN?
};

struct StandStatus {
  StandState state = StandState::Disconnected;
  double runTime_s = 0.0;
  double angle_deg = 0.0;
  int errors = 0;
};

class Stand : public QObject {
  Q_OBJECT
 public:
  using QObject::QObject;
  virtual QString kind() const = 0;  // "serial", "sim"
  virtual SettingsSchema settingsSchema() const = 0;
  void setSettings(const QVariantMap& values) {
    settings_ = resolveSettings(settingsSchema(), values);
  }
  QVariantMap settings() const {
    return settings_.isEmpty() ? resolveSettings(settingsSchema(), {}) : settings_;
  }
  virtual QString description() const = 0;

  StandIdentity identity() const { return identity_; }
  std::optional<program::StandLimits> limits() const { return limits_; }  // after opened(true)
  StandState state() const { return state_; }
  // Empty when `p` fits the limits read from the stand, else what breaks them.
  QStringList checkProgram(const program::StandProgram& p) const;

 public slots:
  virtual void open() = 0;  // connects, identifies, reads the limits -> opened()
  virtual void close() = 0;
  // Refused with programUploaded(false, why) before anything is sent if checkProgram() fails.
  virtual void uploadProgram(const rb::program::StandProgram& p) = 0;
  virtual void run() = 0;
  virtual void stop() = 0;  // controlled stop: ramp to rest
  virtual void emergencyStop() = 0;
  virtual void setFeedbackRate(double hz) = 0;  // 0: off
  virtual void requestStatus() = 0;
  // Takes in at once what has already arrived (see AngleSensor::readPending).
  virtual void readPending() {}

 signals:
  void opened(bool ok, const QString& message);
  void programUploaded(bool ok, const QString& message);
  void stateChanged(rb::hw::StandState state);
  void feedbackReady(rb::hw::FeedbackBlockPtr block);
  void eventReceived(int code, const QString& text);  // the protocol's #E events
  void statusReceived(const rb::hw::StandStatus& status);
  void commandFailed(const QString& message);
  void commandAnswered(const QString& command, const QString& reply);
  // A reply whose command had already timed out: dropped, never taken for another's.
  void lateReply(const QString& command, const QString& reply);
  void linkLost(const QString& reason);  // emitted once; the port is already closed

 protected:
  void setState(StandState s);
  StandIdentity identity_;
  std::optional<program::StandLimits> limits_;
  QVariantMap settings_;

 private:
  StandState state_ = StandState::Disconnected;
};

}  // namespace rb::hw

Q_DECLARE_METATYPE(rb::hw::StandState)
Q_DECLARE_METATYPE(rb::hw::StandStatus)
