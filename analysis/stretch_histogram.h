#pragma once
// Volume-weighted histogram of per-tet L2 stretch (spec §6). Fixed, documented bins so
// that histograms of different shells and runs compare bin by bin:
//   each tet contributes its shell volume V(T) at the value
//     L2(T) * (sum V' / sum V)^(1/3)   (the per-tet share of the normalized L2n; >= 1 on
//                                       average, see spec §6's lower bound)
//   bins: [1.0 + i w, 1.0 + (i+1) w) for i = 0..bins-1 with w = 0.05, bins = 40 (1.0 to 3.0),
//   plus an underflow bin (< 1.0) and an overflow bin (>= 3.0; also +inf and NaN values).
#include <string>
#include <vector>

#include "core/base/status.h"
#include "core/stretch/tet_stretch.h"

namespace shellmaps {

struct HistogramBins {
  double lo = 1.0;      // lower edge of the first regular bin
  double width = 0.05;  // width of every regular bin
  int bins = 40;        // regular bins (so the last edge is lo + bins * width = 3.0)
};

struct StretchHistogram {
  HistogramBins binning;
  // bins + 2 volumes: [0] underflow (< lo), [1..bins] regular, [bins + 1] overflow.
  std::vector<double> volume;
  double total_volume = 0;  // sum of volume
  bool normalized = true;   // values were scaled by (sum V' / sum V)^(1/3)

  double lower_edge(int k) const;  // of slot k (slot 0: -inf)
  double upper_edge(int k) const;  // of slot k (last slot: +inf)
  std::vector<double> fractions() const;  // volume / total_volume (all 0 when empty)
};

// The histogram of `s` over `binning`. normalized = false bins the raw L2(T) instead.
// Tets with V(T) = 0 contribute nothing. Deterministic (serial, index order).
StretchHistogram stretch_histogram(const TetStretch& s, const HistogramBins& binning = {},
                                   bool normalized = true);

// Adds b's volumes into a (same binning required; returns InvalidArgument otherwise).
Status accumulate_histogram(StretchHistogram& a, const StretchHistogram& b);

// CSV: a header "lo,hi,volume,fraction" and one row per slot (underflow lo = -inf,
// overflow hi = inf), numbers with 17 significant digits.
std::string histogram_to_csv(const StretchHistogram& h);
// Reads histogram_to_csv's output back; fails naming the bad line.
Status histogram_from_csv(const std::string& text, StretchHistogram& h);

// JSON object {"lo":..,"width":..,"bins":..,"normalized":..,"total_volume":..,
// "underflow":..,"overflow":..,"volume":[bins values],"fraction":[bins values]}.
std::string histogram_to_json(const StretchHistogram& h);

}  // namespace shellmaps
