// The PAM core (§3): fixtures, labelling, validation of every rule of
// Definition 1, derived structure and the line skeleton.
#include "mesh/build_mesh.h"
#include "mesh/fixtures.h"
#include "mesh/validate.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

using namespace pam;
using pam::test::face_of;
using pam::test::replace_face;
using pam::test::without_face;

namespace {

Mesh build(const PolygonArrays& a, const LabelOptions& o = {}) {
  return build_pam(a.positions, a.sizes, a.indices, o);
}

// Build and return the violation the builder reports (Rule::None if it succeeds).
Violation build_violation(const PolygonArrays& a, bool* mesh_level = nullptr) {
  try {
    build(a);
  } catch (const NotPamError& e) {
    if (mesh_level) *mesh_level = e.mesh_level;
    return e.violation;
  }
  return {};
}

std::size_t count_kind(const Skeleton& s, NodeKind k) {
  return std::size_t(std::count(s.node_kind.begin(), s.node_kind.end(), k));
}

}  // namespace

TEST(MeshFixtures, CapsuleCountsAndSkeletonPath) {
  for (std::uint32_t R : {1u, 2u, 5u})
    for (std::uint32_t S : {3u, 4u, 9u}) {
      Mesh m = make_capsule(R, S);
      EXPECT_FALSE(validate(m)) << validate(m).message;
      EXPECT_EQ(m.n_faces(), 2 * S + (R - 1) * S);
      const Structure& st = m.structure();
      EXPECT_EQ(st.poles.size(), 2u);
      EXPECT_EQ(st.rib_loop_count, R);
      EXPECT_EQ(st.region_kind.size(), R + 1);
      EXPECT_EQ(std::count(st.region_kind.begin(), st.region_kind.end(), RegionKind::Polar), 2);
      EXPECT_EQ(st.coregion_count, S);
      const Skeleton& sk = st.skeleton;
      EXPECT_EQ(sk.node_count(), R + 2);
      EXPECT_EQ(sk.arcs.size(), R + 1);
      auto deg = sk.degrees();
      // A path: two leaves (the poles), every rib loop of degree 2.
      for (std::size_t n = 0; n < sk.node_count(); ++n)
        EXPECT_EQ(deg[n], sk.node_kind[n] == NodeKind::Pole ? 1u : 2u);
      EXPECT_EQ(count_kind(sk, NodeKind::Junction), 0u);
    }
}

TEST(MeshFixtures, CapsuleNodePositionsAreLoopBarycentres) {
  Mesh m = make_capsule(3, 8, 1.0, 4.0);
  auto pos = m.node_positions();
  const Skeleton& sk = m.structure().skeleton;
  std::vector<double> z;
  for (std::size_t n = 0; n < sk.node_count(); ++n) {
    EXPECT_NEAR(pos[n][0], 0.0, 1e-12);
    EXPECT_NEAR(pos[n][1], 0.0, 1e-12);
    z.push_back(pos[n][2]);
  }
  std::sort(z.begin(), z.end());
  EXPECT_NEAR(z.front(), -2.0, 1e-12);  // the south pole
  EXPECT_NEAR(z.back(), 2.0, 1e-12);
  EXPECT_NEAR(z[2], 0.0, 1e-12);  // the middle loop
  // Every vertex's node is its loop (or itself for a pole).
  for (VH v : m.poly().vertices()) {
    const auto n = sk.vertex_node[v.idx()];
    EXPECT_NEAR(m.point(v)[2], pos[n][2], 1e-12);
  }
}

TEST(MeshFixtures, TorusLabelsBothWays) {
  const std::uint32_t M = 12, m = 5;
  PolygonArrays a = torus_polygons(M, m);
  EXPECT_THROW(build(a), AmbiguousLabellingError);
  // Edge 0-1 is on a small circle (around the tube).
  Mesh around = build(a, {0, 1, EdgeKind::Rib});
  Mesh along = build(a, {0, 1, EdgeKind::Spine});
  for (Mesh* t : {&around, &along}) {
    EXPECT_FALSE(validate(*t));
    EXPECT_EQ(t->structure().poles.size(), 0u);
    for (auto d : t->structure().skeleton.degrees()) EXPECT_EQ(d, 2u);  // a cycle
  }
  EXPECT_EQ(around.structure().rib_loop_count, M);
  EXPECT_EQ(along.structure().rib_loop_count, m);
  EXPECT_EQ(around.structure().skeleton.arcs.size(), M);
  EXPECT_EQ(along.structure().skeleton.arcs.size(), m);
  // The two labellings are complementary.
  for (EH e : around.poly().edges()) EXPECT_NE(around.kind(e), along.kind(e));
  EXPECT_EQ(make_torus(M, m, 2, 0.5, true).structure().rib_loop_count, M);
  EXPECT_EQ(make_torus(M, m, 2, 0.5, false).structure().rib_loop_count, m);
}

