// libpam/mesh — validation against Definition 1 and its §3 consequences.
#pragma once

#include "mesh/mesh.h"
#include "mesh/violation.h"

namespace pam {

struct ValidateOptions {
  bool check_positions = true;  // reject NaN / infinite coordinates
  // An open PAM (§3.1, after an incision or a cut): boundary loops made of
  // rib edges are accepted, and nothing else that is open.
  bool allow_rib_boundaries = false;
};

// Returns the first violated rule with element ids, or an empty Violation.
// Order: positions, face degree, closedness, vertex discs, labels present,
// quad rings (i), triangle fans (ii), quad/triangle ribs, pole and
// alternation rules. Cost O(n), no allocation beyond O(1) per element.
Violation validate(const Mesh& mesh, const ValidateOptions& options = {});

}  // namespace pam
