#pragma once
// An output that appears only when it is complete: it is written under a unique temporary name
// in the target's folder (so the final rename stays on one file system and is atomic) and
// renamed onto the target by commit(). Without commit() -- an exception, a failed signature --
// the temporary file is removed and the target, old or absent, is left as it was.
//
//   PendingFile pdf(outputPath);
//   writeTo(pdf.path());
//   sign(...);
//   pdf.commit();
#include <QString>

namespace rb::report {

class PendingFile {
 public:
  // Reserves the temporary name; throws rb::Error naming the folder when it cannot.
  explicit PendingFile(const QString& target);
  ~PendingFile();
  PendingFile(const PendingFile&) = delete;
  PendingFile& operator=(const PendingFile&) = delete;

  const QString& path() const { return path_; }
  const QString& target() const { return target_; }
  // Renames path() onto target(), replacing it; throws rb::Error when it cannot.
  void commit();

 private:
  QString target_, path_;
  bool committed_ = false;
};

}  // namespace rb::report