TEST(MeshFixtures, OctahedronNeedsASeedAndHonoursIt) {
  PolygonArrays a = octahedron_polygons();
  EXPECT_THROW(build(a), AmbiguousLabellingError);
  for (int axis = 0; axis < 3; ++axis) {
    Mesh o = make_octahedron(1.0, axis);
    EXPECT_FALSE(validate(o));
    const auto& poles = o.structure().poles;
    ASSERT_EQ(poles.size(), 2u);
    EXPECT_EQ(poles[0], std::uint32_t(2 * axis));
    EXPECT_EQ(poles[1], std::uint32_t(2 * axis + 1));
    EXPECT_EQ(o.structure().rib_loop_count, 1u);
    EXPECT_EQ(o.structure().skeleton.arcs.size(), 2u);
  }
  // A spine seed does not decide (both ends could be the pole).
  EXPECT_THROW(build(a, {4, 0, EdgeKind::Spine}), AmbiguousLabellingError);
}

TEST(MeshFixtures, JunctionHasOneDegreeThreeNodeAndThreePoleLeaves) {
  for (std::uint32_t k : {1u, 3u})
    for (std::uint32_t L : {1u, 3u}) {
      Mesh j = make_junction(k, L);
      ASSERT_FALSE(validate(j)) << validate(j).message;
      const Skeleton& sk = j.structure().skeleton;
      ASSERT_EQ(count_kind(sk, NodeKind::Junction), 1u);
      EXPECT_EQ(count_kind(sk, NodeKind::Pole), 3u);
      EXPECT_EQ(sk.node_count(), 1 + 3 * (L + 1));
      EXPECT_EQ(sk.arcs.size(), 3 * (L + 1));
      auto deg = sk.degrees();
      for (std::size_t n = 0; n < sk.node_count(); ++n) {
        if (sk.node_kind[n] == NodeKind::Junction) EXPECT_EQ(deg[n], 3u);
        else if (sk.node_kind[n] == NodeKind::Pole) EXPECT_EQ(deg[n], 1u);
        else EXPECT_EQ(deg[n], 2u);
      }
      // The junction vertices J1, J2 have three regions around them: valence 6.
      EXPECT_EQ(j.poly().valence(VH(0)), 6u);
      EXPECT_EQ(j.poly().valence(VH(1)), 6u);
    }
}

TEST(MeshFixtures, BadParametersAreRejected) {
  EXPECT_THROW(make_capsule(0, 8), std::invalid_argument);
  EXPECT_THROW(make_capsule(2, 2), std::invalid_argument);
  EXPECT_THROW(make_capsule(2, 8, -1.0), std::invalid_argument);
  EXPECT_THROW(make_torus(2, 8), std::invalid_argument);
  EXPECT_THROW(make_torus(8, 8, 1.0, 2.0), std::invalid_argument);
  EXPECT_THROW(make_octahedron(1.0, 3), std::invalid_argument);
  EXPECT_THROW(make_junction(0, 2), std::invalid_argument);
}

// --- one test per rule of Definition 1 -------------------------------------

TEST(MeshRules, OnlyTrianglesAndQuads) {
  // A prism of quads closed by two pentagons: rings are fine, faces are not.
  PolygonArrays a;
  const std::uint32_t S = 5;
  for (int l = 0; l < 2; ++l)
    for (std::uint32_t j = 0; j < S; ++j)
      a.positions.insert(a.positions.end(), {std::cos(2 * M_PI * j / S), std::sin(2 * M_PI * j / S), double(l)});
  for (std::uint32_t j = 0; j < S; ++j) {
    a.sizes.push_back(4);
    a.indices.insert(a.indices.end(), {j, (j + 1) % S, S + (j + 1) % S, S + j});
  }
  a.sizes.push_back(S);
  for (std::uint32_t j = S; j-- > 0;) a.indices.push_back(j);
  a.sizes.push_back(S);
  for (std::uint32_t j = 0; j < S; ++j) a.indices.push_back(S + j);
  bool mesh_level = false;
  Violation v = build_violation(a, &mesh_level);
  EXPECT_EQ(v.rule, Rule::FaceDegree) << v.message;
  EXPECT_EQ(v.ids[0], 5);  // the first pentagon
  EXPECT_TRUE(mesh_level);
}

