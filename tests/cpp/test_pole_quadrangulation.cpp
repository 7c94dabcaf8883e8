// Tests of pole quadrangulation (§5, Figure 10): a closed manifold polygon
// mesh of the same genus, no vertex above valence 4 where a fan was, the
// predicted number of leftover triangles, new vertices on the old fans, and
// no triangles after one Catmull-Clark step.
#include "convert/auto_constraints.h"
#include "convert/convert_mesh.h"
#include "convert/surface_distance.h"
#include "examples/implicit_creature.h"
#include "mesh/fixtures.h"
#include "process/catmull_clark.h"
#include "process/pole_quadrangulation.h"

#include "test_helpers.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

namespace pam {
namespace {

using test::arrays_of;

struct Counts {
  std::size_t vertices = 0, edges = 0, faces = 0, triangles = 0;
  std::vector<std::size_t> valence;
};

// Counts of a polygon mesh; fails the test unless every edge has exactly
// two faces using it once in each direction (closed, consistently oriented).
Counts check_closed_manifold(const PolygonArrays& a) {
  Counts c;
  c.vertices = a.positions.size() / 3;
  c.faces = a.sizes.size();
  c.valence.assign(c.vertices, 0);
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  std::size_t at = 0;
  for (std::uint32_t s : a.sizes) {
    c.triangles += s == 3;
    for (std::uint32_t j = 0; j < s; ++j) ++directed[{a.indices[at + j], a.indices[at + (j + 1) % s]}];
    at += s;
  }
  for (const auto& [e, n] : directed) {
    EXPECT_EQ(n, 1) << "directed edge " << e.first << "-" << e.second << " used " << n << " times";
    EXPECT_EQ(directed.count({e.second, e.first}), 1u) << "edge " << e.first << "-" << e.second << " has one face";
    if (e.first < e.second) ++c.edges, ++c.valence[e.first], ++c.valence[e.second];
  }
  return c;
}

// The paper's rule gives a triangle per cluster with an even spoke count
// (zero included): clusters of ceil(n/2) and floor(n/2), n = valence - 2.
std::size_t expected_triangles(const Mesh& m) {
  std::size_t t = 0;
  for (std::uint32_t p : m.structure().poles) {
    const std::size_t k = m.poly().valence(VH(int(p)));
    if (k < 5) {
      t += k;  // kept as it is
      continue;
    }
    const std::size_t n = k - 2;
    t += ((n + 1) / 2) % 2 == 0;
    t += (n / 2) % 2 == 0;
  }
  return t;
}

// ... and removes the last spoke of a cluster with an odd count.
std::size_t expected_removed_spokes(const Mesh& m) {
  std::size_t t = 0;
  for (std::uint32_t p : m.structure().poles) {
    const std::size_t k = m.poly().valence(VH(int(p)));
    if (k >= 5) t += ((k - 1) / 2) % 2 + ((k - 2) / 2) % 2;
  }
  return t;
}

void check_quadrangulation(const Mesh& m) {
  const PolygonArrays q = quadrangulate_poles(m);
  const Counts before = check_closed_manifold(arrays_of(m));
  const Counts after = check_closed_manifold(q);
  EXPECT_EQ(long(after.vertices) - long(after.edges) + long(after.faces),
            long(before.vertices) - long(before.edges) + long(before.faces))
      << "Euler characteristic kept";
  EXPECT_EQ(after.triangles, expected_triangles(m));
  // Old vertices keep their ids and positions.
  for (std::size_t i = 0; i < 3 * m.n_vertices(); ++i) ASSERT_EQ(q.positions[i], flat_positions(m)[i]);
  std::size_t removed_spokes = 0;
  std::set<std::uint32_t> replaced;
  for (std::uint32_t p : m.structure().poles)
    if (m.poly().valence(VH(int(p))) >= 5) replaced.insert(p);
  for (std::size_t v = 0; v < after.vertices; ++v) {
    const auto& poles = m.structure().poles;
    if (v >= m.n_vertices() || replaced.count(std::uint32_t(v))) {
      EXPECT_LE(after.valence[v], 4u) << "vertex " << v << " (a former pole or a new vertex)";
    } else if (!std::binary_search(poles.begin(), poles.end(), std::uint32_t(v))) {
      // A ring vertex loses its spoke only where a cluster ends with one
      // spoke left (it is removed); every other vertex keeps its valence.
      EXPECT_LE(after.valence[v], before.valence[v]);
      EXPECT_GE(after.valence[v] + 1, before.valence[v]);
      removed_spokes += before.valence[v] - after.valence[v];
    }
  }
  EXPECT_EQ(removed_spokes, expected_removed_spokes(m));
  // Every new vertex sits on its pole's old fan.
  for (std::size_t v = m.n_vertices(); v < after.vertices; ++v) {
    const Eigen::Vector3d x(q.positions[3 * v], q.positions[3 * v + 1], q.positions[3 * v + 2]);
    double best = INFINITY;
    for (std::uint32_t p : replaced)
      for (FH f : m.poly().vf_range(VH(int(p)))) {
        std::vector<Eigen::Vector3d> c;
        for (VH w : m.poly().fv_range(f)) c.emplace_back(m.point(w)[0], m.point(w)[1], m.point(w)[2]);
        best = std::min(best, (closest_point_on_triangle(x, c[0], c[1], c[2]) - x).norm());
      }
    EXPECT_LT(best, 1e-9) << "new vertex " << v;
  }
  // One Catmull-Clark step: quads only.
  for (std::uint32_t s : catmull_clark(q, 1).mesh.sizes) ASSERT_EQ(s, 4u);
}

TEST(PoleQuadrangulation, CapsulesOfEveryValenceGiveClosedQuadDominantMeshes) {
  for (std::uint32_t spines = 3; spines <= 17; ++spines) {
    SCOPED_TRACE("valence " + std::to_string(spines));
    check_quadrangulation(make_capsule(2, spines));
  }
}

TEST(PoleQuadrangulation, ValenceThreeAndFourPolesAreKept) {
  const Mesh m = make_octahedron();
  const PolygonArrays q = quadrangulate_poles(m);
  const PolygonArrays a = arrays_of(m);
  EXPECT_EQ(q.positions, a.positions);
  EXPECT_EQ(q.sizes.size(), a.sizes.size());
}

TEST(PoleQuadrangulation, JunctionAndConvertedCreature) {
  check_quadrangulation(make_junction(3, 3));
  const TriangleMesh t = make_creature({4, 32});
  const Eigen::VectorXd f = harmonic_field(t, automatic_constraints(find_protrusions(t, analyse_triangles(t))));
  ConvertOptions o;
  o.slices = 40;
  o.report_distance = false;
  const Mesh pam = convert_to_pam(t, f, o).pam;
  check_quadrangulation(pam);
  // Far fewer triangles than the PAM's fans held.
  std::size_t fan_triangles = 0;
  for (FH face : pam.poly().faces()) fan_triangles += pam.poly().valence(face) == 3;
  EXPECT_LE(quadrangulate_poles(pam).sizes.size(), pam.n_faces());
  EXPECT_LE(expected_triangles(pam), 2 * pam.structure().poles.size());
  EXPECT_GT(fan_triangles, 4 * pam.structure().poles.size());
}

}  // namespace
}  // namespace pam
