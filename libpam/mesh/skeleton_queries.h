// libpam/mesh — queries on the line skeleton (§3, §3.1): neighbouring rib
// loops, the branch on one side of a loop, spine chains, nearest loop.
#pragma once

#include "mesh/mesh.h"

#include <cstdint>
#include <vector>

namespace pam {

// Rib-loop nodes joined to rib loop `loop` by an arc (poles excluded),
// ascending, without repeats. O(arcs). Throws std::out_of_range for a bad id.
std::vector<std::uint32_t> adjacent_loops(const Mesh& mesh, std::uint32_t loop);

// The branch on the side of a rib loop: the skeleton nodes reached from the
// region of face(rib) without passing the loop of `rib`, and the faces and
// vertices that belong to them (the loop itself is not part of the branch).
// On a skeleton with a cycle through the loop, the branch is everything
// else. O(V + F) (a query, not an edit). Throws std::invalid_argument if
// `rib` is not a rib half-edge with a face.
struct Branch {
  std::vector<std::uint32_t> nodes, faces, vertices;  // ascending ids
};
Branch branch_on_side(const Mesh& mesh, HH rib);

// The vertices of a chain of spine edges from v to rib loop `loop`, v first
// and a loop vertex last, following the skeleton's shortest path. Empty when
// v already lies on the loop. O(path · valence + nodes + arcs).
// Throws std::out_of_range (bad ids) or std::domain_error (no path: the loop
// is in another component).
std::vector<VH> spine_chain(const Mesh& mesh, VH v, std::uint32_t loop);

// The rib loop whose barycentre is nearest p (ties: smallest id). O(V).
// Throws std::domain_error when the mesh has no rib loop.
std::uint32_t nearest_loop(const Mesh& mesh, const OpenMesh::Vec3d& p);

}  // namespace pam
