// libpam/sculpt — "a branch ... forms part of the model on one side of a
// user indicated point" (§6): which side of the pin's rib loop a tool acts
// on, and the branch's faces there.
#pragma once

#include "mesh/mesh.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace pam {

// A rib half-edge at `pin` whose face lies on the branch side. With `side`
// (a point on the branch, e.g. where a swipe crossed it) the side is the
// one whose faces at the pin lie towards it; without, the smaller side of
// the pin's rib loop (found by growing both sides in step, so the cost is
// O(smaller side)). Throws std::invalid_argument (pin out of range or a
// pole, no side point at a junction) or std::domain_error (the loop does not
// separate the model, so neither side is a branch).
HH branch_side(const Mesh& mesh, VH pin, const std::optional<OpenMesh::Vec3d>& side);

// The faces reachable from face(rib) without crossing the rib loop of the
// walk `loop` (its half-edges' edges), in breadth-first order from the
// loop. Throws std::domain_error if the walk reaches the other side of the
// loop. O(branch).
std::vector<FH> branch_faces(const Mesh& mesh, HH rib, const std::vector<HH>& loop);

}  // namespace pam
