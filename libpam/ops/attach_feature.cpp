// libpam/ops — attaching a PAM feature to a boundary loop (§3.1).
//
// The feature's faces are added to the mesh with OpenMesh's add_face, loop
// vertices mapped onto the target loop and all others appended; faces go in
// breadth-first order from the loop so each one joins the growing patch
// along an edge and the patch stays a manifold. Labels are copied edge by
// edge. A LocalEdit around the target loop records everything.
#include "ops/attach_feature.h"

#include "journal/local_patch.h"
#include "mesh/validate.h"
#include "ops/contract_coregion.h"
#include "ops/incise.h"
#include "ops/refine_coregion.h"

#include <deque>
#include <stdexcept>
#include <string>

namespace pam {
namespace {

std::string s(long long v) { return std::to_string(v); }

// Grow (refine) or shrink (contract) the feature's loop by one edge through
// the co-region that reaches its boundary half-edge b.
void resize_loop_at(Mesh& feature, HH b, bool grow) {
  const PolyMesh& m = feature.poly();
  const FH f = m.opposite_face_handle(b);
  const CoregionWalk w = walk_coregion(feature, f);
  if (w.faces.empty() || !w.open_end)
    throw std::invalid_argument("attach_feature: the co-region at boundary edge " +
                                s(m.edge_handle(b).idx()) +
                                " does not run from a fan to the boundary; cannot " +
                                (grow ? "refine" : "contract") + " it");
  try {
    if (grow) refine_coregion(feature, nullptr, f, 0.5);
    else contract_coregion(feature, nullptr, f);
  } catch (const std::domain_error& e) {
    throw std::invalid_argument(std::string("attach_feature: cannot resize the feature's loop: ") + e.what());
  }
}

}  // namespace

AttachResult attach_feature(Mesh& mesh, Journal* journal, HH boundary, const Mesh& feature_in,
                            int rotation) {
  PolyMesh& m = mesh.poly();
  if (!boundary.is_valid() || std::size_t(boundary.idx()) >= m.n_halfedges() || !m.is_boundary(boundary))
    throw std::invalid_argument("attach_feature: half-edge " + s(boundary.idx()) +
                                " is not a boundary half-edge");
  for (HH h : boundary_loop(m, boundary))
    if (mesh.kind(h) != EdgeKind::Rib)
      throw std::invalid_argument("attach_feature: the target loop has spine edge " +
                                  s(m.edge_handle(h).idx()) + "; features attach to rib loops");
  if (Violation v = validate(feature_in, {.check_positions = true, .allow_rib_boundaries = true}))
    throw std::invalid_argument("attach_feature: the feature is not an open PAM: " + v.message);
  const auto feature_loops = boundary_loops(feature_in);
  if (feature_loops.size() != 1)
    throw std::invalid_argument("attach_feature: the feature has " + s(feature_loops.size()) +
                                " boundary loops; it must have exactly one");

  Mesh feature = feature_in;
  AttachResult result;
  // The target's refinements and the attachment run on a scratch journal:
  // on failure it rolls everything back; on success it lands as one step.
  Journal scratch;
  scratch.set_budget(SIZE_MAX);
  try {
    std::size_t k = boundary_loops(feature)[0].size(), n = boundary_loop(m, boundary).size();
    while (k != n) {
      if (k < n) {
        resize_loop_at(feature, boundary_loops(feature)[0][result.refinements % k], true);
        ++k;
      } else {
        // A larger feature is contracted (it averages, §3.1) rather than the
        // target refined.
        resize_loop_at(feature, boundary_loops(feature)[0][result.refinements % k], false);
        --k;
      }
      ++result.refinements;
    }
    const PolyMesh& fm = feature.poly();
    const std::vector<HH> floop = boundary_loops(feature)[0];
    const std::vector<HH> tloop = boundary_loop(m, boundary);
    const int nn = int(tloop.size());
    std::vector<VH> target_ring(nn);
    for (int j = 0; j < nn; ++j) target_ring[j] = m.from_vertex_handle(tloop[j]);

    LocalEdit edit(mesh, target_ring);
    try {
      std::vector<VH> map(fm.n_vertices());
      for (int i = 0; i < nn; ++i) {
        const int j = ((rotation - i) % nn + nn) % nn;
        map[fm.from_vertex_handle(floop[i]).idx()] = target_ring[j];
      }
      for (VH v : fm.vertices())
        if (!map[v.idx()].is_valid()) map[v.idx()] = m.add_vertex(fm.point(v));
      // Faces breadth-first from the loop.
      std::vector<std::uint8_t> added(fm.n_faces(), 0);
      std::deque<FH> queue;
      for (HH b : floop) {
        const FH f = fm.opposite_face_handle(b);
        if (!added[f.idx()]) {
          added[f.idx()] = 1;
          queue.push_back(f);
        }
      }
      std::vector<VH> corners;
      while (!queue.empty()) {
        const FH f = queue.front();
        queue.pop_front();
        corners.clear();
        for (VH v : fm.fv_range(f)) corners.push_back(map[v.idx()]);
        if (!m.add_face(corners).is_valid())
          throw std::invalid_argument("attach_feature: feature face " + s(f.idx()) +
                                      " could not be joined (the loops do not match up)");
        for (HH h : fm.fh_range(f)) {
          const FH g = fm.opposite_face_handle(h);
          if (g.is_valid() && !added[g.idx()]) {
            added[g.idx()] = 1;
            queue.push_back(g);
          }
        }
      }
      for (EH e : fm.edges()) {
        const HH h = fm.halfedge_handle(e, 0);
        const HH t = m.find_halfedge(map[fm.from_vertex_handle(h).idx()], map[fm.to_vertex_handle(h).idx()]);
        if (!t.is_valid()) throw std::logic_error("attach_feature: feature edge lost");
        mesh.kinds_data()[m.edge_handle(t).idx()] = feature.kind(e);
      }
      result.feature_vertices = map;
    } catch (...) {
      edit.rollback();
      throw;
    }
    scratch.record(edit.finish("attach feature"));
  } catch (...) {
    scratch.undo_all(mesh);
    throw;
  }
  if (journal) journal->absorb(std::move(scratch), "attach feature");
  return result;
}

}  // namespace pam
