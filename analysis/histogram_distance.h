#pragma once
// Earth mover's distance between two 1-D histograms over the same bins, each normalized
// to total mass 1: EMD = w * sum_k |CDF_a(k) - CDF_b(k)| (the L1 distance of the CDFs),
// in units of the binned value. The underflow and overflow slots are treated as bins of
// the same width w just below and above the regular range, so the distance is finite.
#include <vector>

#include "analysis/stretch_histogram.h"
#include "core/base/status.h"

namespace shellmaps {

struct HistogramDistance {
  Status status;
  double emd = 0;
};

// EMD of two mass vectors over equal-width bins (same length; an all-zero vector is
// treated as empty: EMD 0 against another empty one, InvalidArgument otherwise).
HistogramDistance earth_movers_distance(const std::vector<double>& a, const std::vector<double>& b,
                                        double bin_width);

// EMD of two stretch histograms; InvalidArgument when their bins differ.
HistogramDistance histogram_distance(const StretchHistogram& a, const StretchHistogram& b);

}  // namespace shellmaps
