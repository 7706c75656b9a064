#pragma once
// Opening an input file (a scenario, a DXF drawing, a schedule export):
// refused with a message for the diagnostics unless it is a regular file no
// larger than its reader's limit and readable. Private to activities.

#include <cstddef>
#include <fstream>
#include <string>

namespace sitesim::activities::detail {

/// Opens `path` (binary) into `in`; false with `error` ("no such file", "not
/// a regular file", "the file is too large (N bytes; the limit is M MiB)",
/// "cannot open the file for reading") when it cannot be read.
bool open_input_file(const std::string& path, std::size_t max_bytes, std::ifstream& in,
                     std::string& error);

}  // namespace sitesim::activities::detail
