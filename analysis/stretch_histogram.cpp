#include "analysis/stretch_histogram.h"

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace shellmaps {

namespace {
std::string num(double x) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  if (std::isnan(x)) return "nan";
  std::ostringstream os;
  os << std::setprecision(17) << x;
  return os.str();
}
std::string json_num(double x) { return std::isfinite(x) ? num(x) : "null"; }
}  // namespace

double StretchHistogram::lower_edge(int k) const {
  return k == 0 ? -std::numeric_limits<double>::infinity() : binning.lo + (k - 1) * binning.width;
}
double StretchHistogram::upper_edge(int k) const {
  return k == binning.bins + 1 ? std::numeric_limits<double>::infinity() : binning.lo + k * binning.width;
}

std::vector<double> StretchHistogram::fractions() const {
  std::vector<double> f(volume.size(), 0.0);
  if (total_volume > 0)
    for (size_t i = 0; i < volume.size(); ++i) f[i] = volume[i] / total_volume;
  return f;
}

StretchHistogram stretch_histogram(const TetStretch& s, const HistogramBins& binning, bool normalized) {
  StretchHistogram h;
  h.binning = binning;
  h.normalized = normalized;
  h.volume.assign(static_cast<size_t>(binning.bins) + 2, 0.0);
  double factor = 1.0;
  if (normalized) {
    double v = 0, vt = 0;
    for (Eigen::Index i = 0; i < s.shell_volume.size(); ++i) {
      v += s.shell_volume[i];
      vt += s.texture_volume[i];
    }
    factor = v > 0 ? std::cbrt(vt / v) : 1.0;  // spec §6 normalization
  }
  for (Eigen::Index i = 0; i < s.l2.size(); ++i) {
    const double vol = s.shell_volume[i];
    if (!(vol > 0)) continue;
    const double x = s.l2[i] * factor;
    int k;
    if (x < binning.lo) {
      k = 0;
    } else {
      const double b = std::floor((x - binning.lo) / binning.width);
      k = (std::isfinite(b) && b < binning.bins) ? static_cast<int>(b) + 1 : binning.bins + 1;
    }
    h.volume[static_cast<size_t>(k)] += vol;
  }
  for (double v : h.volume) h.total_volume += v;
  return h;
}

Status accumulate_histogram(StretchHistogram& a, const StretchHistogram& b) {
  if (a.volume.size() != b.volume.size() || a.binning.lo != b.binning.lo || a.binning.width != b.binning.width)
    return Status::Error(StatusCode::InvalidArgument, "histograms with different bins cannot be added");
  for (size_t i = 0; i < a.volume.size(); ++i) a.volume[i] += b.volume[i];
  a.total_volume += b.total_volume;
  return Status::Success();
}

std::string histogram_to_csv(const StretchHistogram& h) {
  std::ostringstream os;
  os << "lo,hi,volume,fraction\n";
  const std::vector<double> f = h.fractions();
  for (size_t k = 0; k < h.volume.size(); ++k)
    os << num(h.lower_edge(static_cast<int>(k))) << ',' << num(h.upper_edge(static_cast<int>(k))) << ','
       << num(h.volume[k]) << ',' << num(f[k]) << '\n';
  return os.str();
}

Status histogram_from_csv(const std::string& text, StretchHistogram& h) {
  std::istringstream is(text);
  std::string line;
  if (!std::getline(is, line) || line.rfind("lo,hi,volume", 0) != 0)
    return Status::Error(StatusCode::InvalidArgument, "histogram CSV: line 1 is not the header 'lo,hi,volume,fraction'");
  std::vector<double> lo, hi, vol;
  int lineno = 1;
  while (std::getline(is, line)) {
    ++lineno;
    if (line.empty()) continue;
    std::istringstream ls(line);
    std::string a, b, c;
    if (!std::getline(ls, a, ',') || !std::getline(ls, b, ',') || !std::getline(ls, c, ','))
      return Status::Error(StatusCode::InvalidArgument, "histogram CSV: line " + std::to_string(lineno) + " has fewer than 3 fields");
    try {
      lo.push_back(std::stod(a));
      hi.push_back(std::stod(b));
      vol.push_back(std::stod(c));
    } catch (const std::exception&) {
      return Status::Error(StatusCode::InvalidArgument, "histogram CSV: line " + std::to_string(lineno) + " has a bad number");
    }
  }
  if (vol.size() < 3)
    return Status::Error(StatusCode::InvalidArgument, "histogram CSV: fewer than 3 rows");
  h = StretchHistogram();
  h.binning.bins = static_cast<int>(vol.size()) - 2;
  h.binning.lo = lo[1];
  h.binning.width = hi[1] - lo[1];
  h.volume = vol;
  for (double v : vol) h.total_volume += v;
  return Status::Success();
}

std::string histogram_to_json(const StretchHistogram& h) {
  std::ostringstream os;
  const std::vector<double> f = h.fractions();
  const size_t n = h.volume.size();
  os << "{\"lo\":" << json_num(h.binning.lo) << ",\"width\":" << json_num(h.binning.width)
     << ",\"bins\":" << h.binning.bins << ",\"normalized\":" << (h.normalized ? "true" : "false")
     << ",\"total_volume\":" << json_num(h.total_volume) << ",\"underflow\":" << json_num(n ? h.volume[0] : 0)
     << ",\"overflow\":" << json_num(n ? h.volume[n - 1] : 0) << ",\"volume\":[";
  for (size_t k = 1; k + 1 < n; ++k) os << (k > 1 ? "," : "") << json_num(h.volume[k]);
  os << "],\"fraction\":[";
  for (size_t k = 1; k + 1 < n; ++k) os << (k > 1 ? "," : "") << json_num(f[k]);
  os << "]}";
  return os.str();
}

}  // namespace shellmaps
