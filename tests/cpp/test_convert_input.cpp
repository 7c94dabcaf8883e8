// Tests of what the conversion (§4) takes as input: every problem of a bad
// triangle mesh in one message, quads and convex polygons split on the way
// in, unused vertices dropped with constraint ids mapped, inward-facing parts
// converted as if flipped (or refused when strict), and the report's shading
// figures (folded edges, worst scaled Jacobian).
#include "convert/conversion.h"
#include "convert/convert_mesh.h"
#include "convert/face_quality.h"
#include "convert/outward_orientation.h"
#include "convert/polygon_triangulation.h"
#include "convert/tied_critical_points.h"
#include "convert/triangle_diagnosis.h"
#include "examples/implicit_creature.h"
#include "io/mesh_files.h"
#include "mesh/validate.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <string>

namespace pam {
namespace {

namespace fs = std::filesystem;

bool has(const std::string& text, const std::string& needle) {
  return text.find(needle) != std::string::npos;
}

// Signed volume of a PAM, from its faces split into fans.
double pam_volume(const Mesh& m) {
  const PolygonArrays a = test::arrays_of(m);
  const TriangleMesh t = fan_triangulation(a);
  TriangleTopology topo;
  topo.component_count = 1;
  topo.triangle_component.assign(std::size_t(t.triangles.rows()), 0);
  return part_signed_volumes(t, topo)[0];
}

TriangleMesh flipped(TriangleMesh t) {
  t.triangles.col(1).swap(t.triangles.col(2));
  return t;
}

// A closed quad mesh: the cube [-1,1]^3 split n x n per side, pushed onto an
// ellipsoid stretched along x (radii 2, 1, 0.7), faces counter-clockwise
// from outside. Vertices shared along the cube's edges.
PolygonArrays quad_ellipsoid(int n) {
  PolygonArrays a;
  std::map<std::array<int, 3>, std::uint32_t> ids;  // lattice point -> vertex
  auto vertex = [&](std::array<int, 3> g) {
    auto [it, fresh] = ids.emplace(g, std::uint32_t(ids.size()));
    if (fresh) {
      Eigen::Vector3d p(2.0 * g[0] / n - 1, 2.0 * g[1] / n - 1, 2.0 * g[2] / n - 1);
      p.normalize();
      a.positions.insert(a.positions.end(), {2 * p.x(), p.y(), 0.7 * p.z()});
    }
    return it->second;
  };
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side)
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const int u = (axis + 1) % 3, v = (axis + 2) % 3;
          auto at = [&](int di, int dj) {
            std::array<int, 3> g{};
            g[std::size_t(axis)] = side * n;
            g[std::size_t(u)] = i + di;
            g[std::size_t(v)] = j + dj;
            return vertex(g);
          };
          // (u, v, axis) is right-handed: side 1 faces +axis with u then v.
          std::array<std::uint32_t, 4> q{at(0, 0), at(1, 0), at(1, 1), at(0, 1)};
          if (side == 0) std::swap(q[1], q[3]);
          a.sizes.push_back(4);
          a.indices.insert(a.indices.end(), q.begin(), q.end());
        }
  return a;
}

