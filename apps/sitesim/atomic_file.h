#pragma once
// Helpers of the output writers (atomic_file.cpp, output_set.cpp); the
// writer itself, write_file_atomic, is declared in cli_util.h.

#include <sys/types.h>

#include <string>

namespace sitesim::cli {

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
