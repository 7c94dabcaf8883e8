// libpam/mesh — regions, co-regions, rib loops, poles and the line skeleton
// (§3), each a union-find pass over one element kind.
#include "mesh/structure.h"

#include "mesh/union_find.h"

#include <algorithm>

namespace pam {

Structure compute_structure(const Mesh& mesh) {
  const PolyMesh& m = mesh.poly();
  const std::size_t nv = m.n_vertices(), nf = m.n_faces();
  Structure st;

  // Regions: faces connected across spines; co-regions: across ribs.
  UnionFind regions(nf), coregions(nf);
  // Rib loops: vertices connected by rib edges (a junction's complex loop is
  // one connected set, Figure 4d).
  UnionFind loops(nv);
  std::vector<std::uint8_t> rib_degree(nv, 0);
  for (EH e : m.edges()) {
    HH h = m.halfedge_handle(e, 0);
    const std::uint32_t f0 = m.face_handle(h).idx(), f1 = m.opposite_face_handle(h).idx();
    if (mesh.kind(e) == EdgeKind::Spine) {
      regions.unite(f0, f1);
    } else {
      coregions.unite(f0, f1);
      const std::uint32_t a = m.from_vertex_handle(h).idx(), b = m.to_vertex_handle(h).idx();
      loops.unite(a, b);
      rib_degree[a] = std::uint8_t(std::min(255, rib_degree[a] + 1));
      rib_degree[b] = std::uint8_t(std::min(255, rib_degree[b] + 1));
    }
  }
  std::uint32_t region_count = 0;
  st.face_region = regions.dense_labels(region_count);
  st.face_coregion = coregions.dense_labels(st.coregion_count);
  st.region_kind.assign(region_count, RegionKind::Annular);
  std::vector<std::uint8_t> region_seen(region_count, 0);
  std::vector<FH> region_face(region_count);
  for (FH f : m.faces()) {
    const std::uint32_t r = st.face_region[f.idx()];
    if (region_seen[r]) continue;
    region_seen[r] = 1;
    region_face[r] = f;
    st.region_kind[r] = m.valence(f) == 3 ? RegionKind::Polar : RegionKind::Annular;
  }

  // Rib loop ids in order of first rib edge; poles are the vertices without ribs.
  const std::uint32_t none = UINT32_MAX;
  std::vector<std::uint32_t> root_loop(nv, none);
  st.edge_rib_loop.assign(m.n_edges(), -1);
  for (EH e : m.edges()) {
    if (mesh.kind(e) != EdgeKind::Rib) continue;
    const std::uint32_t r = loops.find(m.from_vertex_handle(m.halfedge_handle(e, 0)).idx());
    if (root_loop[r] == none) root_loop[r] = st.rib_loop_count++;
    st.edge_rib_loop[e.idx()] = std::int32_t(root_loop[r]);
  }

  // Skeleton nodes: rib loops first, then poles by vertex id.
  Skeleton& sk = st.skeleton;
  sk.node_kind.assign(st.rib_loop_count, NodeKind::Loop);
  sk.node_vertex_count.assign(st.rib_loop_count, 0);
  sk.vertex_node.assign(nv, 0);
  for (std::uint32_t v = 0; v < nv; ++v) {
    if (rib_degree[v] == 0) {
      st.poles.push_back(v);
      sk.vertex_node[v] = std::uint32_t(sk.node_kind.size());
      sk.node_kind.push_back(NodeKind::Pole);
      sk.node_vertex_count.push_back(1);
      continue;
    }
    const std::uint32_t node = root_loop[loops.find(v)];
    sk.vertex_node[v] = node;
    ++sk.node_vertex_count[node];
    if (rib_degree[v] > 2) sk.node_kind[node] = NodeKind::Junction;
  }

  // Arcs: one per region, between the nodes of its face's vertices (two for a
  // region of a valid PAM; one for a ring whose sides are one loop).
  sk.arcs.resize(region_count);
  for (std::uint32_t r = 0; r < region_count; ++r) {
    std::uint32_t lo = UINT32_MAX, hi = 0;
    for (VH v : m.fv_range(region_face[r])) {
      lo = std::min(lo, sk.vertex_node[v.idx()]);
      hi = std::max(hi, sk.vertex_node[v.idx()]);
    }
    sk.arcs[r] = {lo, hi};
  }
  return st;
}

}  // namespace pam
