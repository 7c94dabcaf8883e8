// libpam/sculpt — swept tubes (§6 "Initial shape creation", "Branch creation
// or extension": polar regions at the ends, annular regions elsewhere).
//
// Faces are added straight to the OpenMesh kernel and labelled as they are
// made: a tube is a PAM by construction (every loop vertex has two ribs and
// two spines, every pole only spines), so no labelling pass is needed.
#include "sculpt/sweep_tube.h"

#include "journal/local_patch.h"
#include "mesh/errors.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace pam {
namespace {

using Vec = OpenMesh::Vec3d;

bool finite(const Vec& p) { return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]); }

}  // namespace

double polyline_length(std::span<const Vec> p) {
  double len = 0;
  for (std::size_t i = 1; i < p.size(); ++i) len += (p[i] - p[i - 1]).norm();
  return len;
}

std::vector<Vec> resample_polyline(std::span<const Vec> p, std::span<const double> values,
                                   double spacing, std::vector<double>* out_values) {
  if (p.size() < 2) throw std::invalid_argument("a curve needs at least 2 points");
  if (!values.empty() && values.size() != p.size())
    throw std::invalid_argument("a curve has " + std::to_string(p.size()) + " points but " +
                                std::to_string(values.size()) + " values");
  if (!(spacing > 0) || !std::isfinite(spacing))
    throw std::invalid_argument("the loop spacing must be positive, got " + std::to_string(spacing));
  const double len = polyline_length(p);
  if (!(len > 0)) throw std::invalid_argument("the curve has zero length");
  if (len / spacing > 1e6) throw std::invalid_argument("the loop spacing is too small for the curve");
  const std::size_t steps = std::max<std::size_t>(1, std::size_t(std::llround(len / spacing)));
  const double step = len / double(steps);
  std::vector<Vec> out{p[0]};
  if (out_values) out_values->assign(1, values.empty() ? 0.0 : values[0]);
  std::size_t seg = 1;
  double seg_start = 0;  // arc length at p[seg - 1]
  for (std::size_t k = 1; k < steps; ++k) {
    const double s = double(k) * step;
    while (seg + 1 < p.size() && seg_start + (p[seg] - p[seg - 1]).norm() < s) {
      seg_start += (p[seg] - p[seg - 1]).norm();
      ++seg;
    }
    const double l = (p[seg] - p[seg - 1]).norm();
    const double a = l > 0 ? std::clamp((s - seg_start) / l, 0.0, 1.0) : 0.0;
    out.push_back((1 - a) * p[seg - 1] + a * p[seg]);
    if (out_values && !values.empty()) out_values->push_back((1 - a) * values[seg - 1] + a * values[seg]);
    else if (out_values) out_values->push_back(0.0);
  }
  out.push_back(p.back());
  if (out_values) out_values->push_back(values.empty() ? 0.0 : values.back());
  return out;
}

void smooth_polyline(std::vector<Vec>& p, int rounds) {
  std::vector<Vec> q(p.size());
  for (int r = 0; r < rounds && p.size() > 2; ++r) {
    q = p;
    for (std::size_t i = 1; i + 1 < p.size(); ++i) q[i] = 0.5 * p[i] + 0.25 * (p[i - 1] + p[i + 1]);
    p.swap(q);
  }
}

TubeLoops sweep_circles(std::span<const Vec> c, std::span<const double> r, std::uint32_t spines,
                        Vec first_axis) {
  if (spines < 3) throw std::invalid_argument("a loop needs at least 3 spines, got " + std::to_string(spines));
  if (c.size() != r.size() || c.empty())
    throw std::invalid_argument("a sweep needs one radius per centre");
  TubeLoops t;
  const std::size_t n = c.size();
  auto tangent = [&](std::size_t i) {
    const Vec a = c[i == 0 ? 0 : i - 1], b = c[i + 1 < n ? i + 1 : n - 1];
    const Vec d = b - a;
    return d.norm() > 0 ? Vec(d / d.norm()) : Vec(0, 0, 1);
  };
  Vec tan = tangent(0);
  Vec u = first_axis - OpenMesh::dot(first_axis, tan) * tan;
  if (!(u.norm() > 1e-9)) {
    // Any direction perpendicular to the tangent.
    const Vec e = std::abs(tan[0]) < 0.9 ? Vec(1, 0, 0) : Vec(0, 1, 0);
    u = OpenMesh::cross(tan, e);
  }
  u.normalize();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec ti = tangent(i);
    // Parallel transport: project the previous axis on the new plane.
    u -= OpenMesh::dot(u, ti) * ti;
    if (u.norm() < 1e-12) u = OpenMesh::cross(ti, std::abs(ti[0]) < 0.9 ? Vec(1, 0, 0) : Vec(0, 1, 0));
    u.normalize();
    const Vec b = OpenMesh::cross(ti, u);
    std::vector<Vec> loop(spines);
    for (std::uint32_t k = 0; k < spines; ++k) {
      const double a = 2 * M_PI * double(k) / double(spines);
      loop[k] = c[i] + r[i] * (std::cos(a) * u + std::sin(a) * b);
    }
    t.loops.push_back(std::move(loop));
  }
  return t;
}

