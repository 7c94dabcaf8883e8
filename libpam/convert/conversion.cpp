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
                                 const FieldChoice& c, ProgressTicker* ticker) {
  HarmonicFieldOptions solve;
  solve.ticker = ticker;
  switch (c.kind) {
    case FieldKind::Automatic: {
      const FieldConstraints constraints = automatic_constraints(find_protrusions(t, topo, c.automatic, ticker));
      if (ticker) ticker->set(0.3);
      return harmonic_field(t, constraints, solve);
    }
    case FieldKind::Harmonic: return harmonic_field(t, c.constraints, solve);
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
  // The field stage: analysis 0-0.1, constraints to 0.3, the solve to 1.
  ProgressTicker ticker;
  if (o.progress) ticker = ProgressTicker([&](double f) { return o.progress(ConvertStage::Field, f); });
  ticker.report(0);
  const auto t0 = std::chrono::steady_clock::now();
  const TriangleTopology topo = analyse_triangles(t, &ticker);
  ticker.set(0.1);
  const Eigen::VectorXd f = conversion_field(t, topo, field, &ticker);
  Conversion c;
  c.field_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ticker.report(1);
  c.result = convert_to_pam(t, topo, f, o);
  return c;
}

}  // namespace pam
