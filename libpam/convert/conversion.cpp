// libpam/convert — one conversion from start to end (conversion.h).
#include "convert/conversion.h"

#include "convert/outward_orientation.h"
#include "convert/triangle_diagnosis.h"
#include "convert/unused_vertices.h"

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

namespace {

// `choice` with its vertex ids and per-vertex values taken from the
// caller's mesh to the compacted one.
FieldChoice remap_choice(const FieldChoice& c, const CompactedTriangles& k, std::vector<double>& values) {
  if (k.dropped == 0) return c;
  FieldChoice r = c;
  const std::size_t n = k.mesh_vertex.size();
  auto map = [&](std::uint32_t v) {
    if (v >= n)
      invalid("constraint vertex " + std::to_string(v) + " is out of range (" + std::to_string(n) + " vertices)");
    if (k.mesh_vertex[v] < 0)
      invalid("constraint vertex " + std::to_string(v) + " is used by no face (unused vertices are dropped)");
    return std::uint32_t(k.mesh_vertex[v]);
  };
  for (auto& [v, value] : r.constraints.vertices) v = map(v);
  for (auto& [loop, value] : r.constraints.loops)
    for (std::uint32_t& v : loop) v = map(v);
  if (c.kind == FieldKind::Given) {
    if (c.values.size() != n)
      invalid("the given field has " + std::to_string(c.values.size()) + " values for " + std::to_string(n) +
              " vertices");
    values.resize(k.input_vertex.size());
    for (std::size_t i = 0; i < values.size(); ++i) values[i] = c.values[k.input_vertex[i]];
    r.values = values;
  }
  return r;
}

}  // namespace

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
  // The input as the conversion takes it: vertices no face uses dropped,
  // then checked (every problem at once), then each part facing outward.
  CompactedTriangles compact = drop_unused_vertices(t);
  TriangleTopology topo;
  try {
    topo = analyse_triangles(compact.mesh, &ticker);
  } catch (const ConvertError& e) {
    // The message again from the caller's mesh, so its ids are the caller's
    // and the unused vertices are listed with the rest.
    if (compact.dropped == 0 || e.kind == ConvertErrorKind::Cancelled) throw;
    throw ConvertError(e.kind, diagnose_triangles(t).message() + " (the conversion drops unused vertices)", e.rule);
  }
  Conversion c;
  if (o.strict_orientation) {
    const std::vector<double> volume = part_signed_volumes(compact.mesh, topo);
    for (std::size_t p = 0; p < volume.size(); ++p)
      if (volume[p] < 0)
        throw ConvertError(ConvertErrorKind::InvalidMesh,
                           "connected part " + std::to_string(p) + " faces inward (signed volume " +
                               std::to_string(volume[p]) +
                               "); flip its faces, or allow the conversion to (strict orientation is on)",
                           Rule::NonManifoldEdge);
  }
  const std::vector<std::uint32_t> flipped = orient_outward(compact.mesh, topo);
  ticker.set(0.1);
  std::vector<double> values;
  const FieldChoice choice = remap_choice(field, compact, values);
  const Eigen::VectorXd f = conversion_field(compact.mesh, topo, choice, &ticker);
  c.field_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ticker.report(1);
  c.result = convert_to_pam(compact.mesh, topo, f, o);
  c.result.report.flipped_parts = std::uint32_t(flipped.size());
  c.result.report.dropped_vertices = compact.dropped;
  c.input = std::move(compact.mesh);
  c.input_vertex = std::move(compact.input_vertex);
  return c;
}

}  // namespace pam
