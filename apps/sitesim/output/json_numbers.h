#pragma once
// JSON output files follow the number policy of number_format.h: every
// floating-point value is rounded to 15 significant digits before nlohmann's
// shortest round-trip printing, which then prints no float noise.

#include "number_format.h"

#include <nlohmann/json.hpp>

namespace sitesim::cli {

/// Rounds every floating-point number in `j` (recursively) with round_significant.
template <class Json>
void round_json_numbers(Json& j) {
  if (j.is_number_float()) {
    j = round_significant(j.template get<double>());
  } else if (j.is_structured()) {
    for (auto& item : j) round_json_numbers(item);
  }
}

}  // namespace sitesim::cli