TEST(MeshRules, QuadsLieInRings) {
  // Definition 1 (i): a cube has no triangles, is a closed manifold, but its
  // quad strips cannot all be rings with alternating ribs and spines.
  PolygonArrays cube;
  for (int i = 0; i < 8; ++i) cube.positions.insert(cube.positions.end(), {double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)});
  const std::uint32_t f[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (auto& q : f) {
    cube.sizes.push_back(4);
    cube.indices.insert(cube.indices.end(), q, q + 4);
  }
  Violation c = build_violation(cube);
  EXPECT_EQ(c.rule, Rule::QuadNotInRing) << c.message;
  EXPECT_EQ(c.element, Element::Face);
  // A quad inside a polar fan breaks the fan as well as the ring rule.
  PolygonArrays a = capsule_polygons(3, 8);
  auto t0 = face_of(a, 0), t1 = face_of(a, 1);  // (0, a1, a0), (0, a2, a1)
  PolygonArrays b = replace_face(without_face(a, 1), 0, {{0, t1[1], t0[1], t0[2]}});
  ASSERT_FALSE(check_polygons(b.positions, b.sizes, b.indices));  // still a closed manifold
  Violation v = build_violation(b);
  EXPECT_TRUE(v.rule == Rule::QuadNotInRing || v.rule == Rule::TriangleNotInFan) << v.message;
}

TEST(MeshRules, TrianglesLieInFans) {
  // Definition 1 (ii): replace the south fan of a capsule by a fan-free
  // triangulation of the same hexagon; every quad ring stays intact.
  const std::uint32_t S = 6;
  PolygonArrays a = capsule_polygons(3, S);
  PolygonArrays b;
  b.positions.assign(a.positions.begin() + 3, a.positions.end());  // drop the pole
  std::size_t at = 0;
  for (std::size_t f = 0; f < a.sizes.size(); ++f) {
    if (f >= S) {
      b.sizes.push_back(a.sizes[f]);
      for (std::uint32_t i = 0; i < a.sizes[f]; ++i) b.indices.push_back(a.indices[at + i] - 1);
    }
    at += a.sizes[f];
  }
  // Loop 0 is now vertices 0..5; orientation as the fan had it (seen from below).
  for (std::vector<std::uint32_t> t : {std::vector<std::uint32_t>{2, 1, 0}, {4, 3, 2}, {0, 5, 4}, {0, 4, 2}}) {
    b.sizes.push_back(3);
    b.indices.insert(b.indices.end(), t.begin(), t.end());
  }
  ASSERT_FALSE(check_polygons(b.positions, b.sizes, b.indices));
  Violation v = build_violation(b);
  EXPECT_EQ(v.rule, Rule::TriangleNotInFan) << v.message;
  EXPECT_EQ(v.element, Element::Face);
  // Splitting a ring quad into two triangles breaks a ring and a fan at once.
  PolygonArrays c = capsule_polygons(3, 8);
  auto q = face_of(c, 8);
  Violation w = build_violation(replace_face(c, 8, {{q[0], q[1], q[2]}, {q[0], q[2], q[3]}}));
  EXPECT_TRUE(w.rule == Rule::TriangleNotInFan || w.rule == Rule::QuadNotInRing) << w.message;
}

TEST(MeshRules, VertexStarsAreDiscs) {
  // Definition 1 (iii): two capsules sharing one vertex (north pole = south pole).
  PolygonArrays a = capsule_polygons(2, 6), b = capsule_polygons(2, 6);
  const std::uint32_t na = std::uint32_t(a.positions.size() / 3), north = na - 1;
  PolygonArrays c = a;
  // b's vertex 0 (its south pole) becomes a's north pole; shift b above a.
  std::vector<std::uint32_t> remap(b.positions.size() / 3);
  for (std::uint32_t v = 0; v < remap.size(); ++v) {
    if (v == 0) {
      remap[v] = north;
      continue;
    }
    remap[v] = std::uint32_t(c.positions.size() / 3);
    c.positions.insert(c.positions.end(), {b.positions[3 * v], b.positions[3 * v + 1], b.positions[3 * v + 2] + 4.0});
  }
  c.sizes.insert(c.sizes.end(), b.sizes.begin(), b.sizes.end());
  for (auto v : b.indices) c.indices.push_back(remap[v]);
  bool mesh_level = false;
  Violation v = build_violation(c, &mesh_level);
  EXPECT_EQ(v.rule, Rule::NonManifoldVertex) << v.message;
  EXPECT_EQ(v.ids[0], north);
  EXPECT_TRUE(mesh_level);
}

