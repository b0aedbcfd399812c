#pragma once
// The whole text of a file, read without copying: a regular file is memory-mapped read-only
// (no zero-filled buffer, no copy); anything else (a pipe, a special file) is read into memory.
// A parser that reads front to back hands back what it has passed with release(), so that a
// large file never stays resident as a whole.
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
  // cache, if they are): their pages leave this process's resident memory.
  void release(std::size_t bytes);

 private:
  std::string_view text_;
  void* map_ = nullptr;      // the mapping, when the file was mapped
  std::size_t released_ = 0;  // bytes of the mapping given back so far (whole pages)
  std::string copy_;          // the text, when the file could not be mapped
};

}  // namespace rb::io
