#pragma once
// Chart segmentation for a texture atlas (spec §1 texture space): region growing on face normals,
// then every chart made a topological disk (one boundary loop, Euler characteristic 1)
// by splitting it in two from far-apart seeds, recursively.
#include <vector>

#include "core/base/eigen_types.h"
#include "core/base/status.h"
#include "core/mesh/tri_mesh.h"

namespace shellmaps {

struct ChartSegmentationOptions {
  double max_normal_deviation_deg = 50.0;  // a face joins a chart while angle(n_f, chart mean normal) < this
  int min_chart_faces = 10;  // smaller grown charts, and small islands inside one other chart, join a neighbour
};

struct ChartSegmentation {
  Status status;
  int count = 0;              // number of charts
  Eigen::VectorXi face_chart; // per face: its chart, 0..count-1 (empty on failure)
  int disk_splits = 0;        // splits made to turn non-disk charts into disks
};

// Per face f and corner c: the face across edge (F(f, c), F(f, c+1)), or -1 when that edge
// is on the boundary or is shared by more than two faces. O(F log F).
MatrixX3i face_adjacency(const TriMesh& mesh);

// Segments the mesh (closed or open, manifold, oriented; checked with validate_for_shell,
// whose error is returned as is) into charts that are topological disks. Seeds are chosen
// farthest-point style (the unassigned face farthest, through the face graph, from all
// charts so far); a chart grows over edges, smallest normal deviation first, while the
// deviation from its area-weighted mean normal stays under the threshold. Then charts with
// fewer than min_chart_faces faces, or with at most 5 min_chart_faces faces enclosed by a single
// other chart of at least 4 times their size, join the neighbour
// they share the most edges with (among those whose mean normal is within 1.5 times the
// threshold); finally non-disks are split (make_disk_charts). InvalidArgument
// when the threshold is not in (0, 180].
ChartSegmentation segment_charts(const TriMesh& mesh, const ChartSegmentationOptions& options = {});

// The faces (ids into mesh.F) as a mesh of their own: vertices renumbered in order of first
// use; *global_vertex (when given) receives, per sub-mesh vertex, its vertex in `mesh`.
TriMesh chart_submesh(const TriMesh& mesh, const std::vector<int>& faces, std::vector<int>* global_vertex = nullptr);

// True when the faces (ids into mesh.F) form a topological disk: one face-connected,
// manifold, oriented component with one boundary loop and Euler characteristic 1.
bool chart_is_disk(const TriMesh& mesh, const std::vector<int>& faces);

// Splits a chart (edge-connected face ids, at least 2) into two edge-connected parts grown
// together (Dijkstra over face centroids) from two far-apart faces of the chart; adjacency
// from face_adjacency. A chart of one face is returned as the first part, the second empty.
std::vector<std::vector<int>> split_chart(const TriMesh& mesh, const MatrixX3i& adjacency,
                                          const std::vector<int>& faces);

// Splits the chart with split_chart, recursively, until every part is a disk; appends the
// parts to `out` and returns the number of splits made (0 when the chart is already a disk).
int make_disk_charts(const TriMesh& mesh, const MatrixX3i& adjacency, const std::vector<int>& faces,
                     std::vector<std::vector<int>>& out);

}  // namespace shellmaps
