// The driver side of docs/stand-protocol.md.
#include "drivers/serial_stand.h"

#include "stand/stand_wire.h"
#include "drivers/serial_link.h"
#include "timing/host_clock.h"

namespace rb::hw {
namespace {

QString text(std::string_view s) { return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size())); }

bool isError(const QString& reply) { return reply.startsWith("ERR"); }

}  // namespace

SerialStand::SerialStand(QObject* parent) : Stand(parent) {
  keepAlive_.setInterval(250);  // well inside the stand's 1 s watchdog
  connect(&keepAlive_, &QTimer::timeout, this, &SerialStand::requestStatus);
  timeoutTimer_.setInterval(50);
  connect(&timeoutTimer_, &QTimer::timeout, this, &SerialStand::checkTimeouts);
  connect(this, &Stand::stateChanged, this, [this](StandState s) {
    const bool moving = s == StandState::Running || s == StandState::Stopping;
    if (moving && !keepAlive_.isActive()) keepAlive_.start();
    if (!moving) keepAlive_.stop();
  });
}

SerialStand::~SerialStand() { close(); }

SettingsSchema SerialStand::settingsSchema() const {
  using T = SettingType;
  return {
      {"port", "Serial port", T::SerialPort, "", availablePorts(), "", 0, 0, ""},
      {"baud", "Baud rate", T::Choice, "115200", {"9600", "19200", "38400", "57600", "115200", "230400", "460800", "921600"}, "bit/s", 0, 0, ""},
      {"command_timeout_ms", "Reply timeout", T::Integer, 1000, {}, "ms", 10, 60000, ""},
  };
}

QString SerialStand::description() const {
  return "stand on " + settings().value("port").toString() + " at " + settings().value("baud").toString();
}

void SerialStand::open() {
  close();
  const auto s = settings();
  QString why;
  port_ = openSerialPort(s, this, &why);
  if (!port_) return emit opened(false, why);
  lost_ = false;
  lastSeq_.reset();
  clockFit_.reset();
  lastTime_ = -1e300;
  connect(port_, &QSerialPort::readyRead, this, &SerialStand::onReadyRead);
  connect(port_, &QSerialPort::errorOccurred, this, &SerialStand::onError);
  timeoutTimer_.start();
  send("*IDN?", [this](bool ok, const QString& r) {
    const auto f = r.split(',');
    if (ok && !isError(r)) identity_ = {f.value(0), f.value(1), f.value(2), f.value(3)};
  });
  send("LIM?", [this](bool ok, const QString& r) {
    const auto limits = ok ? wire::parseLimits(r.toStdString()) : std::nullopt;
    if (!limits) return emit opened(false, "the stand answered LIM? with '" + r + "'");
    limits_ = limits;
    setState(StandState::Idle);
    emit opened(true, identity_.vendor + " " + identity_.model + " " + identity_.serial);
  });
}

void SerialStand::close() {
  keepAlive_.stop();
  timeoutTimer_.stop();
  inFlight_.clear();
  framer_.reset();
  if (!port_) return;
  port_->disconnect(this);
  port_->close();
  port_->deleteLater();
  port_ = nullptr;
  if (!lost_) setState(StandState::Disconnected);
}

void SerialStand::send(const QByteArray& line, Reply reply) {
  if (!port_) {
    if (reply) reply(false, "not connected");
    return;
  }
  port_->write(line + "\n");
  inFlight_.push_back({line, std::move(reply), hostNow_s()});
}

void SerialStand::uploadProgram(const program::StandProgram& p) {
  const QStringList violations = checkProgram(p);
  if (!violations.isEmpty()) return emit programUploaded(false, "program refused: " + violations.join("; "));
  auto failure = std::make_shared<QString>();
  const auto lines = wire::programCommands(p);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const bool last = i + 1 == lines.size();
    const QByteArray line = QByteArray::fromStdString(lines[i]);
    send(line, [this, failure, last, line](bool ok, const QString& r) {
      if ((!ok || isError(r)) && failure->isEmpty()) *failure = QString::fromLatin1(line) + ": " + r;
      if (!last) return;
      if (failure->isEmpty()) setState(StandState::Ready);
      emit programUploaded(failure->isEmpty(), failure->isEmpty() ? "program uploaded" : *failure);
    });
  }
}

void SerialStand::simpleCommand(const QByteArray& line, StandState onSuccess) {
  send(line, [this, line, onSuccess](bool ok, const QString& r) {
    if (ok && !isError(r)) return setState(onSuccess);
    emit commandFailed(QString::fromLatin1(line) + ": " + r);
  });
}

