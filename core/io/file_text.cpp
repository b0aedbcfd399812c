#include "io/file_text.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "io/csv_reader.h"

namespace rb::io {
namespace {

class Descriptor {
 public:
  explicit Descriptor(const std::string& path) : fd_(::open(path.c_str(), O_RDONLY | O_CLOEXEC)) {}
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

std::size_t pageSize() {
  static const auto size = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
  return size;
}

// Reads to the end in growing chunks: special files report no usable size.
std::string readAll(int fd, const std::string& path) {
  std::string text;
  std::size_t used = 0;
  while (true) {
    if (text.size() - used < 65536)
      text.resize(text.size() + std::max<std::size_t>(65536, text.size()));
    const ssize_t got = ::read(fd, text.data() + used, text.size() - used);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) throw CsvError(path + ": cannot read the file");
    if (got == 0) break;
    used += static_cast<std::size_t>(got);
  }
  text.resize(used);
  return text;
}

}  // namespace

FileText::FileText(const std::string& path) {
  const Descriptor fd(path);
  if (fd.get() < 0) throw CsvError(path + ": cannot open the file (" + std::strerror(errno) + ")");
  struct stat info {};
  if (::fstat(fd.get(), &info) != 0) throw CsvError(path + ": cannot read the file");
  if (S_ISDIR(info.st_mode)) throw CsvError(path + ": is a directory, not a file");
  if (S_ISREG(info.st_mode) && info.st_size > 0) {
    const auto size = static_cast<std::size_t>(info.st_size);
    void* map = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE, fd.get(), 0);
    if (map != MAP_FAILED) {
      ::madvise(map, size, MADV_SEQUENTIAL);  // read-ahead, and pages dropped behind the reader
      map_ = map;
      text_ = std::string_view(static_cast<const char*>(map), size);
      consumed(0);
      return;
    }
  }
  copy_ = readAll(fd.get(), path);
  text_ = copy_;
}

FileText::~FileText() {
  if (map_) ::munmap(map_, text_.size());
}

void FileText::consumed(std::size_t bytes) {
  if (!map_) return;
  auto* base = static_cast<char*>(map_);
  const std::size_t whole = std::min(bytes, text_.size()) / pageSize() * pageSize();
  if (whole > released_) {
    ::madvise(base + released_, whole - released_, MADV_DONTNEED);
    released_ = whole;
  }
  // One call maps the next window (from the page cache, reading ahead if need be); advice only:
  // kernels before 5.14 refuse it, and the pages then fault in one by one as before.
  const std::size_t ahead = std::min(text_.size(), bytes + kWindow);
  if (ahead > mapped_) {
    const std::size_t from = mapped_ / pageSize() * pageSize();
    ::madvise(base + from, ahead - from, MADV_POPULATE_READ);
    mapped_ = ahead;
  }
}

}  // namespace rb::io
