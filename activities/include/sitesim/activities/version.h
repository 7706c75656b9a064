#pragma once
/// The sitesim version (the CMake project's), as outputs record it.

namespace sitesim::activities {

/// "0.1.0"
const char* version();

}  // namespace sitesim::activities
