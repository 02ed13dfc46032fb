#include "comparison_table.h"

#include <cstdio>

namespace shellmap {

void print_comparison_table(std::ostream& os, const std::string& title,
                            const std::vector<shellmaps::MethodRow>& rows) {
  if (!title.empty()) os << title << "\n";
  char line[256];
  std::snprintf(line, sizeof line, "%-18s %9s %9s %9s %9s %9s %12s %10s %7s %6s %6s %9s\n", "method", "L2n",
                "L2 raw", "Linf", "inverted", "self-int", "avg dist", "offset/h", "max/h", "full", "iters", "time s");
  os << line;
  for (const auto& r : rows) {
    if (!r.status.ok()) {
      os << r.name << std::string(r.name.size() < 19 ? 19 - r.name.size() : 1, ' ') << "failed: " << r.status.message
         << "\n";
      continue;
    }
    char full[16] = "     -", iters[16] = "     -";  // not known (a shell read back from a file)
    if (r.full_height_face_share >= 0) std::snprintf(full, sizeof full, "%6.3f", r.full_height_face_share);
    if (r.iterations >= 0) std::snprintf(iters, sizeof iters, "%6d", r.iterations);
    std::snprintf(line, sizeof line, "%-18s %9.4f %9.4f %9.4f %9lld %9lld %12.6g %10.4f %7.4f %6s %6s %9.3f\n",
                  r.name.c_str(), r.stretch.l2, r.stretch.l2_raw, r.stretch.linf, r.stretch.inverted,
                  r.self_intersections + r.base_intersections, r.average_distance, r.mean_offset_over_h,
                  r.max_offset_over_h, full, iters, r.seconds);
    os << line;
  }
}

nlohmann::json comparison_json(const std::vector<shellmaps::MethodRow>& rows) {
  nlohmann::json methods = nlohmann::json::array();
  for (const auto& r : rows) {
    nlohmann::json j;
    j["method"] = r.name;
    j["ok"] = r.status.ok();
    if (!r.status.ok()) j["error"] = r.status.message;
    j["L2"] = r.stretch.l2;
    j["L2_raw"] = r.stretch.l2_raw;
    j["Linf"] = r.stretch.linf;
    j["Linf_raw"] = r.stretch.linf_raw;
    j["inverted"] = r.stretch.inverted;
    j["tets"] = r.stretch.tets;
    j["average_distance"] = r.average_distance;
    j["self_intersections"] = r.self_intersections;
    j["base_intersections"] = r.base_intersections;
    j["valid"] = r.valid;
    j["mean_offset_over_h"] = r.mean_offset_over_h;
    j["max_offset_over_h"] = r.max_offset_over_h;
    j["full_height_face_share"] = r.full_height_face_share;
    j["iterations"] = r.iterations;
    j["height"] = r.height;
    j["seconds"] = r.seconds;
    methods.push_back(j);
  }
  nlohmann::json out;
  out["methods"] = methods;
  return out;
}

}  // namespace shellmap
