#include "staging_cleanup.h"

#include <dirent.h>
#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstring>

namespace sitesim::cli::cleanup {
namespace {

constexpr std::size_t kPathMax = 4096;
constexpr int kMaxDepth = 8;
constexpr int kSignals[] = {SIGTERM, SIGINT, SIGHUP};

// Written by the main thread only while g_armed is false; read by the handler only while it is true.
char g_staging[kPathMax];
std::atomic<bool> g_armed{false};
std::atomic<bool> g_hold{false};
std::atomic<int> g_pending{0};

void remove_entries(int dir_fd, int depth);

// Removes `name` in `dir_fd`: a file, or a directory with its contents.
void remove_at(int dir_fd, const char* name, int depth) {
  if (::unlinkat(dir_fd, name, 0) == 0 || depth >= kMaxDepth) return;
  const int fd = ::openat(dir_fd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return;
  remove_entries(fd, depth + 1);
  ::close(fd);
  ::unlinkat(dir_fd, name, AT_REMOVEDIR);
}

// Deleting while reading a directory may skip entries: read again until empty.
void remove_entries(int dir_fd, int depth) {
  alignas(8) char buf[4096];
  for (int pass = 0; pass < 16; ++pass) {
    ::lseek(dir_fd, 0, SEEK_SET);
    bool any = false;
    for (;;) {
      const ssize_t n = ::getdents64(dir_fd, buf, sizeof buf);
      if (n <= 0) break;
      for (ssize_t off = 0; off < n;) {
        const auto* d = reinterpret_cast<const struct dirent64*>(buf + off);
        off += d->d_reclen;
        if (std::strcmp(d->d_name, ".") == 0 || std::strcmp(d->d_name, "..") == 0) continue;
        any = true;
        remove_at(dir_fd, d->d_name, depth);
      }
    }
    if (!any) return;
  }
}

void end_with(int sig) {
  std::signal(sig, SIG_DFL);
  std::raise(sig);  // delivered when the handler returns (sig is blocked inside it)
}

void on_signal(int sig) {
  if (g_hold.load()) {
    g_pending.store(sig);
    return;
  }
  if (g_armed.load()) {
    if (g_staging[0] != '\0') remove_tree(g_staging);
  }
  end_with(sig);
}

void install_once() {
  static const bool installed = [] {
    for (int sig : kSignals) {
      struct sigaction old {};
      if (::sigaction(sig, nullptr, &old) != 0 || old.sa_handler == SIG_IGN)
        continue;  // nohup etc.
      struct sigaction sa {};
      sa.sa_handler = on_signal;
      sigemptyset(&sa.sa_mask);
      for (int other : kSignals) sigaddset(&sa.sa_mask, other);
      ::sigaction(sig, &sa, nullptr);
    }
    return true;
  }();
  (void)installed;
}

void copy_path(char* dst, const std::string& src) {
  const std::size_t n =
      src.size() < kPathMax - 1 ? src.size() : 0;  // too long: not removed by a signal
  std::memcpy(dst, src.data(), n);
  dst[n] = '\0';
}

}  // namespace

void remove_tree(const char* path) { remove_at(AT_FDCWD, path, 0); }

void arm(const std::string& staging) {
  install_once();
  g_armed.store(false);
  copy_path(g_staging, staging);
  g_armed.store(true);
}

void disarm() { g_armed.store(false); }

void hold() { g_hold.store(true); }

void release_hold() {
  disarm();
  g_hold.store(false);
  if (const int sig = g_pending.exchange(0); sig != 0) end_with(sig);
}

}  // namespace sitesim::cli::cleanup
