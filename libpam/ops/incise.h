// libpam/ops — opening a PAM (§3.1, Figure 5c): an incision along n
// consecutive rib edges of one rib loop opens a boundary loop of 2n rib
// edges; the result is an open PAM until a feature or a cap closes it.
#pragma once

#include "journal/journal.h"
#include "mesh/mesh.h"

#include <vector>

namespace pam {

struct InciseResult {
  HH boundary;                   // one boundary half-edge of the new loop (side kept)
  HH other_boundary;             // a closed cut's second loop (side copied), else invalid
  std::vector<VH> new_vertices;  // the copies of the path's interior (or, closed, all) vertices
};

// Split the rib path v_0 - v_1 - ... - v_n (vertex ids, consecutive vertices
// joined by rib edges of one rib loop, n >= 1, no vertex repeated). When
// v_n = v_0 (n >= 3) the path is closed: the whole loop is cut, every vertex
// is copied, and two boundary loops of n rib edges remain (the model falls
// in two pieces when the loop separates it).
// The faces of the path's half-edges (on the left of the walked direction,
// seen from outside) keep the path's vertices; the faces on its right get
// new copies of v_1..v_{n-1} at the same positions and n new rib edges. Preconditions: a labelled closed PAM around the path.
// Changes: appends n-1 vertices and n edges; one LocalPatchStep.
// Cost: O(n + stars of the path). Errors: std::invalid_argument naming the
// bad vertex or edge (not adjacent, not a rib, repeated, path on a boundary);
// the mesh is then unchanged.
InciseResult incise(Mesh& mesh, Journal* journal, const std::vector<VH>& path);

// The boundary loop through boundary half-edge b, from b in next order.
// O(loop).
std::vector<HH> boundary_loop(const PolyMesh& m, HH b);

// Every boundary loop as its half-edges in order (next after next), each
// loop starting at its smallest half-edge id. O(n).
std::vector<std::vector<HH>> boundary_loops(const Mesh& mesh);

}  // namespace pam
