#include "frames/frame_reader.h"

#include "frames/frame_parser.h"

namespace rb::hw {

std::size_t LineFramer::feed(std::string_view bytes, const std::function<void(std::string_view)>& onLine) {
  std::size_t discarded = 0;
  while (!bytes.empty()) {
    const auto lf = bytes.find('\n');
    const auto chunk = bytes.substr(0, lf);
    if (!overflow_) {
      if (pending_.size() + chunk.size() > maxLine_) {
        overflow_ = true;
        pending_.clear();
      } else {
        pending_.append(chunk);
      }
    }
    if (lf == std::string_view::npos) break;
    bytes.remove_prefix(lf + 1);
    if (overflow_) {
      ++discarded;
    } else {
      std::string_view line = pending_;
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      onLine(line);
    }
    pending_.clear();
    overflow_ = false;
  }
  return discarded;
}

void LineFramer::reset() {
  pending_.clear();
  overflow_ = false;
}

void FrameReader::feed(std::string_view bytes, const FrameHandler& onFrame) {
  counters_.bytes += bytes.size();
  counters_.bad += framer_.feed(bytes, [&](std::string_view line) {
    const auto r = parseSensorLine(line, options_);
    if (r.status == ParseStatus::Frame) {
      ++counters_.good;
      onFrame(r.frame, line.size() + 2);
    } else if (r.status == ParseStatus::Bad) {
      ++counters_.bad;
    } else {
      ++counters_.ignored;
    }
  });
}

void FrameReader::reset() {
  framer_.reset();
  counters_ = {};
}

}  // namespace rb::hw
