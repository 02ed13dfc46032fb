#pragma once
// One chart of a texture atlas flattened on its own (spec §1 texture space): the faces'
// sub-mesh mapped to the plane by LSCM (core/texture/lscm.h), mirrored when LSCM turned it
// over, with its normalized 2D L2 stretch (Sander 2001, core/stretch/chart_stretch.h) and
// whether the map is valid (no flipped or overlapping triangle). Used by core/texture/texture_atlas.h.
#include <vector>

#include <Eigen/Core>

#include "core/base/eigen_types.h"
#include "core/mesh/tri_mesh.h"

namespace shellmaps {

struct FlatChart {  // local UV units: those of LSCM, about the 3D ones
  std::vector<int> faces;          // ids into the mesh
  std::vector<int> global_vertex;  // sub-mesh vertex -> mesh vertex
  MatrixX3i local_F;               // faces over sub-mesh vertices
  Eigen::MatrixXd uv;              // sub-mesh vertex -> (u, v)
  double l2 = 0;                   // normalized 2D L2 stretch of the chart
  double area_3d = 0, area_2d = 0;
  bool valid = false;              // LSCM succeeded with no flipped or overlapping triangle
  bool mirrored = false;
};

// Flattens the faces (ids into mesh, one connected disk expected) by LSCM; a chart that LSCM
// cannot map, or maps with a flipped or self-overlapping triangle, comes back with valid false.
FlatChart flatten_chart(const TriMesh& mesh, std::vector<int> faces);

}  // namespace shellmaps
