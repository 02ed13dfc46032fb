#pragma once
// The paper's Figure 5 table (one row per offset method: L2n, L2 raw, Linf, inverted tets,
// average distance, mean offset / h, time), as text or JSON. Used by `shellmap compare`
// and at the end of `shellmap demo` (on the shells it wrote).
#include <nlohmann/json.hpp>

#include <ostream>
#include <string>
#include <vector>

#include "analysis/method_comparison.h"

namespace shellmap {

// Prints a fixed-width table of `rows` under a one-line `title`; a failed method shows
// its status message instead of numbers.
void print_comparison_table(std::ostream& os, const std::string& title,
                            const std::vector<shellmaps::MethodRow>& rows);

// {"methods": [{"method", "ok", "error", "L2", "L2_raw", "Linf", "Linf_raw", "inverted",
// "tets", "average_distance", "mean_offset_over_h", "max_offset_over_h", "height", "seconds"}, ...]}.
nlohmann::json comparison_json(const std::vector<shellmaps::MethodRow>& rows);

}  // namespace shellmap
