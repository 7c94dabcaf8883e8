// libpam/sculpt — detach / copy, rotate, reposition, paste (§6).
//
// The edit keeps the detached state's ids (hole, branch base, branch
// vertices) unchanged: every placement runs inside a nested journal group
// that a new placement (or a rotation of a placed branch) cancels first, so
// placements always start from the detached state.
#include "sculpt/branch_edit.h"

#include "mesh/errors.h"
#include "mesh/normals.h"
#include "ops/cap.h"
#include "ops/incise.h"
#include "ops/refine_coregion.h"
#include "ops/stitch.h"
#include "journal/local_patch.h"
#include "sculpt/branch_geometry.h"
#include "sculpt/branch_side.h"
#include "sculpt/pick.h"
#include "sculpt/rib_walk.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <unordered_set>

namespace pam {
namespace {

using Vec = OpenMesh::Vec3d;

Eigen::Vector3d E(const Vec& v) { return {v[0], v[1], v[2]}; }
Vec O(const Eigen::Vector3d& v) { return Vec(v[0], v[1], v[2]); }

// Base centre and first skeletal direction of a branch whose base is the
// boundary loop through `base` (the centroid of the next loop in).
void base_frame(const Mesh& mesh, HH base, Vec& centre, Vec& axis) {
  const PolyMesh& m = mesh.poly();
  const std::vector<HH> loop = boundary_loop(m, base);
  centre = walk_centroid(mesh, loop);
  std::unordered_set<int> on_loop;
  for (HH h : loop) on_loop.insert(m.from_vertex_handle(h).idx());
  Vec next(0, 0, 0);
  int n = 0;
  for (HH h : loop)
    for (HH o : m.voh_range(m.from_vertex_handle(h)))
      if (mesh.kind(o) == EdgeKind::Spine && !on_loop.count(m.to_vertex_handle(o).idx()))
        next += m.point(m.to_vertex_handle(o)), ++n;
  axis = n > 0 ? Vec(next / double(n) - centre) : Vec(0, 0, 1);
  if (axis.norm() > 0) axis.normalize();
}

std::vector<std::uint32_t> component_vertices(const Mesh& mesh, FH face) {
  const PolyMesh& m = mesh.poly();
  std::vector<FH> stack{face};
  std::unordered_set<int> faces{face.idx()}, verts;
  std::vector<std::uint32_t> out;
  while (!stack.empty()) {
    const FH f = stack.back();
    stack.pop_back();
    for (HH h : m.fh_range(f)) {
      if (verts.insert(m.to_vertex_handle(h).idx()).second) out.push_back(std::uint32_t(m.to_vertex_handle(h).idx()));
      const FH g = m.opposite_face_handle(h);
      if (g.is_valid() && faces.insert(g.idx()).second) stack.push_back(g);
    }
  }
  return out;
}

// A copy of `faces` of `mesh` as a new open PAM (positions, labels).
Mesh extract(const Mesh& mesh, const std::vector<FH>& faces) {
  const PolyMesh& m = mesh.poly();
  Mesh out;
  PolyMesh& o = out.poly();
  std::unordered_map<int, VH> map;
  std::vector<VH> corners;
  for (FH f : faces) {
    corners.clear();
    for (VH v : m.fv_range(f)) {
      auto it = map.find(v.idx());
      if (it == map.end()) it = map.emplace(v.idx(), o.add_vertex(m.point(v))).first;
      corners.push_back(it->second);
    }
    if (!o.add_face(corners).is_valid()) throw std::logic_error("copy branch: add_face failed");
  }
  std::vector<int> back(o.n_vertices());
  for (auto [from, to] : map) back[std::size_t(to.idx())] = from;
  for (EH e : o.edges()) {
    const HH h = o.halfedge_handle(e, 0);
    const HH g = m.find_halfedge(VH(back[std::size_t(o.from_vertex_handle(h).idx())]),
                                 VH(back[std::size_t(o.to_vertex_handle(h).idx())]));
    out.kinds_data()[e.idx()] = mesh.kind(g);
  }
  out.topology_changed();
  return out;
}

// Append `feature` to `mesh` as a new component (reflected across `mirror`
// with its faces reversed, when given). One LocalPatchStep. Returns the
// first new vertex id (feature vertex i is first + i).
std::uint32_t append_component(Mesh& mesh, Journal& journal, const Mesh& feature,
                               const std::optional<MirrorPlane>& mirror) {
  PolyMesh& m = mesh.poly();
  const PolyMesh& f = feature.poly();
  LocalEdit edit(mesh, std::span<const VH>());
  const std::uint32_t first = std::uint32_t(m.n_vertices());
  try {
    for (VH v : f.vertices()) m.add_vertex(mirror ? reflect_point(*mirror, f.point(v)) : f.point(v));
    // Breadth-first from face 0 so every face joins the patch along an edge.
    std::vector<FH> order{FH(0)};
    std::vector<std::uint8_t> seen(f.n_faces(), 0);
    seen[0] = 1;
    for (std::size_t i = 0; i < order.size(); ++i)
      for (HH h : f.fh_range(order[i])) {
        const FH g = f.opposite_face_handle(h);
        if (g.is_valid() && !seen[std::size_t(g.idx())]) seen[std::size_t(g.idx())] = 1, order.push_back(g);
      }
    std::vector<VH> corners;
    for (FH fc : order) {
      corners.clear();
      for (VH v : f.fv_range(fc)) corners.push_back(VH(int(first) + v.idx()));
      if (mirror) std::reverse(corners.begin(), corners.end());
      if (!m.add_face(corners).is_valid()) throw std::logic_error("append_component: add_face failed");
    }
    for (EH e : f.edges()) {
      const HH h = f.halfedge_handle(e, 0);
      const HH g = m.find_halfedge(VH(int(first) + f.from_vertex_handle(h).idx()),
                                   VH(int(first) + f.to_vertex_handle(h).idx()));
      mesh.kinds_data()[m.edge_handle(g).idx()] = feature.kind(e);
    }
    mesh.topology_changed();
  } catch (...) {
    edit.rollback();
    throw;
  }
  journal.record(edit.finish("add clone"));
  return first;
}

HH remap(HH h, const Renumbering& ren) {
  for (auto [from, to] : ren.edges)
    if (from == h.idx() >> 1) return HH(2 * to + (h.idx() & 1));
  return h;
}

}  // namespace

BranchEdit BranchEdit::detach(Mesh& mesh, Journal& journal, VH pin, const std::optional<Vec>& side) {
  const PolyMesh& m = mesh.poly();
  const HH rib = branch_side(mesh, pin, side);  // face(rib) is on the branch
  std::vector<HH> walk = rib_loop_walk(mesh, pin);
  // Walk the loop with the body on the left, so the body keeps the ids.
  const bool branch_left = [&] {
    for (HH h : walk)
      if (h == rib) return true;
    return false;
  }();
  std::vector<VH> path;
  path.push_back(pin);
  if (branch_left)
    for (std::size_t i = walk.size(); i-- > 0;) path.push_back(m.from_vertex_handle(walk[i]));
  else
    for (HH h : walk) path.push_back(m.to_vertex_handle(h));
  if (path.back() != pin) path.push_back(pin);
  // Make sure the loop separates the model before anything changes.
  (void)branch_faces(mesh, rib, walk);
  BranchEdit e;
  e.kind_ = Kind::Detached;
  e.depth_ = journal.group_depth();
  journal.begin_group("detach and paste branch");
  e.group_open_ = true;
  try {
    const InciseResult cut = incise(mesh, &journal, path);
    e.hole_ = cut.boundary;
    e.base_ = cut.other_boundary;
    if (!e.base_.is_valid()) throw std::logic_error("detach: the cut left one loop");
    e.vertices_ = component_vertices(mesh, m.opposite_face_handle(e.base_));
    for (std::uint32_t v : e.vertices_) e.at_detach_.push_back(m.point(VH(int(v))));
    base_frame(mesh, e.base_, e.centre_, e.axis_);
    e.current_vertices_ = e.vertices_;
  } catch (...) {
    journal.cancel_group(mesh);
    throw;
  }
  return e;
}

BranchEdit BranchEdit::copy(const Mesh& mesh, VH pin, const std::optional<Vec>& side) {
  const HH rib = branch_side(mesh, pin, side);
  const std::vector<HH> walk = rib_loop_walk(mesh, pin);
  const std::vector<FH> faces = branch_faces(mesh, rib, walk);
  BranchEdit e;
  e.kind_ = Kind::Copy;
  e.feature_ = extract(mesh, faces);
  const auto loops = boundary_loops(e.feature_);
  if (loops.size() != 1) throw std::logic_error("copy: the branch copy has " + std::to_string(loops.size()) + " boundaries");
  e.base_ = loops[0][0];
  base_frame(e.feature_, e.base_, e.centre_, e.axis_);
  return e;
}

void BranchEdit::rotate(Mesh& mesh, Journal& journal, double angle) {
  if (finished_) throw std::invalid_argument("the branch edit is finished");
  if (!std::isfinite(angle)) throw NonFiniteError("the rotation angle is not finite");
  spin_ = angle;
  if (placed_) {
    place(mesh, journal, placed_target_, placed_mirror_);
    return;
  }
  if (kind_ == Kind::Copy) return;  // applied when the copy is placed
  const Eigen::AngleAxisd r(angle, E(axis_));
  journal.record_move(mesh, "rotate branch", vertices_);
  for (std::size_t i = 0; i < vertices_.size(); ++i)
    mesh.set_point(VH(int(vertices_[i])), O(E(centre_) + r * (E(at_detach_[i]) - E(centre_))));
}

void BranchEdit::move_to(Mesh& mesh, Journal& journal, VH target, const std::optional<MirrorPlane>& mirror) {
  if (finished_) throw std::invalid_argument("the branch edit is finished");
  const PolyMesh& m = mesh.poly();
  if (!target.is_valid() || std::size_t(target.idx()) >= m.n_vertices())
    throw OutOfRangeError("target vertex " + std::to_string(target.idx()) + " out of range (" +
                          std::to_string(m.n_vertices()) + " vertices)");
  if (mirror && kind_ != Kind::Copy)
    throw std::invalid_argument("mirror mode places clones of a copy; a detached branch has one place");
  place(mesh, journal, target, mirror ? std::optional<MirrorPlane>(checked_plane(*mirror)) : std::nullopt);
}

void BranchEdit::place(Mesh& mesh, Journal& journal, VH target, const std::optional<MirrorPlane>& mirror) {
  PolyMesh& m = mesh.poly();
  if (placed_) {
    journal.cancel_group(mesh);  // back to the detached (or unplaced) state
    placed_ = false;
    current_vertices_ = kind_ == Kind::Detached ? vertices_ : std::vector<std::uint32_t>{};
  }
  if (kind_ == Kind::Detached) {
    // The target must be on the body, not on the branch itself.
    for (std::uint32_t v : vertices_)
      if (v == std::uint32_t(target.idx()))
        throw std::invalid_argument("target vertex " + std::to_string(target.idx()) + " lies on the branch itself");
  }
  if (is_pole(mesh, target))
    throw std::invalid_argument("target vertex " + std::to_string(target.idx()) + " is a pole");
  // Check the target's loop before changing anything.
  const std::vector<HH> walk0 = rib_loop_walk(mesh, target);
  const std::size_t base_edges = kind_ == Kind::Copy ? boundary_loop(feature_.poly(), base_).size()
                                                     : boundary_loop(m, base_).size();
  const std::size_t need = (base_edges + 1) / 2;
  if (walk0.size() < need + 3)
    throw std::invalid_argument("the rib loop at vertex " + std::to_string(target.idx()) + " has " +
                                std::to_string(walk0.size()) + " edges; a branch with " + std::to_string(base_edges) +
                                " base edges needs at least " + std::to_string(need + 3));
  // Paths and normals are chosen on the mesh as it is (a twin on the same
  // loop would meet the first placement's junction otherwise).
  const std::vector<VH> path = rib_path_around(mesh, walk0, 0, need);
  const Vec normal0 = vertex_normal(mesh, target);
  VH twin;
  std::vector<VH> twin_path;
  Vec twin_normal;
  if (mirror) {
    const auto t = nearest_vertex(mesh, reflect_point(*mirror, m.point(target)));
    if (t && *t != std::uint32_t(target.idx()) && (m.point(VH(int(*t))) - m.point(target)).norm() > 1e-9) {
      twin = VH(int(*t));
      const std::vector<HH> tw = rib_loop_walk(mesh, twin);
      if (tw.size() < need + 3) throw std::invalid_argument("the mirrored target's rib loop is too short for the branch");
      twin_path = rib_path_around(mesh, tw, 0, need);
      twin_normal = vertex_normal(mesh, twin);
      for (VH a : twin_path)
        if (std::find(path.begin(), path.end(), a) != path.end()) twin = VH();
    }
  }
  const bool outer_new = !group_open_;
  if (outer_new) {
    depth_ = journal.group_depth();
    journal.begin_group(kind_ == Kind::Copy ? "clone branch" : "detach and paste branch");
    group_open_ = true;
  }
  journal.begin_group("place branch");
  try {
    auto place_one = [&](VH at, const std::vector<VH>& at_path, const Vec& normal,
                         const std::optional<MirrorPlane>& reflect) {
      // The branch in the mesh: the detached piece, or a new clone.
      std::vector<std::uint32_t> verts;
      std::vector<Vec> rest;
      HH base;
      Vec centre = centre_, axis = axis_;
      double spin = spin_;
      if (kind_ == Kind::Copy) {
        const std::uint32_t first = append_component(mesh, journal, feature_, reflect);
        for (std::uint32_t i = 0; i < feature_.n_vertices(); ++i) {
          verts.push_back(first + i);
          rest.push_back(m.point(VH(int(first + i))));
        }
        const PolyMesh& f = feature_.poly();
        const HH g = m.find_halfedge(VH(int(first) + f.from_vertex_handle(base_).idx()),
                                     VH(int(first) + f.to_vertex_handle(base_).idx()));
        base = m.is_boundary(g) ? g : m.opposite_halfedge_handle(g);
        if (reflect) {
          centre = reflect_point(*reflect, centre);
          axis = reflect_vector(*reflect, axis);
          spin = -spin;
        }
      } else {
        verts = vertices_;
        rest = at_detach_;
        base = base_;
      }
      // Odd base: one more rib on the branch side, so the counts can match.
      if (boundary_loop(m, base).size() % 2 == 1) {
        const RefineCoregionResult rr = refine_coregion(mesh, &journal, m.opposite_face_handle(base), 0.5);
        for (VH v : rr.new_vertices) {
          verts.push_back(std::uint32_t(v.idx()));
          rest.push_back(m.point(v));
        }
      }
      const std::size_t count = boundary_loop(m, base).size() / 2;
      if (at_path.size() - 1 != count)
        throw std::invalid_argument("the rib loop at vertex " + std::to_string(at.idx()) +
                                    " is too short for the branch's base");
      const InciseResult cut = incise(mesh, &journal, at_path);
      open_incision(mesh, journal, cut.boundary, at_path);
      const Vec c_t = walk_centroid(mesh, boundary_loop(m, cut.boundary));
      // Rigid motion: axis onto the normal, then the spin about it.
      const Eigen::Quaterniond align = Eigen::Quaterniond::FromTwoVectors(E(axis), E(normal));
      const Eigen::Matrix3d R = Eigen::AngleAxisd(spin, E(normal).normalized()).toRotationMatrix() * align.toRotationMatrix();
      journal.record_move(mesh, "move branch", verts);
      for (std::size_t i = 0; i < verts.size(); ++i)
        mesh.set_point(VH(int(verts[i])), O(E(c_t) + R * (E(rest[i]) - E(centre))));
      const Renumbering ren =
          stitch_boundaries(mesh, &journal, cut.boundary, base, best_stitch_rotation(mesh, cut.boundary, base));
      return ren;
    };
    const Renumbering ren = place_one(target, path, normal0, std::nullopt);
    placed_hole_ = kind_ == Kind::Detached ? remap(hole_, ren) : HH();
    if (twin.is_valid()) place_one(twin, twin_path, twin_normal, mirror);
  } catch (...) {
    journal.cancel_group(mesh);
    if (outer_new) {
      journal.cancel_group(mesh);
      group_open_ = false;
    }
    throw;
  }
  placed_ = true;
  placed_target_ = target;
  placed_mirror_ = mirror;
  current_vertices_.clear();
}

PasteResult BranchEdit::paste(Mesh& mesh, Journal& journal) {
  if (finished_) throw std::invalid_argument("the branch edit is finished");
  PolyMesh& m = mesh.poly();
  PasteResult r;
  r.first_vertex = std::uint32_t(m.n_vertices());
  if (kind_ == Kind::Copy) {
    if (!placed_) throw std::invalid_argument("place the copy (move_to) before pasting it");
    journal.end_group();  // the placement
    journal.end_group();  // the clone
    group_open_ = placed_ = false;
    r.at_new_place = true;
    return r;
  }
  if (placed_) {
    journal.end_group();
    const VH pole = cap_boundary(mesh, &journal, placed_hole_);
    r.poles.push_back(std::uint32_t(pole.idx()));
    r.at_new_place = true;
  } else {
    stitch_boundaries(mesh, &journal, hole_, base_, best_stitch_rotation(mesh, hole_, base_));
  }
  journal.end_group();
  r.vertex_count = std::uint32_t(m.n_vertices()) - std::min<std::uint32_t>(r.first_vertex, std::uint32_t(m.n_vertices()));
  group_open_ = placed_ = false;
  finished_ = true;
  current_vertices_.clear();
  return r;
}

void BranchEdit::cancel(Mesh& mesh, Journal& journal) {
  if (placed_) journal.cancel_group(mesh);
  if (group_open_) journal.cancel_group(mesh);
  placed_ = group_open_ = false;
  if (kind_ == Kind::Detached) finished_ = true;
  current_vertices_.clear();
}

}  // namespace pam
