// libpam/mesh — validation against Definition 1 and its §3 consequences.
#pragma once

#include "mesh/mesh.h"
#include "mesh/violation.h"

namespace pam {

struct ValidateOptions {
  bool check_positions = true;  // reject NaN / infinite coordinates
};

// Returns the first violated rule with element ids, or an empty Violation.
// Order: positions, face degree, closedness, vertex discs, labels present,
// quad rings (i), triangle fans (ii), quad/triangle ribs, pole and
// alternation rules. Cost O(n), no allocation beyond O(1) per element.
Violation validate(const Mesh& mesh, const ValidateOptions& options = {});

}  // namespace pam
