#pragma once
// Side-by-side comparison of the offset methods on one mesh (the paper's Figure 5 table):
// for every method of core/generation/shell_generation.h, generate the shell and measure the
// normalized and raw L2 stretch, Linf, inverted tets (spec §6), the average distance
// between S and S' (spec §9), the exact self-intersection counts (spec §5), the mean
// offset / h, the share of faces at full height, the prevention iterations and the
// generation time.
#include <string>
#include <vector>

#include "analysis/average_distance.h"
#include "analysis/stretch_histogram.h"
#include "core/generation/shell_generation.h"
#include "core/stretch/tet_stretch.h"

namespace shellmaps {

struct MethodRow {
  OffsetMethod method = OffsetMethod::Poisson;
  std::string name;       // to_string(method)
  Status status;          // generation status; the figures below are 0 when it failed
  GlobalStretch stretch;  // L2n, L2 raw, Linf (raw, normalized), inverted, tets
  double average_distance = 0;  // spec §9, absolute units
  long long self_intersections = -1;  // offset-offset intersecting face pairs (-1: not measured)
  long long base_intersections = -1;  // offset-base intersecting face pairs
  bool valid = false;                 // spec §5: no intersection, inversion or degenerate face
  double mean_offset_over_h = 0;  // mean over base vertices of |x_{k,i} - x_{0,i}| / requested h_i
  double max_offset_over_h = 0;   // spec §10: max over shell vertices of |x_{l,i} - x_{0,i}| / ((l / k) h_i)
  double full_height_face_share = 1;  // base faces whose three vertices kept the requested h_i
  int iterations = 0;     // offset solves of the prevention loop (spec §5; 0 without prevention)
  double height = 0;      // absolute global h used
  double seconds = 0;     // wall time of generate_shell
  StretchHistogram histogram;  // volume-weighted L2 histogram (normalized values)
};

struct ComparisonOptions {
  ShellOptions shell;  // height, layers, texture space, prevention; `method` is overwritten per row
  std::vector<OffsetMethod> methods = {OffsetMethod::Normal, OffsetMethod::DistanceGradient,
                                       OffsetMethod::Poisson, OffsetMethod::PoissonLsq, OffsetMethod::Barrier};
  int threads = 0;     // for stretch and distances (0: all cores)
};

// One row per method in options.methods order. A method that fails (e.g. Unsupported in
// this build) keeps its row with the failing status; the others still run.
std::vector<MethodRow> compare_methods(const TriMesh& mesh, const ComparisonOptions& options = {},
                                       const Progress& progress = {});

// The measurements of one already generated shell (used by compare_methods).
MethodRow measure_shell(const TriMesh& mesh, const ShellResult& result, int threads = 0);

}  // namespace shellmaps