TEST(MeshRules, ClosedWithoutTJunctions) {
  PolygonArrays a = capsule_polygons(3, 8);
  Violation v = build_violation(without_face(a, 10));
  EXPECT_EQ(v.rule, Rule::OpenBoundary) << v.message;
  // A flipped face: the same directed edge twice.
  PolygonArrays b = a;
  std::reverse(b.indices.begin() + 3 * 8, b.indices.begin() + 3 * 8 + 4);
  EXPECT_EQ(build_violation(b).rule, Rule::NonManifoldEdge);
  // Degenerate faces and bad indices.
  PolygonArrays c = a;
  c.indices[1] = c.indices[0];
  EXPECT_EQ(build_violation(c).rule, Rule::DegenerateFace);
  PolygonArrays d = a;
  d.indices[1] = 100000;
  EXPECT_EQ(build_violation(d).rule, Rule::DegenerateFace);
  // An unused vertex.
  PolygonArrays e = a;
  e.positions.insert(e.positions.end(), {9.0, 9.0, 9.0});
  EXPECT_EQ(build_violation(e).rule, Rule::IsolatedVertex);
}

TEST(MeshRules, NonFiniteAndMalformedInput) {
  PolygonArrays a = capsule_polygons(2, 5);
  a.positions[7] = std::nan("");
  EXPECT_THROW(build(a), NonFiniteError);
  PolygonArrays b = capsule_polygons(2, 5);
  b.indices.pop_back();
  EXPECT_THROW(build(b), std::invalid_argument);
  PolygonArrays empty;
  EXPECT_EQ(build_violation(empty).rule, Rule::Empty);
  EXPECT_THROW(build(capsule_polygons(2, 5), {0, 99, EdgeKind::Rib}), std::invalid_argument);
  // A seed contradicting the triangles.
  EXPECT_THROW(build(capsule_polygons(2, 5), {0, 1, EdgeKind::Rib}), std::invalid_argument);
}

TEST(MeshRules, MislabelledMeshesReportTheBrokenRule) {
  Mesh m = make_capsule(3, 6);
  // A rib between two ring quads made a spine: the quad no longer alternates.
  Mesh a = m;
  EH rib;
  for (EH e : a.poly().edges())
    if (a.is_rib(e) && a.poly().valence(a.poly().face_handle(a.poly().halfedge_handle(e, 0))) == 4 &&
        a.poly().valence(a.poly().face_handle(a.poly().halfedge_handle(e, 1))) == 4) {
      rib = e;
      break;
    }
  ASSERT_TRUE(rib.is_valid());
  a.set_kind(rib, EdgeKind::Spine);
  EXPECT_EQ(validate(a).rule, Rule::QuadNotInRing);
  // A fan spine made a rib: its triangles have two ribs.
  Mesh b = m;
  b.set_kind(b.poly().edge_handle(b.poly().halfedge_handle(VH(0))), EdgeKind::Rib);
  EXPECT_EQ(validate(b).rule, Rule::TriangleNotInFan);
  // Unlabelled.
  Mesh c = m;
  c.set_kind(EH(0), EdgeKind::Unlabelled);
  EXPECT_EQ(validate(c).rule, Rule::UnlabelledEdge);
  EXPECT_THROW(c.structure(), std::logic_error);
  // NaN position.
  Mesh d = m;
  d.set_point(VH(3), OpenMesh::Vec3d(std::nan(""), 0, 0));
  EXPECT_EQ(validate(d).rule, Rule::NonFinitePosition);
  EXPECT_FALSE(validate(d, {.check_positions = false}));
}

TEST(MeshStructure, RegionsAndCoregionsPartitionFaces) {
  Mesh j = make_junction(2, 2);
  const Structure& st = j.structure();
  const PolyMesh& m = j.poly();
  // Faces across a spine share a region; across a rib share a co-region.
  for (EH e : m.edges()) {
    const int f0 = m.face_handle(m.halfedge_handle(e, 0)).idx(), f1 = m.face_handle(m.halfedge_handle(e, 1)).idx();
    if (j.is_spine(e)) {
      EXPECT_EQ(st.face_region[f0], st.face_region[f1]);
      EXPECT_EQ(st.edge_rib_loop[e.idx()], -1);
    } else {
      EXPECT_EQ(st.face_coregion[f0], st.face_coregion[f1]);
      EXPECT_NE(st.face_region[f0], st.face_region[f1]);
      EXPECT_GE(st.edge_rib_loop[e.idx()], 0);
    }
  }
  // Polar regions are fans of triangles, annular ones rings of quads.
  for (FH f : m.faces())
    EXPECT_EQ(st.region_kind[st.face_region[f.idx()]],
              m.valence(f) == 3 ? RegionKind::Polar : RegionKind::Annular);
}

