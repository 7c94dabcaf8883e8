// libpam/mesh — Definition 1 and its §3 consequences, checked in one pass per
// element kind. Quad rings and triangle fans are checked locally: a quad has
// alternating rib/spine edges and both spine neighbours are quads (so the
// quads joined across spines close into a ring); a triangle has one rib and
// its spine neighbours are triangles with the same apex (a closed fan).
#include "mesh/validate.h"

#include <cmath>
#include <string>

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

  for (FH f : m.faces()) {
    const unsigned n = m.valence(f);
    if (n != 3 && n != 4)
      return make_violation(Rule::FaceDegree, Element::Face, f.idx(), -1,
                            "face " + s(f.idx()) + " has " + s(n) +
                                " corners; a PAM has only triangles and quads (Definition 1)");
  }
  for (HH h : m.halfedges())
    if (m.is_boundary(h))
      return make_violation(Rule::OpenBoundary, Element::Edge, m.edge_handle(h).idx(), -1,
                            "edge " + s(m.edge_handle(h).idx()) + " (vertices " +
                                s(m.from_vertex_handle(h).idx()) + "-" +
                                s(m.to_vertex_handle(h).idx()) +
                                ") has a face on one side only: the mesh is not closed");
  for (EH e : m.edges())
    if (mesh.kind(e) == EdgeKind::Unlabelled)
      return make_violation(Rule::UnlabelledEdge, Element::Edge, e.idx(), -1,
                            "edge " + s(e.idx()) + " has no rib/spine label");

  // Faces: the label pattern of a ring quad and a fan triangle.
  for (FH f : m.faces()) {
    EdgeKind k[4];
    int n = 0, ribs = 0;
    for (HH h : m.fh_range(f)) {
      k[n] = mesh.kind(h);
      ribs += k[n] == EdgeKind::Rib;
      ++n;
    }
    if (n == 4 && !(k[0] == k[2] && k[1] == k[3] && k[0] != k[1]))
      return make_violation(Rule::QuadNotInRing, Element::Face, f.idx(), -1,
                            "quad " + s(f.idx()) +
                                " does not alternate rib and spine edges, so it is not part of a "
                                "ring of quads (Definition 1 (i))");
    if (n == 3 && ribs != 1)
      return make_violation(Rule::TriangleNotInFan, Element::Face, f.idx(), -1,
                            "triangle " + s(f.idx()) + " has " + s(ribs) +
                                " rib edges; a triangle of a fan has exactly one, opposite its "
                                "pole (Definition 1 (ii))");
  }

  // Spine edges: both sides in the same ring, or the same fan.
  auto apex = [&](FH f) {
    for (HH h : m.fh_range(f))
      if (mesh.kind(h) == EdgeKind::Rib) return m.to_vertex_handle(m.next_halfedge_handle(h));
    return VH();
  };
  for (EH e : m.edges()) {
    if (mesh.kind(e) != EdgeKind::Spine) continue;
    FH f0 = m.face_handle(m.halfedge_handle(e, 0)), f1 = m.face_handle(m.halfedge_handle(e, 1));
    const unsigned n0 = m.valence(f0), n1 = m.valence(f1);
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

  // Vertices: only spines at a pole; alternation at every other vertex.
  for (VH v : m.vertices()) {
    int ribs = 0;
    for (HH h : m.voh_range(v)) ribs += mesh.kind(h) == EdgeKind::Rib;
    if (ribs == 0) continue;  // a pole: every face at it is a fan triangle (checked above)
    HH first = m.halfedge_handle(v), h = first;
    do {
      HH next = m.cw_rotated_halfedge_handle(h);
      const EdgeKind a = mesh.kind(h), b = mesh.kind(next);
      if (a == b) {
        if (a == EdgeKind::Spine) {
          EH rib;
          for (HH r : m.voh_range(v))
            if (mesh.kind(r) == EdgeKind::Rib) rib = m.edge_handle(r);
          return make_violation(Rule::RibAtPole, Element::Vertex, v.idx(), rib.idx(),
                                "vertex " + s(v.idx()) + " is the pole of a fan but rib edge " +
                                    s(rib.idx()) + " touches it; only spine edges touch a pole (§3)");
        }
        return make_violation(Rule::NotAlternating, Element::Vertex, v.idx(),
                              m.edge_handle(h).idx(),
                              "the edges around vertex " + s(v.idx()) +
                                  " do not alternate rib/spine (§3: a non-pole vertex has "
                                  "valence 2N with alternating kinds)");
      }
      h = next;
    } while (h != first);
  }
  return {};
}

}  // namespace pam
