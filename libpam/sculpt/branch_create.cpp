// libpam/sculpt — branch creation and extension (§6).
//
// Creation: "We gather rib edges around v until their total length is
// approximately w, and cut them open, creating a boundary loop along the
// selected rib edges" — the incision's two sides are then pushed apart
// along their spines (at most 45 % of the way to the next loop, so no face
// folds) into an elliptic opening. The tube's first loop is made of the
// opening's own positions, so the stitch ("the two boundary loops are
// trivially stitched together") moves nothing. Extension removes the pole
// and grows the tube from its rib loop. Every step runs on a scratch
// journal and lands as one step, or is rolled back on failure.
#include "sculpt/branch_create.h"

#include "mesh/errors.h"
#include "mesh/normals.h"
#include "ops/cap.h"
#include "ops/incise.h"
#include "ops/stitch.h"
#include "sculpt/branch_geometry.h"
#include "sculpt/pick.h"
#include "sculpt/rib_walk.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace pam {
namespace {

using Vec = OpenMesh::Vec3d;

void check_curve(std::span<const Vec> curve) {
  if (curve.size() < 2) throw std::invalid_argument("a branch's curve needs at least 2 points");
  for (std::size_t i = 0; i < curve.size(); ++i)
    for (int a = 0; a < 3; ++a)
      if (!std::isfinite(curve[i][a])) throw NonFiniteError("curve point " + std::to_string(i) + " is not finite");
}

// The rib path for a branch `width` wide at v, checked on the mesh as it is.
std::vector<VH> branch_path(const Mesh& mesh, VH v, double width) {
  if (is_pole(mesh, v))
    throw std::invalid_argument("vertex " + std::to_string(v.idx()) + " is a pole; extend its branch instead");
  if (!(width > 0) || !std::isfinite(width))
    throw std::invalid_argument("the branch width must be positive, got " + std::to_string(width));
  const std::vector<HH> walk = rib_loop_walk(mesh, v);
  const double perimeter = walk_length(mesh, walk);
  if (width > 0.9 * perimeter || walk.size() < 5)
    throw std::invalid_argument("a branch " + std::to_string(width) + " wide is wider than the rib loop at vertex " +
                                std::to_string(v.idx()) + " allows (perimeter " + std::to_string(perimeter) +
                                ", " + std::to_string(walk.size()) + " edges)");
  return rib_path_around(mesh, walk, width, 0);
}

BranchResult create_one(Mesh& mesh, Journal& scratch, VH v, const std::vector<VH>& path, const Vec& normal,
                        std::span<const Vec> curve, const BranchOptions& o) {
  PolyMesh& m = mesh.poly();
  double path_len = 0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) path_len += (m.point(path[i + 1]) - m.point(path[i])).norm();
  const std::uint32_t first = std::uint32_t(m.n_vertices());

  const InciseResult cut = incise(mesh, &scratch, path);
  const std::vector<std::uint32_t> ids = open_incision(mesh, scratch, cut.boundary, path);
  const std::vector<HH> hole = boundary_loop(m, cut.boundary);
  const Vec centre = walk_centroid(mesh, hole);
  const std::vector<Vec> skeleton = aligned_curve(curve, centre, normal, o.normal_falloff);
  const GrownTube grown = grow_tube(mesh, scratch, cut.boundary, skeleton, 0.5 * path_len, o);
  BranchResult r;
  r.first_vertex = first;
  r.vertex_count = std::uint32_t(m.n_vertices()) - first;
  r.poles.push_back(grown.pole);
  r.moved_vertices = ids;
  for (std::size_t i = 1; i + 1 < path.size(); ++i) r.moved_vertices.push_back(std::uint32_t(path[i].idx()));
  r.vertex = std::uint32_t(v.idx());
  return r;
}

