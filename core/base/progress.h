#pragma once
// Progress and abort hooks for long core algorithms. Filters wire `report` to
// vtkAlgorithm::UpdateProgress and `aborted` to the abort flag; the CLI draws a bar.
// Both are optional; core calls them at real milestones, and `aborted` every few
// thousand items in long loops (from one thread only).
// Spec: none of its own; the hooks of every long step of spec §3-§7.
#include <functional>
#include <string>

namespace shellmaps {

struct Progress {
  std::function<void(double fraction, const std::string& stage)> report;  // fraction in [0, 1]
  std::function<bool()> aborted;

  void operator()(double fraction, const std::string& stage = {}) const {
    if (report) report(fraction, stage);
  }
  bool should_abort() const { return aborted && aborted(); }

  // A view of this progress mapped onto the sub-range [lo, hi] of the parent's.
  Progress sub(double lo, double hi) const {
    Progress p;
    if (report) {
      auto parent = report;
      p.report = [parent, lo, hi](double f, const std::string& s) { parent(lo + (hi - lo) * f, s); };
    }
    p.aborted = aborted;
    return p;
  }
};

}  // namespace shellmaps
