// The boundary loops of a mesh: a walk over the boundary-edge graph that closes a loop at
// every return to its current path.
#include "core/mesh/boundary_loops.h"

#include <cstddef>
#include <vector>

namespace shellmaps {

int count_boundary_loops(int n, const std::vector<std::array<int, 2>>& edges, const std::vector<int>& vertex_comp,
                         std::vector<int>& loops_per_comp) {
  if (edges.empty()) return 0;
  std::vector<int> start(static_cast<size_t>(n) + 1, 0);
  for (const auto& e : edges) {
    ++start[e[0] + 1];
    ++start[e[1] + 1];
  }
  for (int i = 0; i < n; ++i) start[i + 1] += start[i];
  std::vector<int> adj(static_cast<size_t>(start[n]));
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (int e = 0; e < static_cast<int>(edges.size()); ++e) {
    adj[fill[edges[e][0]]++] = e;
    adj[fill[edges[e][1]]++] = e;
  }
  std::vector<char> used(edges.size(), 0);
  std::vector<int> cursor(start.begin(), start.end() - 1);
  std::vector<int> on_stack(static_cast<size_t>(n), -1);
  std::vector<int> stack;
  int loops = 0;
  auto next_edge = [&](int v) {
    while (cursor[v] < start[v + 1] && used[adj[cursor[v]]]) ++cursor[v];
    return cursor[v] < start[v + 1] ? adj[cursor[v]] : -1;
  };
  auto close_loop = [&](int v) {
    ++loops;
    if (vertex_comp[v] >= 0) ++loops_per_comp[vertex_comp[v]];
  };
  auto walk_from = [&](int s) {
    stack.assign(1, s);
    on_stack[s] = 0;
    int cur = s;
    for (;;) {
      const int e = next_edge(cur);
      if (e < 0) {
        if (stack.size() > 1) close_loop(stack.front());  // open chain (dead end)
        for (int v : stack) on_stack[v] = -1;
        stack.clear();
        return;
      }
      used[e] = 1;
      const int w = edges[e][0] == cur ? edges[e][1] : edges[e][0];
      if (on_stack[w] >= 0) {
        close_loop(w);
        const auto keep = static_cast<size_t>(on_stack[w]) + 1;
        for (size_t i = keep; i < stack.size(); ++i) on_stack[stack[i]] = -1;
        stack.resize(keep);
      } else {
        on_stack[w] = static_cast<int>(stack.size());
        stack.push_back(w);
      }
      cur = w;
    }
  };
  // Open chains first, from their odd-degree ends, so that a chain is walked whole.
  for (int v = 0; v < n; ++v)
    if ((start[v + 1] - start[v]) % 2 == 1)
      while (next_edge(v) >= 0) walk_from(v);
  for (int e0 = 0; e0 < static_cast<int>(edges.size()); ++e0)
    if (!used[e0]) walk_from(edges[e0][0]);
  return loops;
}

}  // namespace shellmaps