TEST(TriangleDiagnosis, EveryProblemClassIsCountedInOneMessage) {
  // A creature with: one triangle removed (open: 3 open edges, 1 loop), a
  // duplicate of another, two unused vertices, and a second part touching
  // the first at one vertex (non-manifold vertex).
  TriangleMesh t = make_creature({2, 24});
  const Eigen::Index nt = t.triangles.rows(), nv = t.positions.rows();
  TriangleMesh bad;
  bad.positions.resize(nv + 4, 3);
  bad.positions << t.positions, Eigen::RowVector3d(9, 9, 9), Eigen::RowVector3d(9, 9, 10),
      t.positions.row(t.triangles(nt / 3, 0)) + Eigen::RowVector3d(0.3, 0, 0),
      t.positions.row(t.triangles(nt / 3, 0)) + Eigen::RowVector3d(0, 0.3, 0);
  bad.triangles.resize(nt + 1, 3);
  bad.triangles << t.triangles.bottomRows(nt - 1), t.triangles.row(nt / 2),
      Eigen::RowVector3i(t.triangles(nt / 3, 0), int(nv + 2), int(nv + 3));
  const TriangleDiagnosis d = diagnose_triangles(bad);
  EXPECT_EQ(d.open_edges, 3u + 3u);  // the hole, and the lone triangle's three
  EXPECT_EQ(d.boundary_loops, 2u);
  EXPECT_EQ(d.duplicate_faces, 1u);
  EXPECT_EQ(d.non_manifold_edges, 3u);  // the duplicate puts three faces on each of its edges
  EXPECT_EQ(d.unused_vertices, 2u);
  EXPECT_EQ(d.first_unused, nv);
  EXPECT_GE(d.non_manifold_vertices, 1u);
  EXPECT_EQ(d.components, 2u);
  EXPECT_EQ(d.degenerate_faces, 0u);
  const std::string m = d.message();
  for (const char* word :
       {"6 open edges in 2 boundary loops", "1 duplicate face", "2 unused vertices",
        "non-manifold vertex", "3 non-manifold edges", "2 connected parts"})
    EXPECT_TRUE(has(m, word)) << word << " missing from: " << m;
  // The conversion names them all in one error, and refuses it.
  try {
    (void)run_conversion(bad, FieldChoice{}, ConvertOptions{});
    ADD_FAILURE() << "a mesh with holes converted";
  } catch (const ConvertError& e) {
    EXPECT_EQ(e.kind, ConvertErrorKind::InvalidMesh);
    EXPECT_EQ(e.rule, Rule::OpenBoundary);
    for (const char* word : {"open edges", "duplicate face", "non-manifold"})
      EXPECT_TRUE(has(e.what(), word)) << word << " missing from: " << e.what();
    // Unused vertices are dropped by the conversion, and the message says so.
    EXPECT_TRUE(has(e.what(), "2 unused vertices (in no face; the first is vertex " + std::to_string(nv)))
        << e.what();
    EXPECT_TRUE(has(e.what(), "the conversion drops unused vertices")) << e.what();
  }
  EXPECT_TRUE(diagnose_triangles(t).ok());
  EXPECT_EQ(diagnose_triangles(t).message(), "");
}

TEST(TriangleDiagnosis, DegenerateAndInconsistentFaces) {
  TriangleMesh t = make_creature({0, 24});
  t.triangles(3, 1) = t.triangles(3, 0);            // repeated corner
  std::swap(t.triangles(7, 1), t.triangles(7, 2));  // one face against its neighbours
  const TriangleDiagnosis d = diagnose_triangles(t);
  EXPECT_EQ(d.degenerate_faces, 1u);
  EXPECT_EQ(d.inconsistent_edges, 3u);
  EXPECT_TRUE(has(d.message(), "inconsistent orientation")) << d.message();
  EXPECT_TRUE(has(d.message(), "1 degenerate face")) << d.message();
}

