#pragma once
// Wall-clock seconds for the timings that results report (ShellTimings, BarrierResult, ...).
// Steady clock: never jumps with the system time.
// Spec: none of its own; the timings of spec §9 (figures) are measured with it.
#include <chrono>

namespace shellmaps {

using SteadyClock = std::chrono::steady_clock;

// Seconds elapsed since t0.
inline double seconds_since(SteadyClock::time_point t0) {
  return std::chrono::duration<double>(SteadyClock::now() - t0).count();
}

}  // namespace shellmaps
