#include "output_set.h"

#include "atomic_file.h"
#include "cli_util.h"
#include "console_text.h"
#include "staging_cleanup.h"

#include <fcntl.h>
#include <pthread.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <system_error>

namespace sitesim::cli {
namespace fs = std::filesystem;
namespace {

// Put into every staging and set-aside directory sitesim makes: only a
// directory holding it is ever removed as a leftover.
constexpr const char* kMarker = ".sitesim-staging";

// DIR absolute and without a trailing separator; a symbolic link naming the
// directory is resolved, so the swap happens beside the real directory and
// the link stays.
std::string absolute_dir(const std::string& dir) {
  fs::path p = fs::absolute(fs::path(dir)).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  std::error_code ec;
  if (fs::is_symlink(p, ec) && fs::is_directory(p, ec)) p = fs::canonical(p, ec);
  if (p == p.root_path())
    throw std::runtime_error("cannot write into " + dir + ": it is the root directory");
  return p.string();
}

bool in(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// Temporary files of write_file_atomic (".NAME.tmp-XXXXXX") or of older
// versions ("NAME.tmp.PID") for an owned NAME are the set's own leftovers, as
// is the marker of a staging directory swapped in just before a crash.
bool own_leftover(const std::vector<std::string>& owned, const std::string& name) {
  if (name == kMarker) return true;
  return std::any_of(owned.begin(), owned.end(), [&](const std::string& o) {
    return name.rfind("." + o + ".tmp-", 0) == 0 || name.rfind(o + ".tmp.", 0) == 0;
  });
}

// `DIR.tmp-XXXXXX` / `DIR.old-XXXXXX`: the names mkdtemp gives this class's directories.
bool staging_name(const std::string& name, const std::string& base) {
  if (name.size() != base.size() + 11 || name.rfind(base, 0) != 0) return false;
  const std::string tag = name.substr(base.size(), 5);
  return tag == ".tmp-" || tag == ".old-";
}

// A real directory (not a link) holding the marker as a regular file.
bool marked(const fs::path& dir) {
  std::error_code ec;
  return fs::is_directory(fs::symlink_status(dir, ec)) &&
         fs::is_regular_file(fs::symlink_status(dir / kMarker, ec));
}

// Best effort: the set-aside old set is about to be removed anyway.
void mark_quietly(const std::string& dir) {
  const int fd =
      ::open((dir + "/" + kMarker).c_str(), O_WRONLY | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0600);
  if (fd >= 0) ::close(fd);
}

void mark(const std::string& dir, const std::string& user_dir) {
  const int fd = ::open((dir + "/" + kMarker).c_str(),
                        O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
  if (fd < 0) throw_os_error(user_dir, errno);
  ::close(fd);
}

// Copies a tree by hard links (a plain copy where the file system has none).
void link_tree(const fs::path& from, const fs::path& to) {
  if (!fs::is_directory(fs::symlink_status(from))) {
    std::error_code ec;
    fs::create_hard_link(from, to, ec);
    if (ec) fs::copy(from, to, fs::copy_options::copy_symlinks);
    return;
  }
  fs::create_directory(to, from);
  for (const auto& e : fs::directory_iterator(from)) link_tree(e.path(), to / e.path().filename());
}

// Blocks the terminating signals for its lifetime: between mkdtemp and the
// marker a signal would leave a staging directory no later run recognises.
class BlockTermination {
 public:
  BlockTermination() {
    sigset_t set;
    sigemptyset(&set);
    for (int s : {SIGTERM, SIGINT, SIGHUP}) sigaddset(&set, s);
    ::pthread_sigmask(SIG_BLOCK, &set, &old_);
  }
  ~BlockTermination() { ::pthread_sigmask(SIG_SETMASK, &old_, nullptr); }
  BlockTermination(const BlockTermination&) = delete;
  BlockTermination& operator=(const BlockTermination&) = delete;

 private:
  sigset_t old_{};
};

std::string make_temp_dir(const std::string& pattern, const std::string& user_dir) {
  std::string name = pattern;
  if (::mkdtemp(name.data()) == nullptr)
    throw std::runtime_error("cannot write " + user_dir +
                             ": cannot create a directory beside it: " + os_reason(errno));
  return name;
}

}  // namespace

OutputSet::OutputSet(const std::string& dir, std::vector<std::string> owned,
                     std::vector<std::string> carried)
    : user_dir_(dir),
      dir_(absolute_dir(dir)),
      lock_path_((fs::path(dir_).parent_path() /
                  ("." + fs::path(dir_).filename().string() + ".sitesim-lock"))
                     .string()),
      owned_(std::move(owned)),
      carried_(std::move(carried)) {
  std::error_code ec;
  fs::create_directories(fs::path(dir_).parent_path(), ec);
  if (ec) throw std::runtime_error("cannot write " + user_dir_ + ": " + os_reason(ec.value()));
  refuse_non_directory();  // before the lock: its file stays, and none belongs beside a file such as a scenario
  lock();
  try {
    check_existing();
    remove_leftovers();
    {
      const BlockTermination blocked;  // a signal now waits until the directory is armed and marked
      staging_ = make_temp_dir(dir_ + ".tmp-XXXXXX", user_dir_);
      cleanup::arm(staging_);
      mark(staging_, user_dir_);
    }
    name_staging(staging_, user_dir_);
    // mkdtemp makes 0700: give the set the old DIR's permissions, or the usual ones.
    struct stat st {};
    const mode_t mode =
        ::stat(dir_.c_str(), &st) == 0 ? (st.st_mode & 07777) : (0777 & ~process_umask());
    ::chmod(staging_.c_str(), mode);
  } catch (...) {
    std::error_code ignored;
    if (!staging_.empty()) fs::remove_all(staging_, ignored);
    release();
    throw;
  }
}

OutputSet::~OutputSet() {
  std::error_code ignored;
  if (!committed_ && !staging_.empty()) fs::remove_all(staging_, ignored);
  release();
}

void OutputSet::write(const std::string& name, const std::string& content) const {
  write_file_atomic(staging_ + "/" + name, content);
}

// flock on a hidden file beside DIR: the kernel drops the lock when the
// holder dies, so a stale lock file never blocks. The file is never removed:
// unlinking it would let a process that has just opened the old inode and a
// newcomer that creates a new one both hold "the" lock.
void OutputSet::lock() {
  const int fd =
      ::open(lock_path_.c_str(), O_RDWR | O_CREAT | O_NONBLOCK | O_CLOEXEC | O_NOFOLLOW | O_NOCTTY,
             0666 & ~process_umask());
  if (fd < 0) {
    const int error = errno;
    const bool denied = error == EACCES || error == EPERM || error == EROFS;
    throw std::runtime_error(
        "cannot write " + user_dir_ + ": cannot create " + lock_path_ + ": " + os_reason(error) +
        (denied ? " (the lock and the staging directory live beside DIR: its parent must be "
                  "writable)"
                : ""));
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw std::runtime_error("cannot write " + user_dir_ + ": its lock " + lock_path_ +
                             " is not a regular file");
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    ::close(fd);
    if (error == EWOULDBLOCK)
      throw std::runtime_error(
          user_dir_ + " is being written by another sitesim process (it holds " + lock_path_ +
          "); wait for it to finish or choose another output directory");
    // A file system without flock: go on without the guard, but say so.
    std::cerr << "sitesim: warning: cannot lock " << console_text(lock_path_) << " ("
              << os_reason(error) << "); a concurrent run into " << console_text(user_dir_)
              << " would not be detected\n";
    return;
  }
  lock_fd_ = fd;
}

void OutputSet::refuse_non_directory() const {
  std::error_code ec;
  const auto st = fs::symlink_status(dir_, ec);
  if (fs::exists(st) && !fs::is_directory(st))
    throw std::runtime_error("cannot write into " + user_dir_ +
                             ": it exists and is not a directory");
}

// Replacing DIR removes what it held: only what this command writes may be there.
void OutputSet::check_existing(bool again) const {
  std::error_code ec;
  const auto st = fs::symlink_status(dir_, ec);
  if (!fs::exists(st)) return;
  refuse_non_directory();
  for (const auto& e : fs::directory_iterator(dir_)) {
    const std::string name = e.path().filename().string();
    if (in(carried_, name) || own_leftover(owned_, name)) continue;
    const bool dir_entry = e.is_directory() && !e.is_symlink();
    if (in(owned_, name) && (dir_entry || (e.is_regular_file() && !e.is_symlink()))) continue;
    throw std::runtime_error(
        "cannot write into " + user_dir_ + ": it holds '" + name +
        (again ? "' (added during the run; the new outputs were discarded)" : "'") +
        ", which this command does not write (outputs replace the whole directory); "
        "choose a new or empty directory");
  }
}

// Under the lock, a staging or set-aside directory of DIR belongs to a dead
// process; only directories with sitesim's marker are taken for one.
void OutputSet::remove_leftovers() const {
  if (lock_fd_ < 0) return;
  const fs::path parent = fs::path(dir_).parent_path();
  const std::string base = fs::path(dir_).filename().string();
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(parent, ec)) {
    std::error_code ignored;
    if (staging_name(e.path().filename().string(), base) && marked(e.path()))
      fs::remove_all(e.path(), ignored);
  }
}

void OutputSet::carry_over() const {
  for (const auto& name : carried_) {
    const fs::path from = fs::path(dir_) / name;
    std::error_code ec;
    if (!fs::exists(fs::symlink_status(from, ec))) continue;
    try {
      link_tree(from, fs::path(staging_) / name);
    } catch (const fs::filesystem_error& e) {
      throw std::runtime_error("cannot write " + user_dir_ + ": cannot keep " + from.string() +
                               ": " + os_reason(e.code().value()));
    }
  }
}

void OutputSet::commit(Swap how) {
  check_existing(true);  // again: the swap would delete what a user put into DIR during the run
  carry_over();
  sync_directory(staging_);
  cleanup::hold();
  try {
    swap_in(how);
  } catch (...) {
    cleanup::release_hold();
    throw;
  }
  committed_ = true;
  release();
  cleanup::release_hold();
}

// With RENAME_EXCHANGE there is no instant without DIR. Otherwise DIR is
// absent between the two renames; a crash there leaves the old set complete
// in DIR.old-XXXXXX and the new one complete in DIR.tmp-XXXXXX.
void OutputSet::swap_in(Swap how) {
  const std::string parent = fs::path(dir_).parent_path().string();
  std::error_code ignored;
  if (how == Swap::exchange &&
      ::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, dir_.c_str(), RENAME_EXCHANGE) == 0) {
    mark_quietly(staging_);  // now the old set
    fs::remove_all(staging_, ignored);
  } else if (!fs::exists(fs::symlink_status(dir_, ignored)) &&
             ::rename(staging_.c_str(), dir_.c_str()) == 0) {
    // no old set
  } else {
    const std::string old = make_temp_dir(dir_ + ".old-XXXXXX", user_dir_);
    if (::rename(dir_.c_str(), old.c_str()) != 0 && errno != ENOENT) {
      const int error = errno;
      fs::remove(old, ignored);
      throw_os_error(user_dir_, error);
    }
    mark_quietly(old);  // rename needs an empty target: marked only now
    if (::rename(staging_.c_str(), dir_.c_str()) != 0) {
      const int error = errno;
      ::rename(old.c_str(), dir_.c_str());
      throw_os_error(user_dir_, error);
    }
    fs::remove_all(old, ignored);
  }
  fs::remove(fs::path(dir_) / kMarker, ignored);  // swapped in with the set
  sync_directory(parent);
}

void OutputSet::release() {
  cleanup::disarm();
  if (!staging_.empty()) name_staging("", "");
  if (lock_fd_ < 0) return;
  ::close(lock_fd_);  // the file stays: see lock()
  lock_fd_ = -1;
}

}  // namespace sitesim::cli