void SerialStand::run() { simpleCommand("RUN", StandState::Running); }
void SerialStand::stop() { simpleCommand("STOP", StandState::Stopping); }
void SerialStand::emergencyStop() { simpleCommand("ESTOP", StandState::Fault); }

void SerialStand::setFeedbackRate(double hz) {
  send("FEED " + QByteArray::fromStdString(wire::number(hz)), [this](bool ok, const QString& r) {
    if (!ok || isError(r)) emit commandFailed("FEED: " + r);
  });
}

void SerialStand::requestStatus() {
  send("STAT?", [this](bool ok, const QString& r) {
    const auto s = ok ? wire::parseStatus(r.toStdString()) : std::nullopt;
    if (!s) return;
    static const QMap<QString, StandState> kStates{{"IDLE", StandState::Idle}, {"READY", StandState::Ready},
                                                   {"RUNNING", StandState::Running}, {"STOPPING", StandState::Stopping},
                                                   {"FAULT", StandState::Fault}};
    emit statusReceived({kStates.value(QString::fromStdString(s->state), StandState::Fault), s->t_s, s->angle_deg, s->errors});
  });
}

void SerialStand::onReadyRead() {
  const QByteArray bytes = port_->readAll();
  const double arrival = hostNow_s();
  pending_ = std::make_shared<FeedbackBlock>();
  framer_.feed(std::string_view(bytes.constData(), bytes.size()), [&](std::string_view line) { onLine(line, arrival); });
  if (pending_ && !pending_->samples.empty()) emit feedbackReady(std::move(pending_));
  pending_.reset();
}

void SerialStand::onLine(std::string_view line, double arrival) {
  if (line.substr(0, 2) == "#F") onFeedback(line, arrival);
  else if (line.substr(0, 2) == "#E") onEvent(line);
  else if (!line.empty()) onReply(line);
}

void SerialStand::onFeedback(std::string_view line, double arrival) {
  const auto f = wire::parseFeedback(line);
  if (!f || !pending_) return;
  if (lastSeq_ && f->seq != *lastSeq_ + 1) pending_->seqGaps += f->seq - *lastSeq_ - 1;
  lastSeq_ = f->seq;
  const double sent = arrival - transportLatency_s(line.size() + 1, port_ ? port_->baudRate() : 0);
  clockFit_.push(static_cast<double>(f->t_us), sent);
  const double mapped = clockFit_.fitted() ? clockFit_.map(static_cast<double>(f->t_us)) : sent;
  lastTime_ = std::max(mapped, lastTime_ + 1e-9);  // a refit never sends time backwards
  pending_->samples.push_back({lastTime_, arrival, f->seq, f->t_us, f->angle_deg});
}

void SerialStand::onEvent(std::string_view line) {
  const auto e = wire::parseEvent(line);
  if (!e) return;
  switch (e->code) {
    case wire::kRunFinished:
    case wire::kStopped: setState(state() == StandState::Fault ? StandState::Fault : StandState::Ready); break;
    case wire::kWatchdog: setState(StandState::Stopping); break;
    case wire::kEmergencyStop:
    case wire::kFault: setState(StandState::Fault); break;
    default: break;
  }
  emit eventReceived(e->code, QString::fromStdString(e->text));
}

void SerialStand::onReply(std::string_view line) {
  if (inFlight_.empty()) return;  // a late reply to a command that timed out
  InFlight head = std::move(inFlight_.front());
  inFlight_.pop_front();
  if (head.reply) head.reply(true, text(line));
}

void SerialStand::checkTimeouts() {
  const double timeout = settings().value("command_timeout_ms").toDouble() / 1000.0;
  const double now = hostNow_s();
  while (!inFlight_.empty() && now - inFlight_.front().sent_s > timeout) {
    InFlight head = std::move(inFlight_.front());
    inFlight_.pop_front();
    emit commandFailed("no reply to " + QString::fromLatin1(head.line));
    if (head.reply) head.reply(false, "no reply");
  }
}

void SerialStand::onError(QSerialPort::SerialPortError error) {
  if (meansLinkLoss(error)) loseLink(port_ ? port_->errorString() : QString("serial error"));
}

void SerialStand::loseLink(const QString& reason) {
  if (lost_ || !port_) return;
  lost_ = true;
  close();
  setState(StandState::Disconnected);
  emit linkLost(reason);
}

}  // namespace rb::hw
