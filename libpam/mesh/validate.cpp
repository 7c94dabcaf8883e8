// libpam/mesh — Definition 1 and its §3 consequences, checked in one pass per
// element kind. Quad rings and triangle fans are checked locally: a quad has
// alternating rib/spine edges and both spine neighbours are quads (so the
// quads joined across spines close into a ring); a triangle has one rib and
// its spine neighbours are triangles with the same apex (a closed fan).
#include "mesh/validate.h"

#include <cmath>
#include <string>
#include <vector>

namespace pam {
namespace {

std::string s(long long v) { return std::to_string(v); }

}  // namespace

Violation validate(const Mesh& mesh, const ValidateOptions& options) {
  const PolyMesh& m = mesh.poly();
  if (m.n_faces() == 0) return make_violation(Rule::Empty, Element::None, -1, -1, "the mesh has no faces");

  if (options.check_positions)
    for (VH v : m.vertices()) {
      const auto& p = m.point(v);
      if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
        return make_violation(Rule::NonFinitePosition, Element::Vertex, v.idx(), -1,
                              "vertex " + s(v.idx()) + " has a non-finite coordinate");
    }
  for (VH v : m.vertices())
    if (!m.halfedge_handle(v).is_valid())
      return make_violation(Rule::IsolatedVertex, Element::Vertex, v.idx(), -1,
                            "vertex " + s(v.idx()) + " is used by no face");

  const EdgeKind* K = mesh.kinds();
  auto kind_of = [K](HH h) { return K[h.idx() >> 1]; };

  // One pass over faces: degree (Definition 1: triangles and quads only) and
  // the label pattern of a ring quad / fan triangle, reported after the
  // closedness and label checks that come first in the rule order.
  std::vector<std::uint8_t> degree(m.n_faces());
  std::size_t corners = 0;
  Violation pattern;
  for (FH f : m.faces()) {
    EdgeKind k[4];
    unsigned n = 0;
    int ribs = 0;
    HH h0 = m.halfedge_handle(f), h = h0;
    do {
      // The half-edge structure itself must be consistent (a guard against
      // corrupted connectivity; a built mesh always passes).
      const HH nx = m.next_halfedge_handle(h);
      if (m.face_handle(h) != f || m.prev_halfedge_handle(nx) != h ||
          m.to_vertex_handle(h) != m.to_vertex_handle(m.opposite_halfedge_handle(nx)))
        return make_violation(Rule::NonManifoldEdge, Element::Face, f.idx(), h.idx(),
                              "face " + s(f.idx()) + " has inconsistent connectivity at half-edge " +
                                  s(h.idx()));
      if (n < 4) k[n] = kind_of(h);
      ribs += kind_of(h) == EdgeKind::Rib;
      ++n;
      h = nx;
    } while (h != h0 && n < 5);
    degree[f.idx()] = std::uint8_t(n);
    corners += n;
    if (n != 3 && n != 4)
      return make_violation(Rule::FaceDegree, Element::Face, f.idx(), -1,
                            "face " + s(f.idx()) + " has " + s(n) +
                                (n == 5 ? " or more" : "") +
                                " corners; a PAM has only triangles and quads (Definition 1)");
    if (pattern) continue;
    if (n == 4 && !(k[0] == k[2] && k[1] == k[3] && k[0] != k[1]))
      pattern = make_violation(Rule::QuadNotInRing, Element::Face, f.idx(), -1,
                               "quad " + s(f.idx()) +
                                   " does not alternate rib and spine edges, so it is not part of "
                                   "a ring of quads (Definition 1 (i))");
    if (n == 3 && ribs != 1)
      pattern = make_violation(Rule::TriangleNotInFan, Element::Face, f.idx(), -1,
                               "triangle " + s(f.idx()) + " has " + s(ribs) +
                                   " rib edges; a triangle of a fan has exactly one, opposite its "
                                   "pole (Definition 1 (ii))");
  }
  // Every half-edge of a closed mesh lies in exactly one face.
  if (corners != m.n_halfedges())
    for (HH h : m.halfedges())
      if (m.is_boundary(h) &&
          !(options.allow_rib_boundaries && K[h.idx() >> 1] == EdgeKind::Rib))
        return make_violation(Rule::OpenBoundary, Element::Edge, m.edge_handle(h).idx(), -1,
                              "edge " + s(m.edge_handle(h).idx()) + " (vertices " +
                                  s(m.from_vertex_handle(h).idx()) + "-" +
                                  s(m.to_vertex_handle(h).idx()) +
                                  ") has a face on one side only: " +
                                  (options.allow_rib_boundaries
                                       ? "an open PAM may have boundary loops of rib edges only"
                                       : "the mesh is not closed"));
  for (std::size_t e = 0; e < m.n_edges(); ++e)
    if (K[e] == EdgeKind::Unlabelled)
      return make_violation(Rule::UnlabelledEdge, Element::Edge, std::int64_t(e), -1,
                            "edge " + s(std::int64_t(e)) + " has no rib/spine label");
  if (pattern) return pattern;

  // Spine edges: both sides in the same ring, or the same fan.
  auto apex = [&](FH f) {
    HH h = m.halfedge_handle(f);
    for (int i = 0; i < 3; ++i, h = m.next_halfedge_handle(h))
      if (kind_of(h) == EdgeKind::Rib) return m.to_vertex_handle(m.next_halfedge_handle(h));
    return VH();
  };
  for (EH e : m.edges()) {
    if (K[e.idx()] != EdgeKind::Spine) continue;
    FH f0 = m.face_handle(m.halfedge_handle(e, 0)), f1 = m.face_handle(m.halfedge_handle(e, 1));
    const unsigned n0 = degree[f0.idx()], n1 = degree[f1.idx()];
    if (n0 != n1)
      return make_violation(Rule::QuadTriangleSpine, Element::Edge, e.idx(), -1,
                            "edge " + s(e.idx()) + " between quad " + s((n0 == 4 ? f0 : f1).idx()) +
                                " and triangle " + s((n0 == 3 ? f0 : f1).idx()) +
                                " is a spine; an edge shared by a quad and a triangle must be a "
                                "rib (§3)");
    if (n0 == 3 && apex(f0) != apex(f1))
      return make_violation(Rule::TriangleNotInFan, Element::Face, f0.idx(), f1.idx(),
                            "triangles " + s(f0.idx()) + " and " + s(f1.idx()) +
                                " share spine edge " + s(e.idx()) +
                                " but have different poles, so they are not one fan "
                                "(Definition 1 (ii))");
  }

  // Vertices. Consecutive edges around a vertex are the two edges of one face
  // corner, so alternation at non-poles follows from the face patterns
  // above (a ring quad alternates at every corner, a fan triangle at its
  // two rib corners) except at a triangle's apex, where both edges are
  // spines: that vertex must be a pole, with no rib at all (§3). Two
  // sequential passes (rib ends, triangle apexes) check it without walking
  // around vertices.
  std::vector<std::uint8_t> touches_rib(m.n_vertices(), 0);
  for (std::size_t e = 0; e < m.n_edges(); ++e)
    if (K[e] == EdgeKind::Rib) {
      touches_rib[m.to_vertex_handle(HH(int(2 * e))).idx()] = 1;
      touches_rib[m.to_vertex_handle(HH(int(2 * e + 1))).idx()] = 1;
    }
  for (FH f : m.faces()) {
    if (degree[f.idx()] != 3) continue;
    const VH p = apex(f);
    if (!p.is_valid() || !touches_rib[p.idx()]) continue;
    EH rib;
    for (HH r : m.voh_range(p))
      if (mesh.kind(r) == EdgeKind::Rib) rib = m.edge_handle(r);
    return make_violation(Rule::RibAtPole, Element::Vertex, p.idx(), rib.idx(),
                          "vertex " + s(p.idx()) + " is the pole of a fan but rib edge " +
                              s(rib.idx()) + " touches it; only spine edges touch a pole (§3)");
  }
  return {};
}

}  // namespace pam
