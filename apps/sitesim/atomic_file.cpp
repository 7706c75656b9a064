// write_file_atomic: an output file replaced in one step (a fresh temporary
// file beside it, fsync, rename), never through a planted name and never over
// a special file (docs/cli.md "Output files").
#include "atomic_file.h"
#include "cli_util.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <stdexcept>
#include <system_error>

namespace sitesim::cli {
namespace fs = std::filesystem;
namespace {

// What is at the output path decides how it is written.
enum class Target { create, replace, write_through };

struct Inspected {
  Target how = Target::create;
  mode_t mode = 0;  ///< permission bits to give the new file
};

const char* special_kind(mode_t m) {
  if (S_ISDIR(m)) return "a directory";
  if (S_ISFIFO(m)) return "a FIFO (named pipe)";
  if (S_ISBLK(m)) return "a block device";
  if (S_ISSOCK(m)) return "a socket";
  return "not a regular file";
}

// A regular file is replaced with its permissions kept; a symbolic link to a
// regular file, or a dangling one, is replaced as a name (never followed); a
// character device (/dev/null, a terminal) is written into, never replaced;
// anything else is refused.
Inspected inspect(const std::string& path) {
  const mode_t fresh = 0666 & ~process_umask();
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) {
    if (errno == ENOENT) return {Target::create, fresh};
    throw_os_error(path, errno);
  }
  if (S_ISLNK(st.st_mode)) {
    struct stat to {};
    if (::stat(path.c_str(), &to) != 0 || S_ISREG(to.st_mode)) return {Target::replace, fresh};
    st = to;
  }
  if (S_ISREG(st.st_mode)) return {Target::replace, static_cast<mode_t>(st.st_mode & 07777)};
  if (S_ISCHR(st.st_mode)) return {Target::write_through, 0};
  throw std::runtime_error("cannot write " + shown_path(path) + ": it is " + special_kind(st.st_mode) +
                           "; sitesim writes regular files (and character devices such as /dev/null) only");
}

void write_all(int fd, const std::string& content, const std::string& path) {
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw_os_error(path, errno);
    p += n;
    left -= static_cast<std::size_t>(n);
  }
}

void write_through(const std::string& path, const std::string& content) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) throw_os_error(path, errno);
  try {
    write_all(fd, content, path);
  } catch (...) {
    ::close(fd);
    throw;
  }
  if (::close(fd) != 0) throw_os_error(path, errno);
}

// A temporary file made with O_CREAT|O_EXCL under an unpredictable name;
// removed again unless renamed into place.
struct TempFile {
  std::string name;
  int fd = -1;
  bool renamed = false;
  ~TempFile() {
    if (fd >= 0) ::close(fd);
    if (!renamed && !name.empty()) ::unlink(name.c_str());
  }
};

fs::path parent_of(const fs::path& target) {
  return target.has_parent_path() ? target.parent_path() : fs::path(".");
}

void replace(const std::string& path, const std::string& content, mode_t mode) {
  const fs::path target(path), dir = parent_of(target);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot write " + shown_path(path) + ": cannot create directory " +
                                   shown_path(dir.string()) + ": " + ec.message());
  TempFile tmp;
  std::string name = (dir / ("." + target.filename().string() + ".tmp-XXXXXX")).string();
  tmp.fd = ::mkostemp(name.data(), O_CLOEXEC);
  if (tmp.fd < 0) throw_os_error(path, errno);
  tmp.name = name;
  if (::fchmod(tmp.fd, mode) != 0) throw_os_error(path, errno);
  write_all(tmp.fd, content, path);
  // Data on disk before the rename, so that a crash never leaves an empty file under the final name.
  if (::fsync(tmp.fd) != 0) throw_os_error(path, errno);
  const int fd = tmp.fd;
  tmp.fd = -1;
  if (::close(fd) != 0) throw_os_error(path, errno);
  if (::rename(tmp.name.c_str(), path.c_str()) != 0) throw_os_error(path, errno);
  tmp.renamed = true;
  sync_directory(dir.string());
}

std::mutex g_staging_mutex;
std::string g_staging, g_user_dir;

}  // namespace

void name_staging(const std::string& staging, const std::string& user_dir) {
  const std::lock_guard<std::mutex> lock(g_staging_mutex);
  g_staging = staging;
  g_user_dir = user_dir;
}

std::string shown_path(const std::string& path) {
  const std::lock_guard<std::mutex> lock(g_staging_mutex);
  if (g_staging.empty() || path.rfind(g_staging, 0) != 0) return path;
  const std::string rest = path.substr(g_staging.size());
  if (!rest.empty() && rest.front() != '/') return path;
  return g_user_dir + rest;
}

mode_t process_umask() {
  static const mode_t mask = [] {
    std::ifstream in("/proc/self/status");
    std::string key;
    while (in >> key) {
      if (key == "Umask:") {
        unsigned value = 022;
        in >> std::oct >> value;
        return static_cast<mode_t>(value & 0777);
      }
    }
    return static_cast<mode_t>(022);
  }();
  return mask;
}

std::string os_reason(int error) { return std::generic_category().message(error); }

void throw_os_error(const std::string& path, int error) {
  throw std::runtime_error("cannot write " + shown_path(path) + ": " + os_reason(error));
}

void sync_directory(const std::string& dir) {
  // Best effort: makes the rename durable; some file systems refuse fsync on directories.
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  (void)::fsync(fd);
  ::close(fd);
}

void write_file_atomic(const std::string& path, const std::string& content) {
  if (path.empty()) throw UsageError("an output path is empty");
  if (path.back() == '/') throw std::runtime_error("cannot write " + path + ": expected a file name, not a directory");
  const Inspected what = inspect(path);
  if (what.how == Target::write_through) write_through(path, content);
  else replace(path, content, what.mode);
}

}  // namespace sitesim::cli
