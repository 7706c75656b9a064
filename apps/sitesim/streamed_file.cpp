#include "streamed_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <stdexcept>
#include <unistd.h>

namespace sitesim::cli {
namespace {

constexpr std::size_t kBlock = 1 << 20;

std::runtime_error os_error(const std::string& what, const std::string& path) {
  return std::runtime_error("cannot " + what + " " + path + ": " + std::strerror(errno));
}

}  // namespace

StreamedFile::StreamedFile(std::string path, const std::string& header)
    : path_(std::move(path)), tmp_(path_ + ".tmp." + std::to_string(::getpid())) {
  const std::filesystem::path target(path_);
  if (target.has_parent_path()) std::filesystem::create_directories(target.parent_path());
  fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd_ < 0) throw os_error("create", tmp_);
  buffer_ = header;
}

StreamedFile::StreamedFile(StreamedFile&& o) noexcept
    : path_(std::move(o.path_)), tmp_(std::move(o.tmp_)), buffer_(std::move(o.buffer_)), fd_(o.fd_) {
  o.fd_ = -1;
  o.tmp_.clear();
}

StreamedFile::~StreamedFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!tmp_.empty()) ::unlink(tmp_.c_str());
}

void StreamedFile::write(const std::string& bytes) {
  buffer_ += bytes;
  if (buffer_.size() >= kBlock) flush();
}

void StreamedFile::flush() {
  const char* p = buffer_.data();
  std::size_t left = buffer_.size();
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw os_error("write", tmp_);
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  buffer_.clear();
}

void StreamedFile::commit() {
  flush();
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) throw os_error("write", tmp_);
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) throw os_error("rename onto", path_);
  tmp_.clear();
}

}  // namespace sitesim::cli