TEST(PolygonInput, QuadsAndConvexPolygonsConvert) {
  const PolygonArrays quads = quad_ellipsoid(8);
  std::uint32_t split = 0;
  const TriangleMesh t = triangulate_polygons(quads, &split);
  EXPECT_EQ(split, quads.sizes.size());
  EXPECT_EQ(t.triangles.rows(), Eigen::Index(2 * quads.sizes.size()));
  ASSERT_TRUE(diagnose_triangles(t).ok()) << diagnose_triangles(t).message();
  FieldChoice field;
  field.kind = FieldKind::Coordinate;
  field.axis = {1, 0, 0};
  ConvertOptions o;
  o.slices = 30;
  const Conversion c = run_conversion(t, field, o);
  EXPECT_FALSE(validate(c.result.pam)) << validate(c.result.pam).message;
  EXPECT_GT(pam_volume(c.result.pam), 0);
  EXPECT_LT(c.result.report.max_distance, 0.02);

  // A hexagonal prism: two convex hexagons and six quads.
  PolygonArrays prism;
  for (int z = 0; z < 2; ++z)
    for (int k = 0; k < 6; ++k) {
      const double a = k * std::numbers::pi / 3;
      prism.positions.insert(prism.positions.end(), {std::cos(a), std::sin(a), 2.0 * z});
    }
  prism.sizes = {6, 6};
  prism.indices = {5, 4, 3, 2, 1, 0, 6, 7, 8, 9, 10, 11};
  for (std::uint32_t k = 0; k < 6; ++k) {
    prism.sizes.push_back(4);
    prism.indices.insert(prism.indices.end(), {k, (k + 1) % 6, 6 + (k + 1) % 6, 6 + k});
  }
  const TriangleMesh p = triangulate_polygons(prism, &split);
  EXPECT_EQ(split, 8u);
  EXPECT_EQ(p.triangles.rows(), 4 + 4 + 12);
  EXPECT_TRUE(diagnose_triangles(p).ok()) << diagnose_triangles(p).message();
  TriangleTopology topo = analyse_triangles(p);
  EXPECT_GT(part_signed_volumes(p, topo)[0], 0);

  // A non-convex pentagon is refused, naming the face.
  PolygonArrays dart;
  dart.positions = {0, 0, 0, 2, 0, 0, 2, 2, 0, 1, 0.5, 0, 0, 2, 0};
  dart.sizes = {5};
  dart.indices = {0, 1, 2, 3, 4};
  try {
    (void)triangulate_polygons(dart);
    ADD_FAILURE() << "a non-convex pentagon was split";
  } catch (const ConvertError& e) {
    EXPECT_TRUE(has(e.what(), "face 0")) << e.what();
    EXPECT_TRUE(has(e.what(), "not convex")) << e.what();
  }
}

TEST(PolygonInput, NonConvexQuadTakesTheDiagonalInside) {
  // An arrowhead quad: the diagonal 0-2 would leave a half facing down.
  PolygonArrays a;
  a.positions = {0, 0, 0, 2, 1, 0, 0, 2, 0, 0.5, 1, 0};
  a.sizes = {4};
  a.indices = {0, 1, 2, 3};
  const TriangleMesh t = triangulate_polygons(a);
  for (Eigen::Index r = 0; r < 2; ++r) {
    const Eigen::Vector3d p0 = t.positions.row(t.triangles(r, 0)),
                          p1 = t.positions.row(t.triangles(r, 1)),
                          p2 = t.positions.row(t.triangles(r, 2));
    EXPECT_GT((p1 - p0).cross(p2 - p0).z(), 0) << "triangle " << r;
  }
}

TEST(UnusedVertices, DroppedWithConstraintIdsMapped) {
  const TriangleMesh t = make_creature({4, 32});
  // Three unused vertices in front: every used id moves by 3.
  TriangleMesh u;
  u.positions.resize(t.positions.rows() + 3, 3);
  u.positions << Eigen::RowVector3d(5, 5, 5), Eigen::RowVector3d(6, 5, 5),
      Eigen::RowVector3d(7, 5, 5), t.positions;
  u.triangles = (t.triangles.array() + 3).matrix();
  const std::vector<Eigen::Vector3d> tips = creature_tips({4, 32});
  FieldChoice field;
  field.kind = FieldKind::Harmonic;
  for (std::size_t i = 0; i < tips.size(); ++i) {
    Eigen::Index v = 0;
    (t.positions.rowwise() - tips[i].transpose()).rowwise().squaredNorm().minCoeff(&v);
    field.constraints.vertices.emplace_back(std::uint32_t(v + 3), i == 0 ? 0.0 : 1.0);
  }
  ConvertOptions o;
  o.slices = 40;
  const Conversion c = run_conversion(u, field, o);
  EXPECT_EQ(c.result.report.dropped_vertices, 3u);
  EXPECT_EQ(c.input.positions.rows(), t.positions.rows());
  ASSERT_EQ(c.input_vertex.size(), std::size_t(t.positions.rows()));
  EXPECT_EQ(c.input_vertex[0], 3u);
  EXPECT_FALSE(validate(c.result.pam));
  // The same conversion as the clean mesh with the unshifted constraints.
  FieldChoice clean = field;
  for (auto& [v, value] : clean.constraints.vertices) v -= 3;
  const Conversion d = run_conversion(t, clean, o);
  EXPECT_EQ(c.result.pam.n_faces(), d.result.pam.n_faces());
  EXPECT_EQ(c.result.report.poles, d.result.report.poles);
  // A constraint on a dropped vertex is refused, naming it.
  field.constraints.vertices.emplace_back(1, 1.0);
  try {
    (void)run_conversion(u, field, o);
    ADD_FAILURE() << "a constraint on an unused vertex was accepted";
  } catch (const ConvertError& e) {
    EXPECT_EQ(e.kind, ConvertErrorKind::InvalidArgument);
    EXPECT_TRUE(has(e.what(), "constraint vertex 1 is used by no face")) << e.what();
  }
}

