#include "input_file.h"

#include <filesystem>
#include <system_error>

namespace sitesim::activities::detail {

bool open_input_file(const std::string& path, std::size_t max_bytes, std::ifstream& in,
                     std::string& error) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    error = fs::exists(path, ec) ? "not a regular file" : "no such file";
    return false;
  }
  if (const auto size = fs::file_size(path, ec); !ec && size > max_bytes) {
    error = "the file is too large (" + std::to_string(size) + " bytes; the limit is " +
            std::to_string(max_bytes >> 20) + " MiB)";
    return false;
  }
  in.open(path, std::ios::binary);
  if (!in) {
    error = "cannot open the file for reading";
    return false;
  }
  return true;
}

}  // namespace sitesim::activities::detail
