#pragma once
// Heavy work off the GUI thread: runs `work` on the thread pool and calls `done(result)` or
// `fail(message)` back on the owner's thread. An exception in `work` becomes `fail`'s message
// (userMessage(): its reason, without the code location core's messages start with).
// The watcher is parented to `owner`, so nothing is delivered to a destroyed owner.
#include <QFutureWatcher>
#include <QtConcurrent>
#include <optional>
#include <utility>

#include "common/user_message.h"

namespace rb::ui {

template <typename Result>
struct Outcome {
  std::optional<Result> value;
  QString error;
};

template <typename Work, typename Done, typename Fail>
void runInBackground(QObject* owner, Work work, Done done, Fail fail) {
  using Result = std::invoke_result_t<Work>;
  auto* watcher = new QFutureWatcher<Outcome<Result>>(owner);
  QObject::connect(watcher, &QFutureWatcherBase::finished, owner,
                   [watcher, done = std::move(done), fail = std::move(fail)]() mutable {
                     Outcome<Result> outcome = watcher->result();
                     watcher->deleteLater();
                     if (outcome.value)
                       done(std::move(*outcome.value));
                     else
                       fail(outcome.error);
                   });
  watcher->setFuture(QtConcurrent::run([work = std::move(work)]() mutable {
    Outcome<Result> outcome;
    try {
      outcome.value = work();
    } catch (const std::exception& e) {
      outcome.error = userMessage(e);
    }
    return outcome;
  }));
}

}  // namespace rb::ui
