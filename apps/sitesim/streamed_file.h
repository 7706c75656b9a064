#pragma once
// An output file written piece by piece (rows as replications arrive) into a
// temporary file beside it, and renamed into place only by commit(): an
// interrupted run leaves the previous file, never a half-written one.

#include <string>

namespace sitesim::cli {

class StreamedFile {
 public:
  /// Creates `path`'s temporary sibling (O_CREAT | O_EXCL, so a planted file or
  /// symlink there is refused, not followed) and writes `header`. Creates
  /// missing parent directories. Throws std::runtime_error with the OS reason.
  StreamedFile(std::string path, const std::string& header);
  StreamedFile(StreamedFile&& other) noexcept;
  StreamedFile(const StreamedFile&) = delete;
  StreamedFile& operator=(const StreamedFile&) = delete;
  StreamedFile& operator=(StreamedFile&&) = delete;
  /// Removes the temporary file unless committed.
  ~StreamedFile();

  /// Appends `bytes` (buffered; written out in blocks of about 1 MiB).
  void write(const std::string& bytes);
  /// Flushes, closes and renames the temporary file onto the path.
  void commit();

 private:
  void flush();
  std::string path_;
  std::string tmp_;
  std::string buffer_;
  int fd_ = -1;
};

}  // namespace sitesim::cli
