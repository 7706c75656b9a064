#pragma once
// What kind of file is at a path, in words for messages: the one describer
// used wherever sitesim refuses to read or write something that is not a
// regular file.

#include <sys/types.h>

#include <string>

namespace sitesim::cli {

/// "a directory", "a FIFO (named pipe)", "a socket", "a block device", "a
/// character device", "a symbolic link", "a regular file", else "not a
/// regular file".
std::string file_kind(mode_t mode);

/// What is at `path` when it is not a regular file, "" when it is one or when
/// nothing is there: "a dangling symbolic link", "a symbolic link to a FIFO
/// (named pipe) (not followed)" and the like for a link to anything but a
/// regular file, else file_kind() of the path itself. A symbolic link to a
/// regular file counts as a regular file.
std::string special_file_kind(const std::string& path);

}  // namespace sitesim::cli
