// libpam/convert — one conversion from start to end (conversion.h).
#include "convert/conversion.h"

#include <chrono>
#include <cmath>
#include <string>

namespace pam {

namespace {

[[noreturn]] void invalid(const std::string& message) {
  throw ConvertError(ConvertErrorKind::InvalidArgument, message);
}

}  // namespace

Eigen::VectorXd conversion_field(const TriangleMesh& t, const TriangleTopology& topo,
                                 const FieldChoice& c) {
  switch (c.kind) {
    case FieldKind::Automatic:
      return harmonic_field(t, automatic_constraints(find_protrusions(t, topo, c.automatic)));
    case FieldKind::Harmonic: return harmonic_field(t, c.constraints);
    case FieldKind::Coordinate: return coordinate_field(t, c.axis);
    case FieldKind::Given: {
      if (c.values.size() != std::size_t(t.positions.rows()))
        invalid("the given field has " + std::to_string(c.values.size()) + " values for " +
                std::to_string(t.positions.rows()) + " vertices");
      Eigen::VectorXd f(t.positions.rows());
      for (Eigen::Index v = 0; v < f.size(); ++v) f[v] = c.values[std::size_t(v)];
      return f;
    }
  }
  invalid("unknown field kind");
}

Conversion run_conversion(const TriangleMesh& t, const FieldChoice& field,
                          const ConvertOptions& o) {
  if (o.slices < 2 || o.slices > 100000) invalid("slices must be between 2 and 100000");
  if (!(std::isfinite(o.target_edge) && o.target_edge >= 0))
    invalid("target_edge must be finite and >= 0");
  if (!(std::isfinite(o.fit_tolerance) && o.fit_tolerance >= 0))
    invalid("fit_tolerance must be finite and >= 0");
  if (o.fit_rounds > 64) invalid("fit_rounds must be at most 64");
  const auto cancelled = [&](double fraction) {
    return o.progress && !o.progress(ConvertStage::Field, fraction);
  };
  if (cancelled(0)) throw ConvertError(ConvertErrorKind::Cancelled, "cancelled");
  const auto t0 = std::chrono::steady_clock::now();
  const TriangleTopology topo = analyse_triangles(t);
  const Eigen::VectorXd f = conversion_field(t, topo, field);
  Conversion c;
  c.field_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (cancelled(1)) throw ConvertError(ConvertErrorKind::Cancelled, "cancelled");
  c.result = convert_to_pam(t, topo, f, o);
  return c;
}

}  // namespace pam
