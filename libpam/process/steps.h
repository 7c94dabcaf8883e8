// libpam/process — the whole-mesh methods of §5 as journaled, transactional
// edits: each works on a copy and, when it succeeds, puts the result in place
// as one journal step (a snapshot for subdivision and simplification, a move
// of every vertex for refit), so a failure leaves mesh and journal as they
// were. The caller checks that the mesh is a closed, valid PAM.
#pragma once

#include "journal/journal.h"
#include "mesh/mesh.h"
#include "mesh/triangle_mesh.h"
#include "process/refit.h"
#include "process/simplify.h"

#include <cstdint>
#include <functional>

namespace pam {

// The most levels polar_subdivide_step accepts (each multiplies the faces by
// about 4).
inline constexpr std::uint32_t kMaxPolarLevels = 6;
// The levels a call that names none takes.
inline constexpr std::uint32_t kDefaultPolarLevels = 1;

// std::invalid_argument unless 1 <= levels <= kMaxPolarLevels. O(1).
void check_polar_levels(std::uint32_t levels);

// `levels` (1..kMaxPolarLevels) levels of polar subdivision (§5). Throws
// std::invalid_argument for levels out of range, CancelledError when
// `progress` (called with a growing fraction at least every 20 ms of work;
// may be empty) returns false — the PAM and journal are then unchanged.
// Cost O(result).
void polar_subdivide_step(Mesh& pam, Journal* journal, std::uint32_t levels,
                          const std::function<bool(double)>& progress = {});

// simplify() as one step instead of one per contraction. Cost as simplify.
SimplifyResult simplify_step(Mesh& pam, Journal* journal, const SimplifyOptions& options);

// std::invalid_argument naming the first refit option out of range
// (iterations or fit_rounds above 10000, step outside (0, 1]).
void check_refit_options(const RefitOptions& options);

// refit() to `source` (closed; the caller checks it) as one move step.
void refit_step(Mesh& pam, Journal* journal, const TriangleMesh& source,
                const RefitOptions& options);

}  // namespace pam
