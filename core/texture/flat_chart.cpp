#include "core/texture/flat_chart.h"

#include <cmath>
#include <utility>

#include "core/mesh/uv_overlaps.h"
#include "core/stretch/chart_stretch.h"
#include "core/texture/chart_segmentation.h"
#include "core/texture/lscm.h"

namespace shellmaps {

FlatChart flatten_chart(const TriMesh& mesh, std::vector<int> faces) {
  FlatChart c;
  c.faces = std::move(faces);
  TriMesh sub = chart_submesh(mesh, c.faces, &c.global_vertex);
  c.local_F = sub.F;
  const LSCMResult r = lscm(sub);
  if (!r.status.ok()) return c;
  c.uv = r.vertex_uv;
  sub.UV = r.uv;
  ChartStretch s = compute_chart_stretch(sub);
  double signed_area = s.area_2d.sum();
  if (signed_area < 0) {  // a mirrored chart: flip u so it turns the way its faces do
    c.uv.col(0) *= -1.0;
    for (int f = 0; f < sub.num_faces(); ++f)
      for (int k = 0; k < 3; ++k) sub.UV(f, 2 * k) *= -1.0;
    s = compute_chart_stretch(sub);
    c.mirrored = true;
  }
  c.area_3d = s.area_3d.sum();
  c.area_2d = s.area_2d.sum();
  c.l2 = s.l2;
  c.valid = s.flipped == 0 && std::isfinite(s.l2) && c.area_2d > 0 && find_uv_overlaps(sub, 1).pairs.empty();
  return c;
}

}  // namespace shellmaps
