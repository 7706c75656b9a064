#pragma once
// An output file written piece by piece (rows as replications arrive) into a
// temporary file beside it, and renamed into place only by commit(): an
// interrupted run leaves the previous file, never a half-written one. The
// file itself is an AtomicWriter (atomic_file.h): the same temporary names,
// permissions, fsync and error messages as every other output file.

#include "atomic_file.h"

#include <string>

namespace sitesim::cli {

class StreamedFile {
 public:
  /// Creates `path`'s temporary sibling (mkostemp: an unpredictable name, so
  /// a planted file or symlink is never followed) and writes `header`.
  /// Creates missing parent directories. Throws std::runtime_error naming
  /// the user's path with the OS reason.
  StreamedFile(std::string path, const std::string& header);
  StreamedFile(StreamedFile&& other) noexcept = default;
  StreamedFile(const StreamedFile&) = delete;
  StreamedFile& operator=(const StreamedFile&) = delete;
  StreamedFile& operator=(StreamedFile&&) = delete;
  /// Removes the temporary file unless committed.
  ~StreamedFile() = default;

  /// Appends `bytes` (buffered; written out in blocks of about 1 MiB).
  void write(const std::string& bytes);
  /// Flushes, fsyncs and renames the temporary file onto the path.
  void commit();

 private:
  void flush();
  AtomicWriter file_;
  std::string buffer_;
};

}  // namespace sitesim::cli
