// libpam/process — the quad mesh of §5, Figure 10 (quad_export.h).
#include "process/quad_export.h"

#include "process/catmull_clark.h"
#include "process/pole_quadrangulation.h"

#include <stdexcept>
#include <string>

namespace pam {

void check_quad_options(const QuadOptions& o) {
  if (o.catmull_clark_levels > kMaxQuadLevels)
    throw std::invalid_argument("catmull_clark_levels must be between 0 and " +
                                std::to_string(kMaxQuadLevels) + ", got " +
                                std::to_string(o.catmull_clark_levels));
  if (o.limit_positions && o.catmull_clark_levels < 1)
    throw std::invalid_argument("limit_positions needs catmull_clark_levels >= 1");
}

PolygonArrays quad_mesh(const Mesh& pam, const QuadOptions& o) {
  check_quad_options(o);
  PolygonArrays out = quadrangulate_poles(pam);
  if (o.catmull_clark_levels >= 1) {
    CatmullClarkResult r = catmull_clark(out, int(o.catmull_clark_levels));
    out = std::move(r.mesh);
    if (o.limit_positions) out.positions = std::move(r.limit);
  }
  return out;
}

}  // namespace pam
