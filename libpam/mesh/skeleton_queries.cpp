// libpam/mesh — skeleton queries. The skeleton is small (one node per rib
// loop or pole), so its adjacency is rebuilt per query from the arcs.
#include "mesh/skeleton_queries.h"

#include <algorithm>
#include <deque>
#include <limits>
#include <stdexcept>
#include <string>

namespace pam {
namespace {

std::vector<std::vector<std::uint32_t>> adjacency(const Skeleton& s) {
  std::vector<std::vector<std::uint32_t>> adj(s.node_count());
  for (const auto& a : s.arcs) {
    adj[a[0]].push_back(a[1]);
    if (a[0] != a[1]) adj[a[1]].push_back(a[0]);
  }
  return adj;
}

}  // namespace

std::vector<std::uint32_t> adjacent_loops(const Mesh& mesh, std::uint32_t loop) {
  const Structure& st = mesh.structure();
  if (loop >= st.rib_loop_count)
    throw std::out_of_range("adjacent_loops: rib loop " + std::to_string(loop) + " out of range (" +
                            std::to_string(st.rib_loop_count) + " loops)");
  std::vector<std::uint32_t> out;
  for (const auto& a : st.skeleton.arcs)
    for (int s = 0; s < 2; ++s)
      if (a[s] == loop && a[1 - s] != loop && a[1 - s] < st.rib_loop_count) out.push_back(a[1 - s]);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

Branch branch_on_side(const Mesh& mesh, HH rib) {
  const PolyMesh& m = mesh.poly();
  if (!rib.is_valid() || std::size_t(rib.idx()) >= m.n_halfedges() || mesh.kind(rib) != EdgeKind::Rib ||
      !m.face_handle(rib).is_valid())
    throw std::invalid_argument("branch_on_side: half-edge " + std::to_string(rib.idx()) +
                                " is not a rib half-edge with a face");
  const Structure& st = mesh.structure();
  const Skeleton& sk = st.skeleton;
  const std::uint32_t loop = std::uint32_t(st.edge_rib_loop[m.edge_handle(rib).idx()]);
  const auto& arc = sk.arcs[st.face_region[m.face_handle(rib).idx()]];
  const std::uint32_t start = arc[0] == loop ? arc[1] : arc[0];
  Branch b;
  if (start == loop) return b;  // a ring from the loop to itself: nothing beyond
  const auto adj = adjacency(sk);
  std::vector<std::uint8_t> in(sk.node_count(), 0);
  std::deque<std::uint32_t> queue{start};
  in[start] = 1;
  while (!queue.empty()) {
    const std::uint32_t n = queue.front();
    queue.pop_front();
    for (std::uint32_t k : adj[n])
      if (k != loop && !in[k]) {
        in[k] = 1;
        queue.push_back(k);
      }
  }
  for (std::uint32_t n = 0; n < sk.node_count(); ++n)
    if (in[n]) b.nodes.push_back(n);
  for (FH f : m.faces()) {
    const auto& a = sk.arcs[st.face_region[f.idx()]];
    if (in[a[0]] || in[a[1]]) b.faces.push_back(std::uint32_t(f.idx()));
  }
  for (std::uint32_t v = 0; v < sk.vertex_node.size(); ++v)
    if (in[sk.vertex_node[v]]) b.vertices.push_back(v);
  return b;
}

std::vector<VH> spine_chain(const Mesh& mesh, VH v, std::uint32_t loop) {
  const PolyMesh& m = mesh.poly();
  const Structure& st = mesh.structure();
  const Skeleton& sk = st.skeleton;
  if (!v.is_valid() || std::size_t(v.idx()) >= m.n_vertices())
    throw std::out_of_range("spine_chain: vertex " + std::to_string(v.idx()) + " out of range");
  if (loop >= st.rib_loop_count)
    throw std::out_of_range("spine_chain: rib loop " + std::to_string(loop) + " out of range");
  if (sk.vertex_node[v.idx()] == loop) return {};
  // Shortest path of nodes from the target back to v's node.
  const auto adj = adjacency(sk);
  std::vector<std::uint32_t> towards(sk.node_count(), UINT32_MAX);  // next node towards `loop`
  std::deque<std::uint32_t> queue{loop};
  towards[loop] = loop;
  while (!queue.empty()) {
    const std::uint32_t n = queue.front();
    queue.pop_front();
    for (std::uint32_t k : adj[n])
      if (towards[k] == UINT32_MAX) {
        towards[k] = n;
        queue.push_back(k);
      }
  }
  if (towards[sk.vertex_node[v.idx()]] == UINT32_MAX)
    throw std::domain_error("spine_chain: rib loop " + std::to_string(loop) +
                            " is not connected to vertex " + std::to_string(v.idx()));
  std::vector<VH> chain{v};
  VH at = v;
  while (sk.vertex_node[at.idx()] != loop) {
    const std::uint32_t next = towards[sk.vertex_node[at.idx()]];
    VH step;
    for (HH h : m.voh_range(at))
      if (mesh.kind(h) == EdgeKind::Spine && sk.vertex_node[m.to_vertex_handle(h).idx()] == next) {
        step = m.to_vertex_handle(h);
        break;
      }
    if (!step.is_valid())
      throw std::domain_error("spine_chain: no spine edge leads from vertex " + std::to_string(at.idx()) +
                              " towards rib loop " + std::to_string(loop));
    chain.push_back(step);
    at = step;
    if (chain.size() > m.n_vertices()) throw std::logic_error("spine_chain: no progress");
  }
  return chain;
}

std::uint32_t nearest_loop(const Mesh& mesh, const OpenMesh::Vec3d& p) {
  const Structure& st = mesh.structure();
  if (st.rib_loop_count == 0) throw std::domain_error("nearest_loop: the mesh has no rib loop");
  const auto pos = mesh.node_positions();
  std::uint32_t best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::uint32_t n = 0; n < st.rib_loop_count; ++n) {
    const double d = (pos[n] - p).sqrnorm();
    if (d < best_d) {
      best_d = d;
      best = n;
    }
  }
  return best;
}

}  // namespace pam
