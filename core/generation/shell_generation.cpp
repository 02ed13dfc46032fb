// The dispatch of generate_shell: texture space, pinned vertices, the barrier's guard, prevention.
#include "core/generation/shell_generation.h"

#include <utility>

#include "core/generation/barrier_guard.h"
#include "core/generation/base_crossing.h"
#include "core/generation/intersection_prevention.h"
#include "core/generation/pinned_shell.h"
#include "core/generation/shell_build.h"
#include "core/mesh/mesh_checks.h"
#include "core/texture/texture_space.h"

namespace shellmaps {

ShellResult generate_shell(const TriMesh& mesh, const ShellOptions& options, const Progress& progress) {
  if ((options.texture == TextureSpaceKind::LSCM || options.texture == TextureSpaceKind::Atlas) &&
      validate_for_shell(mesh).ok()) {
    // The texture space's UVs depend on the base mesh only: made once here and read as 'uv' by
    // every shell built below (the prevention loop's first and final shell, the default's
    // guard), not remade for each (an atlas of bunny 10k: ~0.2 s, three times per default run).
    // Where they cannot be made, the path below reports it as before.
    TriMesh with_uv = mesh;
    if (base_texture_uv(mesh, options.texture, with_uv.UV).ok()) {
      ShellOptions o = options;
      o.texture = TextureSpaceKind::UV;
      return generate_shell(with_uv, o, progress);
    }
  }
  if (options.pinned.empty() && (options.method == OffsetMethod::Barrier || options.prevent_intersections)) {
    ShellOptions o = options;  // spec §10: pinned vertices first (core/generation/pinned_shell.h)
    ShellResult r;
    if (generate_pinned_shell(mesh, o, progress, r)) return r;
    r = generate_shell(mesh, o, progress);
    r.status = name_base_crossing(mesh, r.status);  // the obstruction, when the base crosses itself there
    return r;
  }
  // Never worse than the paper's method (core/generation/barrier_guard.h).
  if (options.method == OffsetMethod::Barrier && options.barrier_poisson_guard)
    return generate_guarded_barrier_shell(mesh, options, progress);
  // Spec §5: core/generation/intersection_prevention.cpp; the barrier certifies its own shell (and fills
  // the achieved heights from its targets in build_shell), so it is never wrapped.
  if (options.prevent_intersections && options.method != OffsetMethod::Barrier) {
    ShellOptions plain = options;
    plain.prevent_intersections = false;
    PreventionResult p = generate_valid_shell(mesh, plain, progress);
    ShellResult r = std::move(p.result);
    r.achieved_vertex_height = p.achieved.vertex;
    r.achieved_face_height = p.achieved.face;
    r.min_achieved_height_fraction = p.achieved.min_fraction;
    r.prevention_iterations = p.iterations;
    r.prevention_stop = p.stop_reason;
    r.redirected_vertices = p.redirected_vertices;
    return r;
  }
  return build_shell(mesh, options, progress);
}

}  // namespace shellmaps
