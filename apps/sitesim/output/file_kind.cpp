#include "file_kind.h"

#include <sys/stat.h>

namespace sitesim::cli {

std::string file_kind(mode_t mode) {
  if (S_ISREG(mode)) return "a regular file";
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISLNK(mode)) return "a symbolic link";
  return "not a regular file";
}

std::string special_file_kind(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) return "";
  if (S_ISREG(st.st_mode)) return "";
  if (!S_ISLNK(st.st_mode)) return file_kind(st.st_mode);
  struct stat to {};
  if (::stat(path.c_str(), &to) != 0) return "a dangling symbolic link";
  if (S_ISREG(to.st_mode)) return "";
  return "a symbolic link to " + file_kind(to.st_mode) + " (not followed)";
}

}  // namespace sitesim::cli
