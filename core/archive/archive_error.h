#pragma once
// Errors of the archive. ArchiveError: the server refused or could not be reached; the message
// names the server (never a password) and says why. unreachable() tells a caller that may queue
// the push for later (the GUI's offline queue) from one that must report a refusal.
#include <string>

#include "dsp/error.h"

namespace rb::archive {

class ArchiveError : public rb::Error {
 public:
  explicit ArchiveError(const std::string& what, bool unreachable = false)
      : rb::Error(what), unreachable_(unreachable) {}
  bool unreachable() const { return unreachable_; }

 private:
  bool unreachable_ = false;
};

}  // namespace rb::archive
