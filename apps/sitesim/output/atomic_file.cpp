// AtomicWriter and write_file_atomic: an output file replaced in one step (a
// fresh temporary file beside it, fsync, rename), never through a planted
// name and never over a special file (docs/cli.md "Output files").
#include "atomic_file.h"
#include "cli_util.h"
#include "file_kind.h"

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

// /dev/stdout and the like (a link to /proc/...): replacing such a link as a
// name would replace the system's /dev/stdout, following it is refused.
// Returns the link's target when it is such a link, else "".
std::string fd_link(const std::string& path) {
  std::error_code ec;
  const std::string to = fs::read_symlink(path, ec).string();
  return to.rfind("/proc/", 0) == 0 ? to : "";
}

// A regular file is replaced with its permissions kept; a symbolic link to a
// regular file, or a dangling one, is replaced as a name (never followed); a
// character device (/dev/null, a terminal) named directly is written into,
// never replaced; anything else, a link to a device or FIFO included, is
// refused: a planted `out.json -> /dev/tty1` must not be written through.
Inspected inspect(const std::string& path) {
  const mode_t fresh = 0666 & ~process_umask();
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) {
    if (errno == ENOENT) return {Target::create, fresh};
    throw_os_error(path, errno);
  }
  if (S_ISREG(st.st_mode)) return {Target::replace, static_cast<mode_t>(st.st_mode & 07777)};
  if (S_ISCHR(st.st_mode)) return {Target::write_through, 0};
  struct stat to {};
  if (const std::string fd = S_ISLNK(st.st_mode) ? fd_link(path) : ""; !fd.empty())
    throw std::runtime_error("cannot write " + shown_path(path) +
                             ": it is a symbolic link to an open file descriptor (" + fd +
                             "); write to a file by its own name");
  if (S_ISLNK(st.st_mode) && (::stat(path.c_str(), &to) != 0 || S_ISREG(to.st_mode)))
    return {Target::replace, fresh};
  throw std::runtime_error(
      "cannot write " + shown_path(path) + ": it is " + special_file_kind(path) +
      "; sitesim writes regular files (and character devices such as /dev/null) only");
}

void write_all(int fd, const char* p, std::size_t left, const std::string& path) {
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw_os_error(path, errno);
    p += n;
    left -= static_cast<std::size_t>(n);
  }
}

// The device named by `path` itself: O_NOFOLLOW and a check of what was
// opened, so that a link swapped in after inspect() is not followed.
int open_device(const std::string& path) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC | O_NOFOLLOW);
  if (fd < 0) throw_os_error(path, errno);
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISCHR(st.st_mode)) {
    ::close(fd);
    throw std::runtime_error("cannot write " + shown_path(path) +
                             ": it changed while being opened");
  }
  return fd;
}

fs::path parent_of(const fs::path& target) {
  return target.has_parent_path() ? target.parent_path() : fs::path(".");
}

}  // namespace

AtomicWriter::AtomicWriter(std::string path) : path_(std::move(path)) {
  if (path_.empty()) throw UsageError("an output path is empty");
  if (path_.back() == '/')
    throw std::runtime_error("cannot write " + path_ + ": expected a file name, not a directory");
  const Inspected what = inspect(path_);
  if (what.how == Target::write_through) {
    fd_ = open_device(path_);
    return;
  }
  const fs::path target(path_), dir = parent_of(target);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec)
    throw std::runtime_error("cannot write " + shown_path(path_) + ": cannot create directory " +
                             shown_path(dir.string()) + ": " + os_reason(ec.value()));
  // mkostemp: O_CREAT|O_EXCL under an unpredictable name, so nothing planted there is followed.
  std::string name = (dir / ("." + target.filename().string() + ".tmp-XXXXXX")).string();
  fd_ = ::mkostemp(name.data(), O_CLOEXEC);
  if (fd_ < 0) throw_os_error(path_, errno);
  tmp_ = name;
  if (::fchmod(fd_, what.mode) != 0) {
    const int error = errno;
    discard();
    throw_os_error(path_, error);
  }
}

AtomicWriter::AtomicWriter(AtomicWriter&& o) noexcept
    : path_(std::move(o.path_)), tmp_(std::move(o.tmp_)), fd_(o.fd_) {
  o.fd_ = -1;
  o.tmp_.clear();
}

AtomicWriter::~AtomicWriter() { discard(); }

void AtomicWriter::discard() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (!tmp_.empty()) ::unlink(tmp_.c_str());
  tmp_.clear();
}

void AtomicWriter::write(const char* data, std::size_t size) { write_all(fd_, data, size, path_); }

void AtomicWriter::commit() {
  const int fd = fd_;
  fd_ = -1;
  if (tmp_.empty()) {  // a device: nothing to rename
    if (::close(fd) != 0) throw_os_error(path_, errno);
    return;
  }
  // Data on disk before the rename, so that a crash never leaves an empty file under the final name.
  const int error = ::fsync(fd) != 0 ? errno : 0;
  if (::close(fd) != 0 || error != 0) throw_os_error(path_, error != 0 ? error : errno);
  if (::rename(tmp_.c_str(), path_.c_str()) != 0) throw_os_error(path_, errno);
  tmp_.clear();
  sync_directory(parent_of(fs::path(path_)).string());
}

namespace {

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
  AtomicWriter out(path);
  out.write(content.data(), content.size());
  out.commit();
}

}  // namespace sitesim::cli
