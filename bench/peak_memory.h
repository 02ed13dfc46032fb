#pragma once
// Peak resident memory of this process (Linux VmHWM) for the benchmarks, with a reset so
// that each phase is measured on its own (writing 5 to /proc/self/clear_refs).
#include <fstream>
#include <string>

namespace shellmaps::bench {

inline void reset_peak() {
  std::ofstream f("/proc/self/clear_refs");
  f << "5";
}

inline double peak_mb() {  // VmHWM, MB
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return -1;
}

}  // namespace shellmaps::bench
