// libpam/mesh — rib/spine labelling (§3): propagate from the constraints that
// quads (opposite edges alike, adjacent edges different) and triangles (one
// rib opposite the pole; the edge shared with a quad is a rib) impose, then
// from a seed edge where the mesh alone is ambiguous (Figure 4a, 4c).
#pragma once

#include "mesh/mesh.h"
#include "mesh/violation.h"

#include <cstdint>
#include <string>

namespace pam {

struct LabelOptions {
  std::int64_t seed_a = -1;  // seed edge by end vertices; -1 = none
  std::int64_t seed_b = -1;
  EdgeKind seed_kind = EdgeKind::Rib;
};

struct LabelResult {
  enum class Status { Ok, NotPam, Ambiguous, BadSeed } status = Status::Ok;
  Violation violation;  // for NotPam
  std::string message;  // for Ambiguous / BadSeed
};

// Label every edge of a closed manifold tri/quad mesh. On Ok the labels are
// set; on failure the mesh's labels are unspecified (callers label a fresh
// mesh). Does not run validate. Cost O(E α(E)).
LabelResult label(Mesh& mesh, const LabelOptions& options = {});

}  // namespace pam
