// libpam/convert — the edge graph of a triangle mesh (compressed adjacency
// with edge lengths) and Dijkstra's shortest paths on it: the geodesic
// distance estimate behind the automatic constraints (§4, §8).
#pragma once

#include "convert/triangle_topology.h"

#include <cstdint>
#include <vector>

namespace pam {

struct EdgeGraph {
  std::vector<std::uint32_t> begin;   // vertex v's neighbours: target[begin[v] .. begin[v + 1])
  std::vector<std::uint32_t> target;  // neighbour vertex
  std::vector<double> length;         // edge length
};

// The edge graph of `mesh` (edges as in `topology`). Changes nothing. Cost
// O(n + e). No errors (the topology must be of this mesh).
EdgeGraph edge_graph(const TriangleMesh& mesh, const TriangleTopology& topology);

// Shortest path lengths from `source` along the edges into `d` (resized to
// the vertex count; +infinity where unreachable). Precondition: source is a
// vertex of the graph. Cost O(e log n).
void dijkstra(const EdgeGraph& graph, std::uint32_t source, std::vector<double>& d);

}  // namespace pam