BranchResult extend_one(Mesh& mesh, Journal& scratch, VH pole, std::span<const Vec> curve, const BranchOptions& o) {
  PolyMesh& m = mesh.poly();
  if (!pole.is_valid() || std::size_t(pole.idx()) >= m.n_vertices())
    throw std::invalid_argument("vertex " + std::to_string(pole.idx()) + " is out of range");
  if (!is_pole(mesh, pole))
    throw std::invalid_argument("vertex " + std::to_string(pole.idx()) + " is not a pole; create a branch there instead");
  const Vec tip = m.point(pole);
  const std::uint32_t before = std::uint32_t(m.n_vertices());
  const UncapResult open = uncap_pole(mesh, &scratch, pole);
  const std::vector<HH> hole = boundary_loop(m, open.boundary);
  const Vec centre = walk_centroid(mesh, hole);
  double radius = 0;
  for (HH h : hole) radius += (m.point(m.from_vertex_handle(h)) - centre).norm();
  radius /= double(hole.size());
  Vec axis = tip - centre;
  if (!(axis.norm() > 1e-12 * (1 + radius))) axis = OpenMesh::Vec3d(0, 0, 0);
  const std::vector<Vec> skeleton = aligned_curve(curve, centre, axis, axis.norm() > 0 ? o.normal_falloff : 0.0);
  const GrownTube grown = grow_tube(mesh, scratch, open.boundary, skeleton, radius, o);
  BranchResult r;
  r.first_vertex = before - 1;  // the pole's slot was refilled by the last vertex
  r.vertex_count = std::uint32_t(m.n_vertices()) - r.first_vertex;
  r.poles.push_back(grown.pole);
  r.vertex = std::uint32_t(pole.idx());
  r.extended = true;
  for (auto [from, to] : open.renumbering.vertices) r.renumbered.emplace_back(std::uint32_t(from), std::uint32_t(to));
  return r;
}

template <class Body>
BranchResult transaction(Mesh& mesh, Journal* journal, const char* name, Body&& body) {
  Journal scratch;
  scratch.set_budget(SIZE_MAX);
  BranchResult r;
  try {
    r = body(scratch);
  } catch (...) {
    scratch.undo_all(mesh);
    throw;
  }
  if (journal) journal->absorb(std::move(scratch), name);
  return r;
}

}  // namespace

BranchResult create_branch(Mesh& mesh, Journal* journal, VH v, std::span<const Vec> curve, double width,
                           const BranchOptions& o) {
  check_curve(curve);
  const PolyMesh& m = mesh.poly();
  if (!v.is_valid() || std::size_t(v.idx()) >= m.n_vertices())
    throw OutOfRangeError("vertex " + std::to_string(v.idx()) + " out of range (" + std::to_string(m.n_vertices()) +
                          " vertices)");
  // Both paths are chosen on the mesh as it is, so a mirrored twin on the
  // same rib loop (the usual case: the plane through the body's axis) is
  // found before the first branch turns that loop into a junction.
  const std::vector<VH> path = branch_path(mesh, v, width);
  const Vec normal = vertex_normal(mesh, v);
  std::optional<MirrorPlane> plane;
  VH twin;
  std::vector<VH> twin_path;
  Vec twin_normal;
  if (o.mirror) {
    plane = checked_plane(*o.mirror);
    const auto t = nearest_vertex(mesh, reflect_point(*plane, m.point(v)));
    if (t && *t != std::uint32_t(v.idx())) {
      twin = VH(int(*t));
      twin_path = branch_path(mesh, twin, width);
      twin_normal = vertex_normal(mesh, twin);
      for (VH a : twin_path)
        if (std::find(path.begin(), path.end(), a) != path.end()) twin = VH();  // overlapping: one branch
    }
  }
  return transaction(mesh, journal, "create branch", [&](Journal& scratch) {
    BranchResult r = create_one(mesh, scratch, v, path, normal, curve, o);
    if (twin.is_valid()) {
      std::vector<Vec> mirrored(curve.begin(), curve.end());
      for (Vec& p : mirrored) p = reflect_point(*plane, p);
      const BranchResult r2 = create_one(mesh, scratch, twin, twin_path, twin_normal, mirrored, o);
      r.vertex_count = r2.first_vertex + r2.vertex_count - r.first_vertex;
      r.poles.insert(r.poles.end(), r2.poles.begin(), r2.poles.end());
      r.moved_vertices.insert(r.moved_vertices.end(), r2.moved_vertices.begin(), r2.moved_vertices.end());
      r.mirrored = true;
    }
    return r;
  });
}