TEST(MeshStructure, CacheDropsOnLabelChangeOnly) {
  Mesh m = make_capsule(2, 5);
  const Structure* first = &m.structure();
  m.set_point(VH(1), OpenMesh::Vec3d(5, 5, 5));
  EXPECT_EQ(first, &m.structure());
  m.set_kind(EH(0), m.kind(EH(0)));
  EXPECT_FALSE(m.has_structure());
}

// build_unlabelled links the half-edges itself; the mesh must be the one
// OpenMesh's add_face builds, handle for handle (every halfedge's vertex,
// next, previous and face, every face's and vertex's halfedge), closed and
// with boundary loops, and take add_face where the arrays are not a manifold.
Mesh built_by_add_face(const PolygonArrays& a) {
  Mesh mesh;
  PolyMesh& m = mesh.poly();
  for (std::size_t v = 0; v < a.positions.size() / 3; ++v)
    m.add_vertex(OpenMesh::Vec3d(a.positions[3 * v], a.positions[3 * v + 1], a.positions[3 * v + 2]));
  std::size_t at = 0;
  for (std::uint32_t n : a.sizes) {
    std::vector<VH> corners;
    for (std::uint32_t i = 0; i < n; ++i) corners.emplace_back(int(a.indices[at + i]));
    at += n;
    m.add_face(corners);
  }
  return mesh;
}

void expect_same_handles(const PolyMesh& x, const PolyMesh& y) {
  ASSERT_EQ(x.n_vertices(), y.n_vertices());
  ASSERT_EQ(x.n_edges(), y.n_edges());
  ASSERT_EQ(x.n_faces(), y.n_faces());
  for (int h = 0; h < int(x.n_halfedges()); ++h) {
    const HH e{h};
    EXPECT_EQ(x.to_vertex_handle(e), y.to_vertex_handle(e)) << "halfedge " << h;
    EXPECT_EQ(x.next_halfedge_handle(e), y.next_halfedge_handle(e)) << "halfedge " << h;
    EXPECT_EQ(x.prev_halfedge_handle(e), y.prev_halfedge_handle(e)) << "halfedge " << h;
    EXPECT_EQ(x.face_handle(e), y.face_handle(e)) << "halfedge " << h;
  }
  for (int f = 0; f < int(x.n_faces()); ++f) EXPECT_EQ(x.halfedge_handle(FH{f}), y.halfedge_handle(FH{f})) << "face " << f;
  for (int v = 0; v < int(x.n_vertices()); ++v) EXPECT_EQ(x.halfedge_handle(VH{v}), y.halfedge_handle(VH{v})) << "vertex " << v;
}

TEST(MeshBuild, LinksAsAddFaceDoes) {
  int open_compared = 0;
  for (const PolygonArrays& closed : {capsule_polygons(5, 9), junction_polygons(), torus_polygons(12, 8)}) {
    expect_same_handles(build_unlabelled(closed.positions, closed.sizes, closed.indices).poly(),
                        built_by_add_face(closed).poly());
    // Open: one face and, a few faces away, two neighbours dropped, so two
    // boundary loops (a vertex on two of them would be no manifold: add_face
    // is taken there, and the comparison holds too).
    PolygonArrays open = closed;
    open.sizes.clear(), open.indices.clear();
    for (std::size_t f = 0, at = 0; f < closed.sizes.size(); at += closed.sizes[f], ++f) {
      if (f == 1 || f == closed.sizes.size() / 2 || f == closed.sizes.size() / 2 + 1) continue;
      open.sizes.push_back(closed.sizes[f]);
      open.indices.insert(open.indices.end(), closed.indices.begin() + long(at),
                          closed.indices.begin() + long(at + closed.sizes[f]));
    }
    const Mesh reference = built_by_add_face(open);
    if (reference.poly().n_faces() != open.sizes.size()) continue;  // add_face refused one: not comparable
    expect_same_handles(build_unlabelled(open.positions, open.sizes, open.indices).poly(), reference.poly());
    ++open_compared;
  }
  EXPECT_GE(open_compared, 2);
}

TEST(MeshBuild, IdsFollowInputOrder) {
  PolygonArrays a = capsule_polygons(3, 7);
  Mesh m = build(a);
  std::vector<std::uint32_t> sizes, indices;
  face_arrays(m, sizes, indices);
  EXPECT_EQ(sizes, a.sizes);
  EXPECT_EQ(indices, a.indices);
  EXPECT_EQ(flat_positions(m), a.positions);
}
