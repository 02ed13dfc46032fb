// Benchmark of volume-texture sampling (spec §10): on the shell of a generated shape (the
// built-in torus, or a mesh given; Poisson offset, h = 10% of the diagonal, atlas texture
// space) it samples the procedural noise texture on an N^3 world grid over the shell's bounds
// (core/mapping/volume_sampling.h: each tet scans the rows of its box of grid points, over the stretch
// of each row it can hold; slabs of grid layers on 1 and 2 threads), and prints
// voxels/s and the ratio against point location alone (the same grid through
// ShellMap::to_texture on 1 and 2 threads) in the same process. Target:
// >= 5 M voxels/s on 2 cores. Not a test: prints figures only.
//
// usage: bench_volume_texture [mesh] [N (default 160)]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

#include "core/mapping/geometric_texture.h"
#include "core/mesh/procedural_meshes.h"
#include "core/generation/shell_generation.h"
#include "core/mapping/shell_map.h"
#include "core/mapping/volume_sampling.h"
#include "readers/read_mesh.h"

using namespace shellmaps;

namespace {

// Process CPU seconds: on a shared machine the CPU-time ratio is steadier than the wall-time one.
double cpu() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

int main(int argc, char** argv) {
  TriMesh mesh;
  if (argc > 1 && std::string(argv[1]) != "-") {
    const Status st = read_mesh(argv[1], mesh);
    if (!st.ok()) {
      std::fprintf(stderr, "%s\n", st.message.c_str());
      return 2;
    }
  } else {
    mesh = make_named_mesh("torus");
  }
  const int N = argc > 2 ? std::atoi(argv[2]) : 160;
  ShellOptions o;
  o.method = OffsetMethod::Poisson;
  o.texture = mesh.has_uv() ? TextureSpaceKind::UV : TextureSpaceKind::Atlas;
  const ShellResult r = generate_shell(mesh, o);
  if (!r.status.ok()) {
    std::fprintf(stderr, "%s\n", r.status.message.c_str());
    return 2;
  }
  ShellMap map;
  if (!map.build(r.shell, false, true).ok()) return 2;
  const Eigen::RowVector3d lo = r.shell.X.colwise().minCoeff(), hi = r.shell.X.colwise().maxCoeff();
  RegularGrid g;
  for (int a = 0; a < 3; ++a) {
    g.dims[a] = N;
    g.origin[a] = lo[a];
    g.spacing[a] = (hi[a] - lo[a]) / (N - 1);
  }
  VolumeTexture tex;
  tex.kind = VolumeTextureKind::Noise;
  TileFrame frame;
  frame.domain = texture_domain(r.shell.texture_corners);
  frame.tile_size = 0.1;
  std::printf("%d tets, grid %d^3 = %lld voxels\n", r.shell.num_tets(), N, g.size());
  for (int threads : {1, 2}) {
    // Baseline: point location of the same grid, slab by slab as the sampler does.
    double t0 = now(), c0 = cpu();
    long long inside = 0;
    const long long slice = static_cast<long long>(N) * N;
    for (int k = 0; k < N; k += std::max(1, static_cast<int>((1 << 20) / slice))) {
      const int k1 = std::min(N, k + std::max(1, static_cast<int>((1 << 20) / slice)));
      MatrixX3d P((k1 - k) * slice, 3);
      for (long long q = 0; q < P.rows(); ++q) {
        const long long id = k * slice + q;
        P.row(q) << g.origin[0] + (id % N) * g.spacing[0], g.origin[1] + ((id / N) % N) * g.spacing[1],
            g.origin[2] + (id / slice) * g.spacing[2];
      }
      const MappedPoints m = map.to_texture(P, {}, threads);
      inside += P.rows() - m.outside;
    }
    const double locate = now() - t0, locate_cpu = cpu() - c0;
    t0 = now();
    c0 = cpu();
    const VolumeSamples s = sample_volume_texture(r.shell, g, tex, frame, {}, 1e-9, threads);
    const double sample = now() - t0, sample_cpu = cpu() - c0;
    std::printf("%d thread(s): sampling %.2f M voxels/s (%.3f s, %lld inside; location alone %.2f M/s, %lld inside), "
                "location time / sampling time %.2f (CPU time %.2f)\n",
                threads, g.size() / sample / 1e6, sample, s.inside_count, g.size() / locate / 1e6, inside,
                locate / sample, locate_cpu / sample_cpu);
  }
  return 0;
}
