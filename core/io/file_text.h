#pragma once
// The whole text of a file, read without copying: a regular file is memory-mapped read-only
// (no zero-filled buffer, no copy); anything else (a pipe, a special file) is read into memory.
// A parser that reads front to back says how far it has come with consumed(): what it has passed
// leaves memory, and the next stretch is mapped in one call instead of a page fault per page.
#include <cstddef>
#include <string>
#include <string_view>

namespace rb::io {

class FileText {
 public:
  // Throws CsvError "PATH: cannot open the file (reason)" / "PATH: cannot read the file".
  explicit FileText(const std::string& path);
  ~FileText();
  FileText(const FileText&) = delete;
  FileText& operator=(const FileText&) = delete;

  std::string_view text() const { return text_; }
  // The first `bytes` of text() will not be read again (they stay readable, from the page
  // cache, if they are): their pages leave this process's resident memory, and the next
  // kWindow bytes are mapped ahead.
  void consumed(std::size_t bytes);
  static constexpr std::size_t kWindow = 4 << 20;

 private:
  std::string_view text_;
  void* map_ = nullptr;       // the mapping, when the file was mapped
  std::size_t released_ = 0;  // bytes of the mapping given back so far (whole pages)
  std::size_t mapped_ = 0;    // bytes of the mapping populated so far
  std::string copy_;          // the text, when the file could not be mapped
};

}  // namespace rb::io