TEST(Orientation, InwardCreatureConvertsFacingOutward) {
  const TriangleMesh t = make_creature({4, 32});
  const TriangleMesh in = flipped(t);
  ConvertOptions o;
  o.slices = 40;
  const Conversion out = run_conversion(t, FieldChoice{}, o),
                   inv = run_conversion(in, FieldChoice{}, o);
  EXPECT_EQ(out.result.report.flipped_parts, 0u);
  EXPECT_EQ(inv.result.report.flipped_parts, 1u);
  EXPECT_GT(pam_volume(out.result.pam), 0);
  EXPECT_GT(pam_volume(inv.result.pam), 0);
  EXPECT_NEAR(pam_volume(inv.result.pam), pam_volume(out.result.pam),
              1e-9 * std::abs(pam_volume(out.result.pam)));
  // The kept input faces outward too.
  TriangleTopology topo = analyse_triangles(inv.input);
  EXPECT_GT(part_signed_volumes(inv.input, topo)[0], 0);
  o.strict_orientation = true;
  try {
    (void)run_conversion(in, FieldChoice{}, o);
    ADD_FAILURE() << "strict orientation accepted an inward mesh";
  } catch (const ConvertError& e) {
    EXPECT_EQ(e.kind, ConvertErrorKind::InvalidMesh);
    EXPECT_TRUE(has(e.what(), "connected part 0 faces inward")) << e.what();
  }
  // Two parts, one of them inward: only that one is flipped.
  TriangleMesh two;
  two.positions.resize(2 * t.positions.rows(), 3);
  two.positions << t.positions, (t.positions.rowwise() + Eigen::RowVector3d(0, 0, 5));
  two.triangles.resize(2 * t.triangles.rows(), 3);
  two.triangles << t.triangles, (in.triangles.array() + int(t.positions.rows())).matrix();
  o.strict_orientation = false;
  const Conversion both = run_conversion(two, FieldChoice{}, o);
  EXPECT_EQ(both.result.report.flipped_parts, 1u);
  // (The two-part model's larger diagonal changes the levels a little.)
  EXPECT_NEAR(pam_volume(both.result.pam), 2 * pam_volume(out.result.pam),
              1e-2 * pam_volume(out.result.pam));
}

TEST(Orientation, InwardSharedMeshConvertsFacingOutward) {
#ifdef PAMESH_SHARED_DATA
  const fs::path path = fs::path(PAMESH_SHARED_DATA) / "knight_decimated.off";
#else
  const fs::path path;
#endif
  if (path.empty() || !fs::exists(path))
    GTEST_SKIP() << "the shared test mesh knight_decimated.off is absent";
  const TriangleMesh in = flipped(triangles_from_polygons(read_polygons(path.string())));
  TriangleTopology topo = analyse_triangles(in);
  ASSERT_LT(part_signed_volumes(in, topo)[0], 0);
  const Conversion c = run_conversion(in, FieldChoice{}, ConvertOptions{});
  EXPECT_EQ(c.result.report.flipped_parts, 1u);
  EXPECT_GT(pam_volume(c.result.pam), 0);
  EXPECT_FALSE(validate(c.result.pam));
}

