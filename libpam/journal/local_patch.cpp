// libpam/journal — O(touched) records of local topology changes.
#include "journal/local_patch.h"

#include <algorithm>

namespace pam {

std::size_t KernelRecords::bytes() const {
  return vertices.capacity() * sizeof(Vertex) + halfedges.capacity() * sizeof(Halfedge) +
         edges.capacity() * sizeof(Edge) + faces.capacity() * sizeof(Face);
}

void ElementSet::add_star(const PolyMesh& m, VH v) {
  vertices.push_back(v.idx());
  for (HH h : m.voh_range(v)) {
    const HH o = m.opposite_halfedge_handle(h);
    halfedges.push_back(h.idx());
    halfedges.push_back(o.idx());
    // The half-edges just outside the star whose next/prev point into it
    // (the others, next(o) and prev(h), are outgoing/incoming at v too).
    halfedges.push_back(m.next_halfedge_handle(h).idx());
    halfedges.push_back(m.prev_halfedge_handle(o).idx());
    if (FH f = m.face_handle(h); f.is_valid()) faces.push_back(f.idx());
    edges.push_back(m.edge_handle(h).idx());
    vertices.push_back(m.to_vertex_handle(h).idx());
  }
}

void ElementSet::normalize() {
  for (auto* v : {&vertices, &halfedges, &edges, &faces}) {
    std::sort(v->begin(), v->end());
    v->erase(std::unique(v->begin(), v->end()), v->end());
  }
}

KernelRecords capture(const Mesh& mesh, const ElementSet& set) {
  const PolyMesh& m = mesh.poly();
  KernelRecords r;
  r.n_vertices = m.n_vertices();
  r.n_edges = m.n_edges();
  r.n_faces = m.n_faces();
  const EdgeKind* k = mesh.kinds();
  for (int v : set.vertices)
    if (std::size_t(v) < r.n_vertices)
      r.vertices.push_back({v, m.point(VH(v)), m.halfedge_handle(VH(v)).idx()});
  for (int h : set.halfedges)
    if (std::size_t(h) < 2 * r.n_edges) {
      HH hh(h);
      r.halfedges.push_back({h, m.next_halfedge_handle(hh).idx(), m.prev_halfedge_handle(hh).idx(),
                             m.to_vertex_handle(hh).idx(), m.face_handle(hh).idx()});
    }
  for (int e : set.edges)
    if (std::size_t(e) < r.n_edges) r.edges.push_back({e, k[e]});
  for (int f : set.faces)
    if (std::size_t(f) < r.n_faces) r.faces.push_back({f, m.halfedge_handle(FH(f)).idx()});
  return r;
}

void restore(Mesh& mesh, const KernelRecords& r) {
  PolyMesh& m = mesh.poly();
  m.resize(r.n_vertices, r.n_edges, r.n_faces);
  EdgeKind* k = mesh.kinds_data();
  for (const auto& v : r.vertices) {
    m.set_point(VH(v.id), v.point);
    m.set_halfedge_handle(VH(v.id), HH(v.halfedge));
  }
  for (const auto& h : r.halfedges) {
    m.set_next_halfedge_handle(HH(h.id), HH(h.next));
    m.set_vertex_handle(HH(h.id), VH(h.to));
    m.set_face_handle(HH(h.id), FH(h.face));
  }
  // set_next also sets the next's prev; write the recorded prevs last.
  for (const auto& h : r.halfedges) m.set_prev_halfedge_handle(HH(h.id), HH(h.prev));
  for (const auto& e : r.edges) k[e.id] = e.kind;
  for (const auto& f : r.faces) m.set_halfedge_handle(FH(f.id), HH(f.halfedge));
  mesh.topology_changed();
}

LocalEdit::LocalEdit(Mesh& mesh, std::span<const VH> vertices) : mesh_(mesh) {
  // Each star once: a pole can be named by every face of its fan.
  std::vector<int> ids;
  ids.reserve(vertices.size());
  for (VH v : vertices) ids.push_back(v.idx());
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  for (int v : ids) set_.add_star(mesh.poly(), VH(v));
  starred_.insert(ids.begin(), ids.end());
  set_.normalize();
  before_ = capture(mesh, set_);
}

std::unique_ptr<Step> LocalEdit::finish(std::string name) {
  const PolyMesh& m = mesh_.poly();
  ElementSet after = set_;
  after.vertices.insert(after.vertices.end(), added_.vertices.begin(), added_.vertices.end());
  after.halfedges.insert(after.halfedges.end(), added_.halfedges.begin(), added_.halfedges.end());
  after.edges.insert(after.edges.end(), added_.edges.begin(), added_.edges.end());
  after.faces.insert(after.faces.end(), added_.faces.begin(), added_.faces.end());
  for (std::size_t v = before_.n_vertices; v < m.n_vertices(); ++v) after.vertices.push_back(int(v));
  for (std::size_t e = before_.n_edges; e < m.n_edges(); ++e) {
    after.edges.push_back(int(e));
    after.halfedges.push_back(int(2 * e));
    after.halfedges.push_back(int(2 * e + 1));
  }
  for (std::size_t f = before_.n_faces; f < m.n_faces(); ++f) after.faces.push_back(int(f));
  // Created ids are larger than every saved one, so nothing repeats.
  mesh_.topology_changed();
  return std::make_unique<LocalPatchStep>(std::move(name), std::move(before_), capture(mesh_, after));
}

void LocalEdit::touch(VH v) {
  if (!starred_.insert(v.idx()).second) return;  // a high-valence pole is touched often
  ElementSet star;
  star.add_star(mesh_.poly(), v);
  ElementSet fresh;
  const std::vector<int>* base[4] = {&set_.vertices, &set_.halfedges, &set_.edges, &set_.faces};
  std::vector<int>* extra_lists[4] = {&added_.vertices, &added_.halfedges, &added_.edges, &added_.faces};
  const std::vector<int>* want[4] = {&star.vertices, &star.halfedges, &star.edges, &star.faces};
  std::vector<int>* out[4] = {&fresh.vertices, &fresh.halfedges, &fresh.edges, &fresh.faces};
  for (int kind = 0; kind < 4; ++kind)
    for (int id : *want[kind]) {
      // set_ is sorted (from the constructor); later additions are hashed.
      if (std::binary_search(base[kind]->begin(), base[kind]->end(), id)) continue;
      if (!have_[kind].insert(id).second) continue;
      extra_lists[kind]->push_back(id);
      out[kind]->push_back(id);
    }
  KernelRecords more = capture(mesh_, fresh);
  before_.vertices.insert(before_.vertices.end(), more.vertices.begin(), more.vertices.end());
  before_.halfedges.insert(before_.halfedges.end(), more.halfedges.begin(), more.halfedges.end());
  before_.edges.insert(before_.edges.end(), more.edges.begin(), more.edges.end());
  before_.faces.insert(before_.faces.end(), more.faces.begin(), more.faces.end());
}

void LocalEdit::rollback() { restore(mesh_, before_); }

}  // namespace pam
