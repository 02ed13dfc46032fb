// The default shell's Poisson guard (issue 18): the barrier, never worse than the paper's method.
#include "core/generation/barrier_guard.h"

#include <atomic>
#include <chrono>
#include <future>
#include <mutex>
#include <string>
#include <utility>

#include "core/base/blas_threads.h"
#include "core/base/stopwatch.h"
#include "core/generation/shell_build.h"
#include "core/generation/shell_generation.h"
#include "core/stretch/tet_stretch.h"

namespace shellmaps {

namespace {

// Above this many offset points (k n) the guard runs its two shells one after the other:
// running both at once adds their peak memory.
constexpr long long kConcurrentGuardPoints = 250000;

// A worker thread's progress, relayed to the calling thread, and its cancel flag.
struct WorkerRelay {
  std::mutex m;
  double fraction = -1;
  std::string stage;
  std::atomic<bool> cancel{false};

  void report(double f, const std::string& s) {
    std::lock_guard<std::mutex> lock(m);
    fraction = f;
    stage = s;
  }
  // Waits for the worker, forwarding its progress to `to` and the caller's abort to it.
  ShellResult wait(std::future<ShellResult>& worker, const Progress& caller, const Progress& to) {
    while (worker.wait_for(std::chrono::milliseconds(50)) != std::future_status::ready) {
      if (caller.should_abort()) cancel = true;
      double f;
      std::string s;
      {
        std::lock_guard<std::mutex> lock(m);
        f = fraction;
        s = stage;
      }
      if (f >= 0) to(f, s);
    }
    return worker.get();
  }
};

}  // namespace

ShellResult generate_guarded_barrier_shell(const TriMesh& mesh, const ShellOptions& options, const Progress& progress) {
  // Never worse than the paper's method: the valid Poisson shell first, the lower L2n kept.
  // Where that shell is valid at the full height (nothing was lowered), it is offered to the
  // barrier as its start (feasible: the exact detection passed it, within the ceiling). Where
  // the prevention loop had to lower heights, the descent from it rises into what the loop
  // avoided (gargoyle 10%: 26 rounds, the iteration limit), so the barrier starts thin, as it
  // does where no valid Poisson shell exists or the descent from it fails.
  //
  // The barrier from the thin start does not depend on the Poisson shell, and its
  // factorizations run on one core: below a size where the two runs' memory could matter it
  // starts at once on a worker thread and the Poisson loop runs here meanwhile. Where the
  // loop's first shell (plain Poisson) is valid at full height and so offered, the worker is
  // told to stop: it ends at its next abort check, and `thin` waits for it on return.
  // The worker reports and polls abort through this thread (Progress is called from one thread).
  const auto t0 = std::chrono::steady_clock::now();
  ShellOptions b = options;
  b.barrier_poisson_guard = false;
  ShellOptions p = b;
  p.method = OffsetMethod::Poisson;
  p.prevent_intersections = true;
  const Progress barrier_progress = progress.sub(0.3, 0.95);
  const ScopedBlasThreads one_setting(1);  // both runs' own settings (1) nest without a race
  WorkerRelay relay;
  std::future<ShellResult> thin;
  if (static_cast<long long>(mesh.num_vertices()) * b.layers <= kConcurrentGuardPoints) {
    Progress worker;
    worker.report = [&relay](double f, const std::string& stage) { relay.report(f, stage); };
    worker.aborted = [&relay]() { return relay.cancel.load(); };
    thin = std::async(std::launch::async, [&mesh, b, worker]() { return generate_shell(mesh, b, worker); });
  }
  auto cancel_thin = [&]() {
    if (!thin.valid()) return;
    relay.cancel = true;
    thin.wait();
    thin = {};
  };
  ShellResult poisson = generate_shell(mesh, p, progress.sub(0.0, 0.3));
  if (progress.should_abort()) {
    cancel_thin();
    return poisson;
  }
  ShellResult barrier;
  const bool offer = poisson.status.ok() && poisson.prevention_stop == "valid at full height";
  if (offer) {
    relay.cancel = true;
    const Eigen::Index rows = static_cast<Eigen::Index>(b.layers) * mesh.num_vertices();
    barrier = build_barrier_shell_from(mesh, b, poisson.shell.X.bottomRows(rows), barrier_progress);
  }
  if (!offer || (!barrier.status.ok() && barrier.status.code != StatusCode::Aborted))
    barrier = thin.valid() && !relay.cancel ? relay.wait(thin, progress, barrier_progress)
                                            : generate_shell(mesh, b, barrier_progress);
  if (!barrier.status.ok() || progress.should_abort()) return barrier;
  barrier.guard_barrier_l2n = global_stretch(barrier.shell).l2;
  if (poisson.status.ok()) barrier.guard_poisson_l2n = global_stretch(poisson.shell).l2;
  const bool keep_poisson = poisson.status.ok() && barrier.guard_poisson_l2n < barrier.guard_barrier_l2n;
  if (keep_poisson) {  // the valid Poisson shell, with the barrier's figures
    poisson.guard_barrier_l2n = barrier.guard_barrier_l2n;
    poisson.guard_poisson_l2n = barrier.guard_poisson_l2n;
    poisson.guard_kept_poisson = true;
    poisson.iterations = barrier.iterations;
    poisson.energy_start = barrier.energy_start;
    poisson.energy_end = barrier.energy_end;
  }
  ShellResult& kept = keep_poisson ? poisson : barrier;
  kept.time.total = seconds_since(t0);
  progress(1.0, "done");
  return std::move(kept);
}

}  // namespace shellmaps
