#pragma once
// The output-file writer (AtomicWriter; write_file_atomic, declared in
// cli_util.h, and StreamedFile are built on it) and its helpers, shared with
// output_set.cpp.

#include <sys/types.h>

#include <cstddef>
#include <string>

namespace sitesim::cli {

/// One output file being written: the one temporary-file writer of sitesim
/// (write_file_atomic and StreamedFile use it). What is at `path` decides:
/// a regular file, a symbolic link to one or a dangling link is replaced (a
/// fresh `.NAME.tmp-XXXXXX` made by mkostemp beside it, given the old file's
/// permissions or 0666 minus the umask; commit() fsyncs it, renames it over
/// `path` and fsyncs the directory); a character device named directly is
/// written into; anything else is refused. Missing parent directories are
/// created. Errors name shown_path(path), never the temporary name.
class AtomicWriter {
 public:
  explicit AtomicWriter(std::string path);
  AtomicWriter(AtomicWriter&& other) noexcept;
  AtomicWriter(const AtomicWriter&) = delete;
  AtomicWriter& operator=(const AtomicWriter&) = delete;
  AtomicWriter& operator=(AtomicWriter&&) = delete;
  ~AtomicWriter();  ///< removes the temporary file unless committed

  void write(const char* data, std::size_t size);
  /// Puts the file in place; after it the writer holds nothing.
  void commit();

 private:
  void discard() noexcept;
  std::string path_;
  std::string tmp_;  ///< "" when writing into a device
  int fd_ = -1;
};

/// The process's file mode creation mask (read once from /proc/self/status;
/// 022 when unavailable), so that files made with mkstemp (mode 0600) get the
/// permissions an ordinary open() would have given them.
mode_t process_umask();

/// Messages name the user's path: while an output set stages `user_dir` in
/// `staging`, a path under `staging` is shown under `user_dir` ("" ends it).
void name_staging(const std::string& staging, const std::string& user_dir);

/// `path` as the user knows it (see name_staging).
std::string shown_path(const std::string& path);

/// The operating system's reason for `error` (its strerror text): the one
/// way sitesim words an OS error.
std::string os_reason(int error);

/// Throws std::runtime_error "cannot write PATH: <OS reason>" (strerror text
/// of `error`), PATH as shown_path() gives it.
[[noreturn]] void throw_os_error(const std::string& path, int error);

/// fsync of a directory, so that renames in it survive a crash (best effort).
void sync_directory(const std::string& dir);

}  // namespace sitesim::cli