BranchResult extend_branch(Mesh& mesh, Journal* journal, VH pole, std::span<const Vec> curve,
                           const BranchOptions& o) {
  check_curve(curve);
  const PolyMesh& m = mesh.poly();
  if (!pole.is_valid() || std::size_t(pole.idx()) >= m.n_vertices())
    throw OutOfRangeError("vertex " + std::to_string(pole.idx()) + " out of range (" +
                          std::to_string(m.n_vertices()) + " vertices)");
  std::optional<MirrorPlane> plane;
  Vec twin_point;
  if (o.mirror) {
    plane = checked_plane(*o.mirror);
    twin_point = reflect_point(*plane, m.point(pole));
  }
  return transaction(mesh, journal, "extend branch", [&](Journal& scratch) {
    BranchResult r = extend_one(mesh, scratch, pole, curve, o);
    if (plane) {
      const auto twin = nearest_pole(mesh, twin_point);
      const bool own = twin && std::find(r.poles.begin(), r.poles.end(), *twin) != r.poles.end();
      if (twin && !own && (m.point(VH(int(*twin))) - twin_point).norm() < (m.point(VH(int(*twin))) - m.point(VH(int(r.poles[0])))).norm()) {
        std::vector<Vec> mirrored(curve.begin(), curve.end());
        for (Vec& p : mirrored) p = reflect_point(*plane, p);
        const BranchResult r2 = extend_one(mesh, scratch, VH(int(*twin)), mirrored, o);
        // The second uncap moved the last vertex (one of the first
        // branch's) into the removed pole's slot.
        for (auto [from, to] : r2.renumbered) {
          for (std::uint32_t& p : r.poles)
            if (p == from) p = to;
          r.renumbered.emplace_back(from, to);
        }
        const std::uint32_t end = std::uint32_t(mesh.n_vertices());
        r.first_vertex = std::min(r.first_vertex, r2.first_vertex);
        r.vertex_count = end - r.first_vertex;
        r.poles.insert(r.poles.end(), r2.poles.begin(), r2.poles.end());
        r.mirrored = true;
      }
    }
    return r;
  });
}

BranchResult branch_from_stroke(Mesh& mesh, Journal* journal, const PickIndex& index, const Camera& camera,
                                std::span<const TouchSample> stroke, const BranchOptions& o) {
  check_samples(stroke, 2, "stroke");
  const auto vertex = pick_vertex(mesh, index, camera, stroke[0].x, stroke[0].y, o.pick_pixels);
  const auto pole = pick_pole(mesh, index, camera, stroke[0].x, stroke[0].y, o.pick_pixels);
  if (!vertex && !pole)
    throw std::invalid_argument("the stroke starts at (" + std::to_string(stroke[0].x) + ", " +
                                std::to_string(stroke[0].y) + "), not within " + std::to_string(o.pick_pixels) +
                                " pixels of a visible vertex of the model");
  const bool extend = pole && (!vertex || pole->pixels <= vertex->pixels);
  const VH v(int(extend ? pole->vertex : vertex->vertex));
  std::vector<Vec> curve;
  for (const TouchSample& s : stroke) curve.push_back(on_view_plane(camera, s.x, s.y, mesh.point(v)));
  if (extend) return extend_branch(mesh, journal, v, curve, o);
  double pixels = 0;
  for (std::size_t i = 1; i < stroke.size(); ++i)
    pixels += std::hypot(stroke[i].x - stroke[i - 1].x, stroke[i].y - stroke[i - 1].y);
  const double seconds = stroke.back().t - stroke.front().t;
  const double speed = seconds > 0 ? pixels / seconds : o.reference_speed;
  const double fraction =
      std::clamp(o.width_fraction * speed / std::max(o.reference_speed, 1e-9), o.min_fraction, o.max_fraction);
  const double perimeter = walk_length(mesh, rib_loop_walk(mesh, v));
  return create_branch(mesh, journal, v, curve, fraction * perimeter, o);
}

}  // namespace pam