TEST(FaceQuality, FoldsAndJacobians) {
  // A unit square split in two, then the same with one half folded over.
  std::vector<double> flat = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  std::vector<std::uint32_t> sizes = {3, 3}, tris = {0, 1, 2, 0, 2, 3};
  EXPECT_EQ(face_quality(flat, sizes, tris).edges, 1u);
  EXPECT_EQ(face_quality(flat, sizes, tris).folded_edges, 0u);
  std::vector<double> folded = flat;
  folded[9] = 1.5, folded[10] = 0.2, folded[11] = 0.1;  // vertex 3 pulled across the diagonal
  EXPECT_EQ(face_quality(folded, sizes, tris).folded_edges, 1u);
  std::vector<double> bent = flat;
  bent[11] = 1.0;  // a 45° crease is no fold
  EXPECT_EQ(face_quality(bent, sizes, tris).folded_edges, 0u);
  // A square quad has Jacobian 1; a kite with a reflex corner is negative.
  std::vector<std::uint32_t> quad_size = {4}, quad = {0, 1, 2, 3};
  EXPECT_NEAR(face_quality(flat, quad_size, quad).worst_scaled_jacobian, 1.0, 1e-12);
  std::vector<double> dart = {0, 0, 0, 2, 1, 0, 0, 2, 0, 0.5, 1, 0};
  EXPECT_LT(face_quality(dart, quad_size, quad).worst_scaled_jacobian, 0);
  // The conversion reports both on a real conversion.
  ConvertOptions o;
  o.slices = 40;
  const Conversion c = run_conversion(make_creature({4, 32}), FieldChoice{}, o);
  EXPECT_GT(c.result.report.worst_scaled_jacobian, -1.0);
  EXPECT_LE(c.result.report.worst_scaled_jacobian, 1.0);
  const PolygonArrays a = test::arrays_of(c.result.pam);
  // The pipeline measures on the PAM's own edges; the sorted arrays agree.
  const FaceQuality from_arrays = face_quality(a.positions, a.sizes, a.indices);
  EXPECT_EQ(c.result.report.folded_edges, from_arrays.folded_edges);
  EXPECT_EQ(c.result.report.worst_scaled_jacobian, from_arrays.worst_scaled_jacobian);
  EXPECT_EQ(face_quality(c.result.pam).edges, from_arrays.edges);
  // And on a triangle mesh with folds, the adjacency version agrees with the arrays.
  TriangleMesh crumpled = make_creature({2, 24});
  for (Eigen::Index v = 0; v < crumpled.positions.rows(); v += 7) crumpled.positions.row(v) *= 0.7;
  const TriangleTopology topo = analyse_triangles(crumpled);
  std::vector<double> xyz;
  for (Eigen::Index v = 0; v < crumpled.positions.rows(); ++v)
    for (int k = 0; k < 3; ++k) xyz.push_back(crumpled.positions(v, k));
  std::vector<std::uint32_t> tsizes(std::size_t(crumpled.triangles.rows()), 3), tcorners;
  for (Eigen::Index r = 0; r < crumpled.triangles.rows(); ++r)
    for (int k = 0; k < 3; ++k) tcorners.push_back(std::uint32_t(crumpled.triangles(r, k)));
  const std::uint32_t folds = face_quality(xyz, tsizes, tcorners).folded_edges;
  EXPECT_GT(folds, 0u);
  EXPECT_EQ(face_quality(crumpled, topo).folded_edges, folds);
}

}  // namespace
}  // namespace pam

