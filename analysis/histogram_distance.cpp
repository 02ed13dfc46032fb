#include "analysis/histogram_distance.h"

#include <cmath>

namespace shellmaps {

HistogramDistance earth_movers_distance(const std::vector<double>& a, const std::vector<double>& b,
                                        double bin_width) {
  HistogramDistance d;
  if (a.size() != b.size()) {
    d.status = Status::Error(StatusCode::InvalidArgument, "histograms have " + std::to_string(a.size()) +
                                                              " and " + std::to_string(b.size()) + " bins");
    return d;
  }
  double sa = 0, sb = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    sa += a[i];
    sb += b[i];
  }
  if (sa == 0 && sb == 0) return d;
  if (!(sa > 0) || !(sb > 0)) {
    d.status = Status::Error(StatusCode::InvalidArgument, "one histogram is empty and the other is not");
    return d;
  }
  double ca = 0, cb = 0, sum = 0;
  for (size_t i = 0; i + 1 < a.size(); ++i) {  // the last CDF difference is 0
    ca += a[i] / sa;
    cb += b[i] / sb;
    sum += std::abs(ca - cb);
  }
  d.emd = sum * bin_width;
  return d;
}

HistogramDistance histogram_distance(const StretchHistogram& a, const StretchHistogram& b) {
  if (a.binning.lo != b.binning.lo || a.binning.width != b.binning.width || a.volume.size() != b.volume.size()) {
    HistogramDistance d;
    d.status = Status::Error(StatusCode::InvalidArgument, "histograms with different bins cannot be compared");
    return d;
  }
  return earth_movers_distance(a.volume, b.volume, a.binning.width);
}

}  // namespace shellmaps
