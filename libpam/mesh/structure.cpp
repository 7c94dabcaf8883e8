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

  const EdgeKind* kinds = mesh.kinds();
  // Regions: faces connected across spines; co-regions: across ribs; rib
  // loops: vertices connected by rib edges (a junction's complex loop is one
  // connected set, Figure 4d). Union-find in edge order keeps memory access
  // sequential whatever the shape of the sets (a flood fill along co-regions
  // jumps across the whole face array).
  UnionFind regions(nf), coregions(nf), loops(nv);
  std::vector<std::uint8_t> rib_degree(nv, 0);
  // Each rib edge remembers one end vertex here until the loops are
  // numbered; then the entry becomes the loop id (saves a second pass over
  // the half-edge records, which dominates at 10^6 faces).
  st.edge_rib_loop.assign(m.n_edges(), -1);
  for (std::size_t e = 0; e < m.n_edges(); ++e) {
    HH h(int(2 * e));
    const int f0 = m.face_handle(h).idx(), f1 = m.opposite_face_handle(h).idx();
    const bool inner = f0 >= 0 && f1 >= 0;  // boundary edges of open PAMs join nothing
    if (kinds[e] == EdgeKind::Spine) {
      if (inner) regions.unite(std::uint32_t(f0), std::uint32_t(f1));
      continue;
    }
    if (inner) coregions.unite(std::uint32_t(f0), std::uint32_t(f1));
    const std::uint32_t a = m.from_vertex_handle(h).idx(), b = m.to_vertex_handle(h).idx();
    loops.unite(a, b);
    st.edge_rib_loop[e] = std::int32_t(b);
    rib_degree[a] = std::uint8_t(std::min(255, rib_degree[a] + 1));
    rib_degree[b] = std::uint8_t(std::min(255, rib_degree[b] + 1));
  }
  std::uint32_t region_count = 0;
  st.face_region = regions.take_dense_labels(region_count);
  st.face_coregion = coregions.take_dense_labels(st.coregion_count);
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

  // Rib loops numbered in order of their smallest vertex; poles are the
  // vertices without ribs. One find per vertex, then plain lookups.
  std::uint32_t vertex_sets = 0;
  const std::vector<std::uint32_t> vset = loops.take_dense_labels(vertex_sets);
  const std::uint32_t none = UINT32_MAX;
  std::vector<std::uint32_t> set_loop(vertex_sets, none);
  Skeleton& sk = st.skeleton;
  sk.vertex_node.assign(nv, 0);
  for (std::uint32_t v = 0; v < nv; ++v) {
    if (rib_degree[v] == 0) continue;
    std::uint32_t& l = set_loop[vset[v]];
    if (l == none) l = st.rib_loop_count++;
    sk.vertex_node[v] = l;
  }
  for (std::int32_t& l : st.edge_rib_loop)
    if (l >= 0) l = std::int32_t(sk.vertex_node[std::uint32_t(l)]);

  // Skeleton nodes: rib loops first, then poles by vertex id.
  sk.node_kind.assign(st.rib_loop_count, NodeKind::Loop);
  sk.node_vertex_count.assign(st.rib_loop_count, 0);
  for (std::uint32_t v = 0; v < nv; ++v) {
    if (rib_degree[v] == 0) {
      st.poles.push_back(v);
      sk.vertex_node[v] = std::uint32_t(sk.node_kind.size());
      sk.node_kind.push_back(NodeKind::Pole);
      sk.node_vertex_count.push_back(1);
      continue;
    }
    const std::uint32_t node = sk.vertex_node[v];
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
