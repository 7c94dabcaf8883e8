// libpam/ops — feature removal (§3.1).
//
// The loop is cut with a closed incision walked against `rib`, so the side
// that is kept keeps its vertex ids and the removed side, now a separate
// piece, holds the copies; that piece is deleted whole (nothing else refers
// to it), and the kept boundary is capped. The three steps run on a scratch
// journal and land as one.
#include "ops/remove_feature.h"

#include "journal/local_patch.h"
#include "ops/cap.h"
#include "ops/incise.h"
#include "ops/refine_region.h"
#include "ops/split_component.h"
#include "ops/stitch.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <cstdint>
#include <unordered_set>
#include <vector>

namespace pam {
namespace {

// A copy of `mesh` without the flagged elements (a whole connected piece:
// nothing else refers to them), ids compacted in order; `ren` receives every
// id that changed. O(V + E + F).
Mesh without_component(const Mesh& mesh, const std::vector<std::uint8_t>& vertex_in,
                       const std::vector<std::uint8_t>& edge_in, const std::vector<std::uint8_t>& face_in,
                       Renumbering& ren) {
  const PolyMesh& m = mesh.poly();
  std::vector<int> vmap(m.n_vertices(), -1), emap(m.n_edges(), -1);
  Mesh out;
  PolyMesh& o = out.poly();
  o.reserve(m.n_vertices(), m.n_edges(), m.n_faces());
  for (std::size_t v = 0; v < m.n_vertices(); ++v)
    if (!vertex_in[v]) {
      vmap[v] = o.add_vertex(m.point(VH(int(v)))).idx();
      if (vmap[v] != int(v)) ren.vertices.emplace_back(int(v), vmap[v]);
    }
  // Edges in their old order with their labels, then faces (their
  // half-edge cycles rebuilt), then the vertices' out-half-edges.
  for (std::size_t e = 0; e < m.n_edges(); ++e) {
    if (edge_in[e]) continue;
    const HH h = m.halfedge_handle(EH(int(e)), 0);
    const HH n = o.new_edge(VH(vmap[std::size_t(m.from_vertex_handle(h).idx())]),
                            VH(vmap[std::size_t(m.to_vertex_handle(h).idx())]));
    emap[e] = o.edge_handle(n).idx();
    out.kinds_data()[emap[e]] = mesh.kind(EH(int(e)));
    if (emap[e] != int(e)) ren.edges.emplace_back(int(e), emap[e]);
  }
  auto mapped = [&](HH h) { return HH(2 * emap[std::size_t(h.idx() >> 1)] + (h.idx() & 1)); };
  for (std::size_t f = 0; f < m.n_faces(); ++f) {
    if (face_in[f]) continue;
    const FH nf = o.new_face();
    if (nf.idx() != int(f)) ren.faces.emplace_back(int(f), nf.idx());
    o.set_halfedge_handle(nf, mapped(m.halfedge_handle(FH(int(f)))));
  }
  std::vector<int> fmap(m.n_faces(), -1);
  for (std::size_t f = 0, k = 0; f < m.n_faces(); ++f)
    if (!face_in[f]) fmap[f] = int(k++);
  for (std::size_t e = 0; e < m.n_edges(); ++e) {
    if (edge_in[e]) continue;
    for (int s = 0; s < 2; ++s) {
      const HH h = m.halfedge_handle(EH(int(e)), s), n = mapped(h);
      o.set_next_halfedge_handle(n, mapped(m.next_halfedge_handle(h)));
      const FH f = m.face_handle(h);
      o.set_face_handle(n, f.is_valid() ? FH(fmap[std::size_t(f.idx())]) : FH());
    }
  }
  for (std::size_t v = 0; v < m.n_vertices(); ++v)
    if (!vertex_in[v]) o.set_halfedge_handle(VH(vmap[v]), mapped(m.halfedge_handle(VH(int(v)))));
  out.topology_changed();
  return out;
}

}  // namespace

RemoveFeatureResult remove_feature(Mesh& mesh, Journal* journal, HH rib) {
  PolyMesh& m = mesh.poly();
  if (!rib.is_valid() || std::size_t(rib.idx()) >= m.n_halfedges() || mesh.kind(rib) != EdgeKind::Rib ||
      m.is_boundary(rib) || m.is_boundary(m.opposite_halfedge_handle(rib)))
    throw std::invalid_argument("remove_feature: half-edge " + std::to_string(rib.idx()) +
                                " is not an interior rib half-edge");
  // The loop through rib, in rib's direction; at a junction (a vertex with
  // more than two ribs) the cut follows the ring of rib's region instead,
  // and the hole it leaves is zipped shut along its two arcs.
  bool junction = false;
  std::vector<VH> loop{m.from_vertex_handle(rib)};
  HH h = rib;
  for (std::size_t guard = 0; guard <= m.n_vertices(); ++guard) {
    const VH v = m.to_vertex_handle(h);
    int ribs = 0;
    HH next;
    for (HH o : m.voh_range(v))
      if (mesh.kind(o) == EdgeKind::Rib) {
        ++ribs;
        if (o != m.opposite_halfedge_handle(h)) next = o;
      }
    if (ribs != 2) {
      junction = true;
      break;
    }
    loop.push_back(v);
    if (v == loop.front()) break;
    h = next;
  }
  if (junction) {
    // The side of the region of face(rib) along the junction loop.
    const RegionWalk w = walk_region(mesh, m.face_handle(rib));
    if (w.faces.empty() || w.polar)
      throw std::domain_error("remove_feature: the region beside the junction is not a ring of quads");
    loop.assign(1, m.from_vertex_handle(rib));
    HH c = rib;
    for (std::size_t k = 0; k < w.faces.size(); ++k) {
      loop.push_back(m.to_vertex_handle(c));
      c = m.next_halfedge_handle(m.opposite_halfedge_handle(m.next_halfedge_handle(c)));
    }
    if (loop.back() != loop.front())
      throw std::domain_error("remove_feature: the ring beside the junction does not close");
  }
  if (loop.size() < 4 || loop.back() != loop.front())
    throw std::domain_error("remove_feature: the rib loop is not closed");
  std::reverse(loop.begin(), loop.end());  // walked against rib: its faces are the kept side
  const FH removed_face = m.face_handle(rib), kept_face = m.opposite_face_handle(rib);
  Journal scratch;
  scratch.set_budget(SIZE_MAX);
  RemoveFeatureResult result;
  try {
    const InciseResult cut = incise(mesh, &scratch, loop);
    // The removed piece: faces reachable from removed_face without crossing
    // the new boundaries (flag vectors, not hash sets: a branch can be most
    // of the mesh).
    std::vector<std::uint8_t> face_in(m.n_faces(), 0), vertex_in(m.n_vertices(), 0), edge_in(m.n_edges(), 0);
    std::vector<int> faces{removed_face.idx()}, vertices, edges;
    face_in[std::size_t(removed_face.idx())] = 1;
    for (std::size_t i = 0; i < faces.size(); ++i)
      for (HH fh : m.fh_range(FH(faces[i]))) {
        const int v = m.to_vertex_handle(fh).idx(), e = m.edge_handle(fh).idx();
        if (!vertex_in[std::size_t(v)]) vertex_in[std::size_t(v)] = 1, vertices.push_back(v);
        if (!edge_in[std::size_t(e)]) edge_in[std::size_t(e)] = 1, edges.push_back(e);
        const FH g = m.opposite_face_handle(fh);
        if (g.is_valid() && !face_in[std::size_t(g.idx())]) face_in[std::size_t(g.idx())] = 1, faces.push_back(g.idx());
      }
    if (face_in[std::size_t(kept_face.idx())])
      throw std::domain_error("remove_feature: the rib loop does not separate the model, so no "
                              "side can be removed");
    // The piece must touch nothing else: on an open mesh a boundary can pinch
    // it to the rest at a vertex, and removing it would cut that vertex out
    // from under the rest. O(piece stars).
    for (int v : vertices)
      for (HH o : m.voh_range(VH(v)))
        if (!edge_in[std::size_t(m.edge_handle(o).idx())])
          throw std::domain_error("remove_feature: the side to remove shares vertex " + std::to_string(v) +
                                  " with the rest of the mesh, so it cannot be removed alone");
    if (4 * vertices.size() > m.n_vertices()) {
      // More than a quarter of the mesh goes: one pass over the whole mesh
      // (a compacting copy, kept as a snapshot step) is cheaper than moving
      // every survivor past the end into a freed slot and recording each.
      Mesh rest = without_component(mesh, vertex_in, edge_in, face_in, result.renumbering);
      scratch.replace(mesh, std::move(rest), "delete side");
    } else {
      std::vector<VH> piece_vertices;
      piece_vertices.reserve(vertices.size());
      for (int v : vertices) piece_vertices.emplace_back(v);
      LocalEdit edit(mesh, piece_vertices);
      try {
        result.renumbering = remove_unlinked(mesh, edit, vertices, edges, faces);
      } catch (...) {
        edit.rollback();
        throw;
      }
      scratch.record(edit.finish("delete side"));
    }
    result.removed_faces = faces.size();
    // The kept boundary half-edge may have moved in the deletion.
    HH keep = cut.boundary;
    for (auto [from, to] : result.renumbering.edges)
      if (from == keep.idx() >> 1) keep = HH(2 * to + (keep.idx() & 1));
    if (!junction) {
      result.pole = cap_boundary(mesh, &scratch, keep);
    } else {
      // Zip the hole: its two junction vertices (three ribs each) split it
      // into two arcs of equal length, which are identified.
      const std::vector<HH> hole = boundary_loop(m, keep);
      const std::size_t n = hole.size();
      std::vector<std::size_t> ends;
      for (std::size_t i = 0; i < n; ++i) {
        int ribs = 0;
        for (HH o : m.voh_range(m.from_vertex_handle(hole[i]))) ribs += mesh.kind(o) == EdgeKind::Rib;
        if (ribs > 2) ends.push_back(i);
      }
      if (ends.size() != 2 || 2 * (ends[1] - ends[0]) != n)
        throw std::domain_error("remove_feature: the hole left at the junction does not split into "
                                "two arcs of equal length between two junction vertices; refine the "
                                "co-regions of one side first");
      const std::size_t half = n / 2, s0 = ends[0];
      auto at = [&](std::size_t j) { return hole[(s0 + j) % n]; };
      std::vector<HH> kept, gone;
      std::vector<std::pair<VH, VH>> merges;
      for (std::size_t j = 0; j < half; ++j) {
        kept.push_back(at(j));
        gone.push_back(at(n - 1 - j));
        if (j > 0) merges.emplace_back(m.from_vertex_handle(at(n - j)), m.from_vertex_handle(at(j)));
      }
      zip_boundary(mesh, &scratch, kept, gone, merges, "remove feature");
      result.pole = VH();
    }
  } catch (...) {
    scratch.undo_all(mesh);
    throw;
  }
  if (journal) journal->absorb(std::move(scratch), "remove feature");
  return result;
}

}  // namespace pam
