// libpam/process — simplification (§5, Figure 9 bottom): remove regions and
// co-regions by contraction (§3.1), cheapest first, where the cost of a
// region is its longest spine and that of a co-region its longest rib, until
// a face budget or a number of removals is reached. Each contraction keeps a
// valid PAM (it refuses otherwise and is skipped), and polar regions are
// never contracted, so no branch of the skeleton vanishes.
#pragma once

#include "journal/journal.h"
#include "mesh/mesh.h"

#include <cstdint>

namespace pam {

struct SimplifyOptions {
  std::uint32_t target_faces = 0;     // stop at or below this many faces (0: no face target)
  std::uint32_t max_removals = ~0u;   // stop after this many contractions
  bool regions = true;                // contract annular regions
  bool coregions = true;              // contract co-regions
};

struct SimplifyResult {
  std::uint32_t regions_removed = 0, coregions_removed = 0, refused = 0;
};

// Simplify in place; each contraction is one journal step (group them with
// the journal's groups for one undo). Rounds: costs are computed from the
// derived structure, and the cheapest candidates that share no vertex star
// are contracted together. Cost O(rounds * n log n); rounds grow like the
// logarithm of the reduction.
SimplifyResult simplify(Mesh& pam, Journal* journal, const SimplifyOptions& options);

}  // namespace pam
