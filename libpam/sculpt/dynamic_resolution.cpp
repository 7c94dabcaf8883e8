// libpam/sculpt — dynamic resolution (§1, §6): contraction of too-short
// regions and co-regions, then rounds of refinement of too-long ones, over
// the §3.1 operations, all on a scratch journal that lands as one step.
//
// Ids: contraction renumbers (remove_unlinked moves the last element into
// each freed slot), so that phase keeps the area and its work list in the
// ids of the call ("original" ids) and maps them to and from the current
// ones through two small hash maps holding only the vertices that moved.
// Refinement only appends, so that phase works on current ids directly.
#include "sculpt/dynamic_resolution.h"

#include "mesh/errors.h"
#include "ops/contract_coregion.h"
#include "ops/contract_region.h"
#include "ops/refine_coregion.h"
#include "ops/refine_region.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <unordered_set>

namespace pam {
namespace {

using Vec = OpenMesh::Vec3d;

double edge_length(const PolyMesh& m, EH e) {
  const HH h = m.halfedge_handle(e, 0);
  return (m.point(m.to_vertex_handle(h)) - m.point(m.from_vertex_handle(h))).norm();
}

// A face beside e (the second side on an open PAM's boundary).
FH face_beside(const PolyMesh& m, EH e) {
  const FH f = m.face_handle(m.halfedge_handle(e, 0));
  return f.is_valid() ? f : m.face_handle(m.halfedge_handle(e, 1));
}

double longest_edge_at(const PolyMesh& m, const std::vector<VH>& vertices) {
  double longest = 0;
  for (VH v : vertices)
    for (EH e : m.ve_range(v)) longest = std::max(longest, edge_length(m, e));
  return longest;
}

// The distinct vertices of some faces. O(faces).
std::vector<VH> vertices_of(const PolyMesh& m, const std::vector<FH>& faces) {
  std::vector<VH> out;
  for (FH f : faces)
    for (VH v : m.fv_range(f)) out.push_back(v);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// What a contraction did to the vertex ids it was given: the ids removed and
// (id before, id after) for those moved. remove_unlinked frees ids in
// decreasing order, step i (from 1) filling the freed id with the then-last
// vertex old_n - i and recording the move unless the freed id is that last
// one; replaying its list that way gives each vertex's fate in O(removed).
struct VertexFate {
  std::vector<std::uint32_t> removed;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> moved;
};
VertexFate vertex_fate(std::size_t old_n, std::size_t new_n,
                       const std::vector<std::pair<int, int>>& moves) {
  if (new_n > old_n) throw std::logic_error("dynamic resolution: a contraction added vertices");
  std::unordered_map<std::uint32_t, std::uint32_t> holds;  // slot -> vertex (id before) now in it
  auto at = [&](std::uint32_t slot) {
    const auto it = holds.find(slot);
    return it == holds.end() ? slot : it->second;
  };
  VertexFate fate;
  std::size_t next = 0;
  for (std::size_t i = 1; i <= old_n - new_n; ++i) {
    const auto last = std::uint32_t(old_n - i);
    if (next < moves.size() && std::uint32_t(moves[next].first) == last) {
      const auto freed = std::uint32_t(moves[next].second);
      fate.removed.push_back(at(freed));
      holds[freed] = at(last);
      holds.erase(last);
      ++next;
    } else {
      fate.removed.push_back(at(last));
      holds.erase(last);
    }
  }
  if (next != moves.size())
    throw std::logic_error("dynamic resolution: unexpected vertex renumbering");
  for (auto [slot, vertex] : holds)
    if (slot != vertex) fate.moved.emplace_back(vertex, slot);
  return fate;
}

// The vertices joined to v by edges of kind k.
std::vector<VH> neighbours_by(const Mesh& mesh, VH v, EdgeKind k) {
  std::vector<VH> out;
  for (HH h : mesh.poly().voh_range(v))
    if (mesh.kind(h) == k) out.push_back(mesh.poly().to_vertex_handle(h));
  return out;
}

// The point continuing the line from `from` through `x` one edge of kind k
// beyond x: x's neighbour over such an edge most nearly straight ahead
// (skipping `skip`; a vertex made by the current operation stands for the
// far end of the edge it split, so a pole's continuation is the opposite
// spine's far end, not its new midpoint). Without one ahead, the reflection
// of `from` (no correction from that side).
Vec continuation(const Mesh& mesh, VH x, VH from, VH skip, EdgeKind k, int first_new) {
  const PolyMesh& m = mesh.poly();
  const Vec px = m.point(x), ahead = (px - m.point(from)).normalized();
  Vec best = 2 * px - m.point(from);
  double best_dot = 0.5;  // within 60 degrees of straight ahead
  for (VH y : neighbours_by(mesh, x, k)) {
    if (y == skip) continue;
    if (y.idx() >= first_new) {
      VH far;
      for (VH z : neighbours_by(mesh, y, k))
        if (z != x) far = z;
      if (!far.is_valid()) continue;
      y = far;
    }
    const Vec d = m.point(y) - px;
    const double len = d.norm();
    if (!(len > 0)) continue;
    const double c = OpenMesh::dot(d / len, ahead);
    if (c > best_dot) best_dot = c, best = m.point(y);
  }
  return best;
}

// The offset from the midpoint of chord (a, b) to the midpoint of the arc
// from a to b of the circle through p, a and b (perpendicular to the chord);
// zero when the three are (nearly) collinear. O(1).
Vec arc_offset(const Vec& p, const Vec& a, const Vec& b) {
  const Vec u = a - p, w = b - p, n = OpenMesh::cross(u, w);
  const double n2 = n.sqrnorm();
  if (!(n2 > 1e-12 * u.sqrnorm() * w.sqrnorm())) return Vec(0, 0, 0);
  const Vec centre = p + OpenMesh::cross(u.sqrnorm() * w - w.sqrnorm() * u, n) / (2 * n2);
  const Vec mid = 0.5 * (a + b), out = mid - centre;
  const double radius = (a - centre).norm(), len = out.norm();
  if (!(len > 0)) return Vec(0, 0, 0);
  return centre + out * (radius / len) - mid;
}

// Where a vertex new on an edge of kind k goes (see the header): the
// midpoint moved by the mean of the two arc offsets (the circle through the
// edge and the vertex continuing it on either side), at most a quarter of
// the edge. Exact on a circle whatever the spacing (a rib loop refined
// unevenly stays round), zero on a straight spine. Its current point when
// it does not have exactly two neighbours of kind k.
Vec smooth_point(const Mesh& mesh, VH v, EdgeKind k, int first_new) {
  const PolyMesh& m = mesh.poly();
  const std::vector<VH> ends = neighbours_by(mesh, v, k);
  if (ends.size() != 2) return m.point(v);
  const Vec a = m.point(ends[0]), b = m.point(ends[1]);
  const Vec p0 = continuation(mesh, ends[0], ends[1], v, k, first_new);
  const Vec p3 = continuation(mesh, ends[1], ends[0], v, k, first_new);
  const Vec mid = 0.5 * (a + b);
  Vec d = 0.5 * (arc_offset(p0, a, b) + arc_offset(p3, b, a));
  const double len = (b - a).norm(), dl = d.norm();
  if (dl > 0.25 * len) d *= 0.25 * len / dl;
  return std::isfinite(d[0] + d[1] + d[2]) ? mid + d : mid;
}

// Moves the vertices an operation just made to their smooth points, as one
// MoveStep. O(new vertices · valence²).
void place_new_vertices(Mesh& mesh, Journal& scratch, const std::vector<VH>& made, EdgeKind k) {
  if (made.empty()) return;
  int first_new = made.front().idx();
  for (VH v : made) first_new = std::min(first_new, v.idx());
  std::vector<Vec> at(made.size());
  for (std::size_t i = 0; i < made.size(); ++i) at[i] = smooth_point(mesh, made[i], k, first_new);
  std::vector<std::uint32_t> ids(made.size());
  for (std::size_t i = 0; i < made.size(); ++i) ids[i] = std::uint32_t(made[i].idx());
  scratch.record_move(mesh, "place resampled vertices", ids);
  for (std::size_t i = 0; i < made.size(); ++i) mesh.poly().set_point(made[i], at[i]);
  mesh.positions_changed();
}

// The contraction phase; `area` (ids of the call) grows by the merged
// vertices and loses the removed ones.
class Contraction {
 public:
  Contraction(Mesh& mesh, Journal& scratch, const ResolutionOptions& o, ResolutionReport& report)
      : mesh_(mesh), m_(mesh.poly()), scratch_(scratch), o_(o), report_(report) {}

  void run(std::unordered_set<std::uint32_t>& area) {
    area_ = &area;
    std::vector<std::uint32_t> work(area.begin(), area.end());
    std::sort(work.begin(), work.end());  // a deterministic order
    while (!work.empty()) {
      const std::uint32_t o = work.back();
      work.pop_back();
      if (removed_.count(o)) continue;
      const VH v(int(current(o)));
      for (HH h : m_.voh_range(v)) {
        const EH e = m_.edge_handle(h);
        if (!(edge_length(m_, e) < o_.min_length)) continue;
        const EdgeKind k = mesh_.kind(e);
        if (k == EdgeKind::Unlabelled) continue;
        const FH f = face_beside(m_, e);
        if (!f.is_valid()) continue;
        if (try_contract(f, k == EdgeKind::Spine, work)) {
          if (!removed_.count(o)) work.push_back(o);  // its other edges again
          break;                                      // v's star changed
        }
      }
    }
  }

  std::uint32_t current(std::uint32_t original) const {
    const auto it = current_.find(original);
    return it == current_.end() ? original : it->second;
  }
  void finish(ResolutionReport& report) const {
    report.removed_vertices.assign(removed_.begin(), removed_.end());
    std::sort(report.removed_vertices.begin(), report.removed_vertices.end());
    for (auto [original, now] : current_) report.moved_vertices.emplace_back(original, now);
    std::sort(report.moved_vertices.begin(), report.moved_vertices.end());
  }

 private:
  std::uint32_t original(std::uint32_t now) const {
    const auto it = original_.find(now);
    return it == original_.end() ? now : it->second;
  }

  // Contract the region (spine) or co-region (rib) of f if all its edges of
  // that kind are short and the operation accepts; true when it happened.
  bool try_contract(FH f, bool region, std::vector<std::uint32_t>& work) {
    std::unordered_set<int>& refused = region ? refused_regions_ : refused_coregions_;
    if (refused.count(f.idx())) return false;
    std::vector<FH> faces;
    bool all_short = true;
    if (region) {
      const RegionWalk w = walk_region(mesh_, f);
      faces = w.faces;
      for (HH r : w.ribs)
        all_short = all_short &&
                    edge_length(m_, m_.edge_handle(m_.next_halfedge_handle(r))) < o_.min_length;
    } else {
      const CoregionWalk w = walk_coregion(mesh_, f);
      faces = w.faces;
      for (HH r : w.ribs)
        all_short = all_short && edge_length(m_, m_.edge_handle(r)) < o_.min_length;
    }
    auto refuse = [&] {
      refused.insert(f.idx());
      for (FH g : faces) refused.insert(g.idx());
      return false;
    };
    if (faces.empty() || !all_short) return refuse();
    const std::vector<VH> touched = vertices_of(m_, faces);
    const double longest_before = longest_edge_at(m_, touched);
    const std::size_t old_n = m_.n_vertices();
    ContractResult result;
    try {
      result =
          region ? contract_region(mesh_, &scratch_, f) : contract_coregion(mesh_, &scratch_, f);
    } catch (const std::domain_error&) {
      return refuse();  // it would break the PAM; nothing changed
    }
    const VertexFate fate = vertex_fate(old_n, m_.n_vertices(), result.renumbering.vertices);
    std::unordered_map<std::uint32_t, std::uint32_t> moved(fate.moved.begin(), fate.moved.end());
    const std::unordered_set<std::uint32_t> gone(fate.removed.begin(), fate.removed.end());
    std::vector<VH> survivors;
    for (VH v : touched) {
      const auto id = std::uint32_t(v.idx());
      if (gone.count(id)) continue;
      const auto it = moved.find(id);
      survivors.push_back(VH(int(it == moved.end() ? id : it->second)));
    }
    // Merging may lengthen the neighbouring spines or ribs; a contraction
    // that would need refining again is not worth making.
    const double longest_after = longest_edge_at(m_, survivors);
    if (longest_after > o_.target_length && longest_after > longest_before) {
      scratch_.undo(mesh_);
      return refuse();
    }
    // Accepted: carry the ids of the call over to the new numbering.
    std::vector<std::uint32_t> removed_original;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> moved_original;
    for (std::uint32_t id : fate.removed) removed_original.push_back(original(id));
    for (auto [before, after] : fate.moved) moved_original.emplace_back(original(before), after);
    for (std::uint32_t id : fate.removed) original_.erase(id);
    for (auto [before, after] : fate.moved) original_.erase(before);
    for (std::uint32_t o : removed_original) {
      current_.erase(o);
      removed_.insert(o);
      area_->erase(o);
    }
    for (auto [o, now] : moved_original) {
      if (o == now) {
        current_.erase(o);
      } else {
        current_[o] = now;
        original_[now] = o;
      }
    }
    for (VH v : survivors) {
      const std::uint32_t o = original(std::uint32_t(v.idx()));
      area_->insert(o);
      work.push_back(o);
    }
    ++(region ? report_.contracted_regions : report_.contracted_coregions);
    report_.renumbered = true;
    // Face ids changed: the memory of refusals no longer names the same faces.
    refused_regions_.clear();
    refused_coregions_.clear();
    return true;
  }

  Mesh& mesh_;
  PolyMesh& m_;
  Journal& scratch_;
  const ResolutionOptions& o_;
  ResolutionReport& report_;
  std::unordered_set<std::uint32_t>* area_ = nullptr;
  std::unordered_map<std::uint32_t, std::uint32_t> current_, original_;  // moved only
  std::unordered_set<std::uint32_t> removed_;
  std::unordered_set<int> refused_regions_, refused_coregions_;
};

// The refinement phase on current ids; returns false when an edge in the
// area is still too long.
bool refine(Mesh& mesh, Journal& scratch, const ResolutionOptions& o,
            std::unordered_set<std::uint32_t>& area, ResolutionReport& report) {
  PolyMesh& m = mesh.poly();
  std::vector<std::uint32_t> frontier(area.begin(), area.end());
  std::sort(frontier.begin(), frontier.end());
  bool left_long = false;
  std::vector<int> long_edges;
  auto collect = [&] {
    long_edges.clear();
    for (std::uint32_t v : frontier)
      for (EH e : m.ve_range(VH(int(v))))
        if (edge_length(m, e) > o.target_length) long_edges.push_back(e.idx());
    std::sort(long_edges.begin(), long_edges.end());
    long_edges.erase(std::unique(long_edges.begin(), long_edges.end()), long_edges.end());
  };
  while (!frontier.empty()) {
    collect();
    if (long_edges.empty()) return !left_long;
    if (report.rounds == o.max_rounds) return false;
    ++report.rounds;
    std::vector<std::uint32_t> next;
    for (int id : long_edges) {
      const EH e(id);
      if (!(edge_length(m, e) > o.target_length)) continue;  // split earlier this round
      const EdgeKind k = mesh.kind(e);
      const FH f = face_beside(m, e);
      if (k == EdgeKind::Unlabelled || !f.is_valid()) {
        left_long = true;
        continue;
      }
      std::vector<VH> made;
      try {
        if (k == EdgeKind::Spine) {
          made = refine_region(mesh, &scratch, f, 0.5).new_vertices;
          ++report.refined_regions;
        } else {
          made = refine_coregion(mesh, &scratch, f, 0.5).new_vertices;
          ++report.refined_coregions;
        }
      } catch (const std::domain_error&) {
        left_long = true;  // not a closed ring, fan or chain: left as it is
        continue;
      }
      place_new_vertices(mesh, scratch, made, k);
      // A new vertex joins the area when the edge it split had an end there.
      for (VH v : made)
        for (VH end : neighbours_by(mesh, v, k))
          if (area.count(std::uint32_t(end.idx()))) {
            area.insert(std::uint32_t(v.idx()));
            next.push_back(std::uint32_t(v.idx()));
            break;
          }
    }
    frontier = std::move(next);
  }
  return !left_long;
}

}  // namespace

void check_resolution_input(const Mesh& mesh, std::span<const std::uint32_t> area,
                            const ResolutionOptions& o) {
  auto check = [](double x, const char* name) {
    if (!std::isfinite(x) || x < 0)
      throw std::invalid_argument(std::string("dynamic resolution: ") + name +
                                  " must be finite and >= 0, got " + std::to_string(x));
  };
  check(o.target_length, "target_length");
  check(o.min_length, "min_length");
  if (o.target_length > 0 && o.min_length > 0 && !(o.min_length < o.target_length / 2))
    throw std::invalid_argument("dynamic resolution: min_length (" + std::to_string(o.min_length) +
                                ") must be below half of target_length (" +
                                std::to_string(o.target_length) +
                                "), or refinement and contraction would undo each other");
  for (std::uint32_t v : area)
    if (v >= mesh.n_vertices())
      throw OutOfRangeError("dynamic resolution: area vertex " + std::to_string(v) +
                            " out of range (" + std::to_string(mesh.n_vertices()) + " vertices)");
}

ResolutionReport resample_gesture_area(Mesh& mesh, Journal* journal,
                                       std::span<const std::uint32_t> area,
                                       const ResolutionOptions& options) {
  check_resolution_input(mesh, area, options);
  ResolutionReport report;
  report.first_new_vertex = std::uint32_t(mesh.n_vertices());
  if (options.target_length == 0 || area.empty()) return report;
  Journal scratch;
  scratch.set_budget(SIZE_MAX);  // every step must stay for the rollback
  std::unordered_set<std::uint32_t> members(area.begin(), area.end());
  try {
    if (options.min_length > 0) {
      Contraction c(mesh, scratch, options, report);
      c.run(members);
      std::unordered_set<std::uint32_t> now;
      for (std::uint32_t o : members) now.insert(c.current(o));
      members = std::move(now);
      c.finish(report);
    }
    report.first_new_vertex = std::uint32_t(mesh.n_vertices());
    report.converged = refine(mesh, scratch, options, members, report);
    report.new_vertices = std::uint32_t(mesh.n_vertices()) - report.first_new_vertex;
  } catch (...) {
    scratch.undo_all(mesh);
    throw;
  }
  if (journal) journal->absorb(std::move(scratch), "dynamic resolution");
  return report;
}

}  // namespace pam