namespace pam {
namespace {

// A UV sphere (rings x segments, a vertex at each pole) whose segments start
// half a step off the x axis, so no neighbour of a pole lies on a line of
// symmetry of x^3 - 3xy^2.
TriangleMesh uv_sphere(int rings, int segments) {
  TriangleMesh t;
  t.positions.resize(2 + rings * segments, 3);
  t.positions.row(0) << 0, 0, 1;
  t.positions.row(1) << 0, 0, -1;
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const double a = std::numbers::pi * (r + 1) / (rings + 1),
                   b = 2 * std::numbers::pi * (s + 0.5) / segments;
      t.positions.row(2 + r * segments + s) << std::sin(a) * std::cos(b), std::sin(a) * std::sin(b),
          std::cos(a);
    }
  t.triangles.resize(2 * segments * rings, 3);
  int row = 0;
  auto id = [&](int r, int s) { return 2 + r * segments + (s % segments); };
  for (int s = 0; s < segments; ++s) {
    t.triangles.row(row++) << 0, id(0, s), id(0, s + 1);
    t.triangles.row(row++) << 1, id(rings - 1, s + 1), id(rings - 1, s);
  }
  for (int r = 0; r + 1 < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      t.triangles.row(row++) << id(r, s), id(r + 1, s), id(r + 1, s + 1);
      t.triangles.row(row++) << id(r, s), id(r + 1, s + 1), id(r, s + 1);
    }
  return t;
}

TEST(DegenerateSaddles, MonkeySaddlesAtVerticesAreSplit) {
  // f = x^3 - 3xy^2 has a monkey saddle at each pole (the link of the pole
  // runs above and below it six times) and three maxima and three minima on
  // the equator; no level can split a saddle of multiplicity 2 at one vertex.
  const TriangleMesh t = uv_sphere(24, 36);
  ASSERT_TRUE(diagnose_triangles(t).ok()) << diagnose_triangles(t).message();
  Eigen::VectorXd f(t.positions.rows());
  for (Eigen::Index v = 0; v < f.size(); ++v) {
    const double x = t.positions(v, 0), y = t.positions(v, 1);
    f[v] = x * x * x - 3 * x * y * y;
  }
  ConvertOptions o;
  o.slices = 40;
  const ConvertResult r = convert_to_pam(t, f, o);
  EXPECT_FALSE(validate(r.pam)) << validate(r.pam).message;
  EXPECT_EQ(long(r.pam.n_vertices()) - long(r.pam.n_edges()) + long(r.pam.n_faces()), 2);
  EXPECT_EQ(r.report.poles, 6u);  // the six extrema on the equator
  EXPECT_LT(r.report.max_distance, 0.03);
}

TEST(DegenerateSaddles, TiedVerticesAreSpreadWithoutPassingANeighbour) {
  const TriangleMesh t = uv_sphere(8, 12);
  const TriangleTopology topo = analyse_triangles(t);
  Eigen::VectorXd f = t.positions.col(2);
  // Two vertices far apart on one ring, at exactly one value.
  const std::uint32_t a = 2 + 3 * 12 + 0, b = 2 + 3 * 12 + 6;
  ASSERT_EQ(f[a], f[b]);
  LevelSets ls;
  ls.vertex_band.assign(std::size_t(f.size()), 0);
  for (Eigen::Index v = 0; v < f.size(); ++v)
    ls.vertex_band[std::size_t(v)] = f[v] < f[a] ? 0 : f[v] > f[a] ? 2 : 1;
  // The whole ring shares that value: every ring vertex is in interval 1.
  std::vector<std::uint32_t> ring;
  for (std::uint32_t v = 0; v < std::uint32_t(f.size()); ++v)
    if (ls.vertex_band[v] == 1) ring.push_back(v);
  ASSERT_EQ(ring.size(), 12u);
  const Eigen::VectorXd before = f;
  ASSERT_TRUE(separate_tied_vertices(t, topo, f, ls, 1));
  std::vector<double> values;
  for (std::uint32_t v : ring) values.push_back(f[v]);
  std::sort(values.begin(), values.end());
  EXPECT_EQ(std::unique(values.begin(), values.end()), values.end()) << "the tie is broken";
  // The gap to the next ring is what bounds the spread: nobody passes a neighbour off the ring.
  for (std::size_t e = 0; e < topo.n_edges(); ++e) {
    const std::uint32_t x = topo.edge_vertex[2 * e], y = topo.edge_vertex[2 * e + 1];
    if ((ls.vertex_band[x] == 1) != (ls.vertex_band[y] == 1)) {
      EXPECT_EQ(before[x] < before[y], f[x] < f[y]) << "edge " << x << "-" << y;
    }
  }
  EXPECT_GT(values.back() - values.front(), 1e-3);  // wide enough for a level between them
  // One vertex alone in its interval that is no multiple saddle: nothing to do.
  ls.vertex_band.assign(std::size_t(f.size()), 0);
  ls.vertex_band[5] = 1;
  Eigen::VectorXd g = t.positions.col(2);
  EXPECT_FALSE(separate_tied_vertices(t, topo, g, ls, 1));
  EXPECT_EQ(g, Eigen::VectorXd(t.positions.col(2)));
}

}  // namespace
}  // namespace pam