std::uint32_t append_tube(Mesh& mesh, Journal* journal, const TubeLoops& t) {
  if (t.loops.empty()) throw std::invalid_argument("a tube needs at least one loop");
  const std::size_t k = t.loops[0].size();
  if (k < 3) throw std::invalid_argument("a tube's loops need at least 3 vertices");
  for (const auto& l : t.loops) {
    if (l.size() != k) throw std::invalid_argument("a tube's loops differ in size");
    for (const Vec& p : l)
      if (!finite(p)) throw NonFiniteError("a tube vertex is not finite");
  }
  if ((t.start_pole && !finite(*t.start_pole)) || (t.end_pole && !finite(*t.end_pole)))
    throw NonFiniteError("a tube pole is not finite");
  if (!t.start_pole && !t.end_pole && t.loops.size() < 2)
    throw std::invalid_argument("an open tube without poles needs two loops");
  PolyMesh& m = mesh.poly();
  LocalEdit edit(mesh, std::span<const VH>());
  const std::uint32_t first = std::uint32_t(m.n_vertices());
  try {
    const std::size_t L = t.loops.size();
    for (const auto& l : t.loops)
      for (const Vec& p : l) m.add_vertex(p);
    VH sp, ep;
    if (t.start_pole) sp = m.add_vertex(*t.start_pole);
    if (t.end_pole) ep = m.add_vertex(*t.end_pole);
    auto V = [&](std::size_t loop, std::size_t i) { return VH(int(first + loop * k + i % k)); };
    const std::size_t first_edge = m.n_edges();
    auto label_new = [&](FH f, int loop_a) {
      // Edges within one loop are ribs, the rest spines (§3).
      for (HH h : m.fh_range(f)) {
        const EH e = m.edge_handle(h);
        if (std::size_t(e.idx()) < first_edge) continue;
        const int a = m.from_vertex_handle(h).idx(), b = m.to_vertex_handle(h).idx();
        const bool pole = (sp.is_valid() && (a == sp.idx() || b == sp.idx())) ||
                          (ep.is_valid() && (a == ep.idx() || b == ep.idx()));
        const bool same = !pole && (a - int(first)) / int(k) == (b - int(first)) / int(k);
        mesh.kinds_data()[e.idx()] = same ? EdgeKind::Rib : EdgeKind::Spine;
      }
      (void)loop_a;
    };
    // Make sure the kind property has room for the edges added so far.
    std::vector<VH> face(4);
    for (std::size_t i = 0; i + 1 < L; ++i)
      for (std::size_t j = 0; j < k; ++j) {
        face = {V(i, j), V(i, j + 1), V(i + 1, j + 1), V(i + 1, j)};
        const FH f = m.add_face(face);
        if (!f.is_valid()) throw std::logic_error("append_tube: add_face failed");
        label_new(f, int(i));
      }
    if (sp.is_valid())
      for (std::size_t j = 0; j < k; ++j) {
        const FH f = m.add_face(std::vector<VH>{sp, V(0, j + 1), V(0, j)});
        if (!f.is_valid()) throw std::logic_error("append_tube: add_face failed");
        label_new(f, 0);
      }
    if (ep.is_valid())
      for (std::size_t j = 0; j < k; ++j) {
        const FH f = m.add_face(std::vector<VH>{ep, V(L - 1, j), V(L - 1, j + 1)});
        if (!f.is_valid()) throw std::logic_error("append_tube: add_face failed");
        label_new(f, int(L - 1));
      }
    mesh.topology_changed();
  } catch (...) {
    edit.rollback();
    throw;
  }
  auto step = edit.finish("append tube");
  if (journal) journal->record(std::move(step));
  return first;
}

HH tube_boundary(const Mesh& mesh, std::uint32_t first, std::uint32_t spines, std::uint32_t loop) {
  const PolyMesh& m = mesh.poly();
  const VH a(int(first + loop * spines)), b(int(first + loop * spines + 1));
  HH h = m.find_halfedge(a, b);
  if (h.is_valid() && !m.is_boundary(h)) h = m.opposite_halfedge_handle(h);
  return h.is_valid() && m.is_boundary(h) ? h : HH();
}

}  // namespace pam
