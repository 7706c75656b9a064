#include "streamed_file.h"

namespace sitesim::cli {
namespace {

constexpr std::size_t kBlock = 1 << 20;

}  // namespace

StreamedFile::StreamedFile(std::string path, const std::string& header)
    : file_(std::move(path)), buffer_(header) {}

void StreamedFile::write(const std::string& bytes) {
  buffer_ += bytes;
  if (buffer_.size() >= kBlock) flush();
}

void StreamedFile::flush() {
  file_.write(buffer_.data(), buffer_.size());
  buffer_.clear();
}

void StreamedFile::commit() {
  flush();
  file_.commit();
}

}  // namespace sitesim::cli
