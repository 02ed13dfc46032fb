// Benchmark of the texture-space optimization (issue 6, spec §7): L2n before and after, and the
// time per iteration, for every offset method on spot (its own UVs, mirrored charts) and on
// camelhead_11k (an LSCM chart, core/texture/lscm.h), beside the paper's Figures 8/9 (one model):
// normal 3.0978 -> 1.5462, distance gradient 1.9479 -> 1.2435, Poisson 1.3142 -> 1.2084.
// Baseline in the same process: one full compute_tet_stretch pass over the same shell (the
// ratio says how many full stretch evaluations one optimizer iteration costs). Not a test.
//
// usage: bench_texture_optimizer [iterations (default 10)] [height fraction (default 0.1)] [--prevent]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "core/texture/lscm.h"
#include "core/generation/shell_generation.h"
#include "core/stretch/tet_stretch.h"
#include "core/texture/texture_optimizer.h"
#include "readers/read_mesh.h"

using namespace shellmaps;

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void run(const TriMesh& mesh, const char* label, int iterations, double fraction, bool prevent) {
  for (OffsetMethod m : {OffsetMethod::Poisson, OffsetMethod::PoissonLsq, OffsetMethod::Normal,
                         OffsetMethod::DistanceGradient}) {
    ShellOptions o;
    o.method = m;
    o.height = fraction;
    o.texture = TextureSpaceKind::UV;
    o.prevent_intersections = prevent;
    const double tg = now();
    const ShellResult sr = generate_shell(mesh, o);
    const double gen_s = now() - tg;
    if (!sr.status.ok()) {
      std::printf("%-10s %-18s generation failed: %s\n", label, to_string(m), sr.status.message.c_str());
      continue;
    }
    const double ts = now();
    const GlobalStretch g = global_stretch(sr.shell, 1);
    const double stretch_s = now() - ts;
    TextureOptimizerOptions opt;
    opt.iterations = iterations;
    const TextureOptimizerResult r = optimize_texture_space(sr.shell, opt);
    if (!r.status.ok()) {
      std::printf("%-10s %-18s optimizer failed: %s\n", label, to_string(m), r.status.message.c_str());
      continue;
    }
    const double per_it = r.iterations > 0 ? r.time_s / r.iterations : 0;
    std::printf("%-10s %-18s tets %7d  L2n %.4f -> %.4f  Linf %.3f -> %.3f  inverted %lld -> %lld  moved %d/%d  "
                "%.3f s/iter (= %.1f x one stretch pass of %.4f s)  generate %.2f s\n",
                label, to_string(m), sr.shell.num_tets(), g.l2, r.after.l2, r.before.linf, r.after.linf,
                r.before.inverted, r.after.inverted, r.moved_vertices, r.movable_vertices, per_it,
                stretch_s > 0 ? per_it / stretch_s : 0.0, stretch_s, gen_s);
    std::printf("           per iteration L2n:");
    for (double v : r.l2n_per_iteration) std::printf(" %.4f", v);
    std::printf("\n");
    std::fflush(stdout);
  }
}

}  // namespace

int main(int argc, char** argv) {
  int iterations = 10;
  double fraction = 0.1;
  bool prevent = false;
  int pos = 0;
  for (int a = 1; a < argc; ++a) {
    if (!std::strcmp(argv[a], "--prevent")) prevent = true;
    else if (pos++ == 0) iterations = std::atoi(argv[a]);
    else fraction = std::atof(argv[a]);
  }
  const std::string dir = SHELLMAPS_SHARED_MESHES;
  std::printf("texture optimizer: %d iterations, h = %.3f of the bbox diagonal, prevention %s\n", iterations, fraction,
              prevent ? "on" : "off");
  std::printf("paper (one model): normal 3.0978 -> 1.5462, distance gradient 1.9479 -> 1.2435, Poisson 1.3142 -> 1.2084\n");
  TriMesh spot;
  if (read_mesh(dir + "/spot_triangulated.obj", spot).ok() && spot.has_uv()) run(spot, "spot", iterations, fraction, prevent);
  else std::printf("spot_triangulated.obj not available\n");
  TriMesh camel;
  if (read_mesh(dir + "/camelhead_11k.off", camel).ok()) {
    const double t0 = now();
    const LSCMResult l = lscm(camel);
    if (!l.status.ok()) {
      std::printf("camelhead LSCM failed: %s\n", l.status.message.c_str());
    } else {
      std::printf("camelhead LSCM: %.3f s, %d flipped faces\n", now() - t0, l.flipped_faces);
      camel.UV = l.uv;
      run(camel, "camelhead", iterations, fraction, prevent);
    }
  } else {
    std::printf("camelhead_11k.off not available\n");
  }
  return 0;
}
