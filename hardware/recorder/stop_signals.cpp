#include "recorder/stop_signals.h"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>

#include "dsp/error.h"

namespace rb::hw {
namespace {

constexpr std::array<int, 3> kSignals{SIGINT, SIGTERM, SIGHUP};
std::atomic<int> gWriteFd{-1};
struct sigaction gPrevious[3];

void onSignal(int signo) {
  const int saved = errno;
  const unsigned char byte = static_cast<unsigned char>(signo);
  if (const int fd = gWriteFd.load(); fd >= 0 && ::write(fd, &byte, 1) < 0)
    errno = saved;  // full: one is enough
  errno = saved;
}

}  // namespace

StopSignals::StopSignals(QObject* parent) : QObject(parent) {
  if (::pipe2(fds_, O_CLOEXEC | O_NONBLOCK) != 0)
    throw Error(std::string("StopSignals: pipe: ") + std::strerror(errno));
  gWriteFd = fds_[1];
  notifier_ = std::make_unique<QSocketNotifier>(fds_[0], QSocketNotifier::Read);
  connect(notifier_.get(), &QSocketNotifier::activated, this, &StopSignals::onReadable);
  struct sigaction action {};
  action.sa_handler = onSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  for (std::size_t i = 0; i < kSignals.size(); ++i) sigaction(kSignals[i], &action, &gPrevious[i]);
}

StopSignals::~StopSignals() {
  for (std::size_t i = 0; i < kSignals.size(); ++i) sigaction(kSignals[i], &gPrevious[i], nullptr);
  gWriteFd = -1;
  notifier_.reset();
  ::close(fds_[0]);
  ::close(fds_[1]);
}

QString StopSignals::describe(int signo) {
  switch (signo) {
    case SIGINT:
      return "SIGINT (Ctrl-C)";
    case SIGTERM:
      return "SIGTERM";
    case SIGHUP:
      return "SIGHUP";
    default:
      return QString("signal %1").arg(signo);
  }
}

void StopSignals::onReadable() {
  unsigned char byte = 0;
  while (::read(fds_[0], &byte, 1) == 1) {
    if (!first_) first_ = byte;
    emit stopRequested(byte, tr("stopped by %1").arg(describe(byte)));
  }
}

}  // namespace rb::hw
