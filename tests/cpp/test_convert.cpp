// Tests of the triangle mesh -> PAM conversion (§4): the level-set
// embedding and its half-open rule, band topology, the pipeline on generated
// creatures, a torus and two parts, automatic constraints, progress and
// cancel, every bad input, and the shared real meshes (both constraint modes).
#include "convert/auto_constraints.h"
#include "convert/convert_mesh.h"
#include "convert/dual_mesh.h"
#include "convert/front_propagation.h"
#include "convert/level_placement.h"
#include "convert/level_set_embedding.h"
#include "convert/surface_distance.h"
#include "convert/triangle_topology.h"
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

double diagonal_of(const TriangleMesh& t) {
  return (t.positions.colwise().maxCoeff() - t.positions.colwise().minCoeff()).norm();
}

// Euler characteristic V - E + F of a PAM.
long euler(const Mesh& m) { return long(m.n_vertices()) - long(m.n_edges()) + long(m.n_faces()); }

// Leaves of the line skeleton: nodes of degree one.
std::size_t skeleton_leaves(const Mesh& m) {
  const std::vector<std::uint32_t> d = m.structure().skeleton.degrees();
  return std::size_t(std::count(d.begin(), d.end(), 1u));
}

double nearest_pole(const Mesh& m, const Eigen::Vector3d& p) {
  double best = INFINITY;
  for (std::uint32_t v : m.structure().poles) {
    const auto& q = m.point(VH(int(v)));
    best = std::min(best, (Eigen::Vector3d(q[0], q[1], q[2]) - p).norm());
  }
  return best;
}

std::uint32_t nearest_vertex(const TriangleMesh& t, const Eigen::Vector3d& p) {
  Eigen::Index best = 0;
  (t.positions.rowwise() - p.transpose()).rowwise().squaredNorm().minCoeff(&best);
  return std::uint32_t(best);
}

Eigen::VectorXd automatic_field(const TriangleMesh& t) {
  return harmonic_field(t, automatic_constraints(find_protrusions(t, analyse_triangles(t))));
}

// A torus (major radius 1, minor 0.35) in the xy plane, nu x nv quads split in two.
TriangleMesh torus(int nu, int nv) {
  TriangleMesh t;
  t.positions.resize(nu * nv, 3);
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * std::numbers::pi * i / nu, v = 2 * std::numbers::pi * j / nv;
      t.positions.row(i * nv + j) << (1 + 0.35 * std::cos(v)) * std::cos(u), (1 + 0.35 * std::cos(v)) * std::sin(u),
          0.35 * std::sin(v);
    }
  t.triangles.resize(2 * nu * nv, 3);
  int row = 0;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const int a = i * nv + j, b = ((i + 1) % nu) * nv + j, c = ((i + 1) % nu) * nv + (j + 1) % nv,
                d = i * nv + (j + 1) % nv;
      t.triangles.row(row++) << a, b, c;
      t.triangles.row(row++) << a, c, d;
    }
  return t;
}

TriangleMesh concatenate(const TriangleMesh& a, const TriangleMesh& b, const Eigen::Vector3d& shift) {
  TriangleMesh t;
  t.positions.resize(a.positions.rows() + b.positions.rows(), 3);
  t.positions << a.positions, b.positions.rowwise() + shift.transpose();
  t.triangles.resize(a.triangles.rows() + b.triangles.rows(), 3);
  t.triangles << a.triangles, (b.triangles.array() + int(a.positions.rows())).matrix();
  return t;
}

ConvertOptions quick(std::uint32_t slices = 60) {
  ConvertOptions o;
  o.slices = slices;
  return o;
}

// --- level-set embedding --------------------------------------------------

TEST(LevelSetEmbedding, HalfOpenRuleKeepsVerticesOffTheCurves) {
  // Field = the vertex's z rounded to a multiple of 0.1 and levels exactly
  // on those values: every level passes through vertices, yet no cut point
  // may coincide with one and every curve must close.
  const TriangleMesh t = make_creature({2, 24});
  Eigen::VectorXd f(t.positions.rows());
  for (Eigen::Index v = 0; v < f.size(); ++v) f[v] = std::round(t.positions(v, 0) * 10) / 10;
  std::vector<double> levels;
  for (double c = -1.5; c <= 1.5; c += 0.1) levels.push_back(std::round(c * 10) / 10);
  const TriangleTopology topo = analyse_triangles(t);
  const LevelSets ls = embed_level_sets(t, topo, f, levels);
  ASSERT_GT(ls.cut_point.size(), 100u);
  for (std::size_t c = 0; c < ls.cut_point.size(); ++c) {
    const Eigen::Index v = nearest_vertex(t, ls.cut_point[c]);
    EXPECT_GT((t.positions.row(v).transpose() - ls.cut_point[c]).norm(), 0) << "cut " << c << " lies on vertex " << v;
    // Every cut's successor is on the same level: curves are closed loops of one level.
    EXPECT_EQ(ls.cut_level[ls.cut_next[c]], ls.cut_level[c]);
  }
  std::size_t in_curves = 0;
  for (std::uint32_t s : ls.curve_size) in_curves += s;
  EXPECT_EQ(in_curves, ls.cut_point.size());
  // The bands tile the surface: their Euler characteristics sum to the
  // sphere's 2 (each curve is a circle, of characteristic 0).
  int chi = 0;
  for (const LevelBand& b : ls.bands) chi += b.euler;
  EXPECT_EQ(chi, 2);
  // Each curve borders two different bands, on levels l (below) and l+1 (above).
  for (std::size_t c = 0; c < ls.curve_first.size(); ++c) {
    EXPECT_EQ(ls.bands[ls.curve_below[c]].index, ls.curve_level[c]);
    EXPECT_EQ(ls.bands[ls.curve_above[c]].index, ls.curve_level[c] + 1);
  }
}

TEST(LevelSetEmbedding, TorusBandsRevealTheHandle) {
  // A height field across the torus's plane: two saddles. With one level
  // between them the band holding both saddles is a torus with two holes
  // (genus 1), which the pipeline must split.
  const TriangleMesh t = torus(48, 24);
  const Eigen::VectorXd f = coordinate_field(t, {1, 0, 0});
  const LevelSets ls = embed_level_sets(t, analyse_triangles(t), f, {-0.9, 0.9});
  bool handle = false;
  for (const LevelBand& b : ls.bands) handle |= b.genus() == 1 && b.curves.size() == 2;
  EXPECT_TRUE(handle);
}

// --- the dual ---------------------------------------------------------------

// The refit's partial dual: placing some rib vertices, then the rest with
// place_rib_vertices, gives the polygons of one full dual bit for bit.
TEST(DualMesh, PartialPlacementCompletesToTheFullDual) {
  const TriangleMesh t = make_creature({0, 32});
  const TriangleTopology topo = analyse_triangles(t);
  const Eigen::VectorXd f = coordinate_field(t, {1, 0, 0});
  const LevelSets ls = embed_level_sets(t, topo, f, place_levels(t, f, 24, LevelSpacing::Surface));
  FrontOptions fo;
  fo.target_edge = 0.05;
  const Front front = propagate_front(ls, fo);
  const TriangleIndex index(t);
  const PolygonArrays full = dual_mesh(t, f, index, front);
  ASSERT_GT(front.rib_pole.size(), 100u);
  std::vector<bool> placed(front.rib_pole.size(), false);
  for (std::size_t r = 0; r < placed.size(); r += 3) placed[r] = true;
  PolygonArrays part = dual_mesh(t, f, index, front, nullptr, &placed);
  EXPECT_EQ(part.sizes, full.sizes);
  EXPECT_EQ(part.indices, full.indices);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < full.positions.size(); ++i) differ += part.positions[i] != full.positions[i];
  EXPECT_GT(differ, 0u);  // the rest is not placed yet
  place_rib_vertices(t, f, index, front, placed, part);
  EXPECT_EQ(part.positions, full.positions);
}

// --- the pipeline on generated shapes --------------------------------------

class CreatureConversion : public ::testing::TestWithParam<std::uint32_t> {};

TEST_P(CreatureConversion, AutomaticModeGivesOnePolePerProtrusion) {
  const std::uint32_t legs = GetParam();
  const CreatureOptions co{legs, 40};
  const TriangleMesh t = make_creature(co);
  const double diag = diagonal_of(t);
  ConvertOptions o = quick(80);
  const ConvertResult r = convert_to_pam(t, automatic_field(t), o);
  EXPECT_FALSE(validate(r.pam)) << validate(r.pam).message;
  EXPECT_EQ(euler(r.pam), 2);
  EXPECT_EQ(r.report.genus, 0u);
  EXPECT_EQ(r.report.components, 1u);
  EXPECT_EQ(r.report.poles, legs + 2);
  EXPECT_EQ(skeleton_leaves(r.pam), legs + 2);
  for (const Eigen::Vector3d& tip : creature_tips(co)) EXPECT_LT(nearest_pole(r.pam, tip), 0.05 * diag);
  EXPECT_LT(r.report.max_distance, 0.02);
  EXPECT_LT(r.report.rms_distance, 0.005);
  EXPECT_EQ(r.report.faces, r.pam.n_faces());
  EXPECT_EQ(r.report.quads + r.report.triangles, r.report.faces);
}

INSTANTIATE_TEST_SUITE_P(Legs, CreatureConversion, ::testing::Values(0u, 2u, 3u, 4u, 6u));

TEST(Convert, TorusKeepsItsHandle) {
  const TriangleMesh t = torus(64, 24);
  for (const Eigen::Vector3d& axis : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(1, 1, 0.2)}) {
    const ConvertResult r = convert_to_pam(t, coordinate_field(t, axis), quick(40));
    EXPECT_FALSE(validate(r.pam));
    EXPECT_EQ(euler(r.pam), 0) << "the PAM of a torus must have genus 1";
    EXPECT_EQ(r.report.genus, 1u);
    EXPECT_EQ(r.report.poles, 2u);  // the field's minimum and maximum
  }
}

TEST(Convert, TinySlicesStillFindTheHandle) {
  // Only three levels: the handle lies entirely between two of them (§8);
  // the embedding inserts levels until every band is a disc, cylinder or
  // pair of pants, so the genus survives.
  const TriangleMesh t = torus(64, 24);
  ConvertOptions o = quick(3);
  o.fit_tolerance = 0;
  const ConvertResult r = convert_to_pam(t, coordinate_field(t, {1, 0, 0}), o);
  EXPECT_EQ(euler(r.pam), 0);
  EXPECT_GT(r.report.inserted_levels, 0u);
}

// A cube [-1,1]^3 with every face an n x n grid of quads split in two.
TriangleMesh grid_cube(int n) {
  std::vector<Eigen::Vector3d> p;
  std::map<std::array<int, 3>, int> id;
  std::vector<std::array<int, 3>> tris;
  auto vertex = [&](std::array<int, 3> g) {
    auto [it, added] = id.emplace(g, int(p.size()));
    if (added) p.push_back(Eigen::Vector3d(g[0], g[1], g[2]) * (2.0 / n) - Eigen::Vector3d::Ones());
    return it->second;
  };
  for (int axis = 0; axis < 3; ++axis)
    for (int side : {0, n}) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          std::array<int, 3> g[4];
          const int du[4] = {0, 1, 1, 0}, dv[4] = {0, 0, 1, 1};
          for (int k = 0; k < 4; ++k) g[k][axis] = side, g[k][u] = i + du[k], g[k][v] = j + dv[k];
          int q[4];
          for (int k = 0; k < 4; ++k) q[k] = vertex(g[k]);
          // Outward: counter-clockwise in (u, v) on the far side, clockwise on the near one.
          if (side == n) tris.push_back({q[0], q[1], q[2]}), tris.push_back({q[0], q[2], q[3]});
          else tris.push_back({q[0], q[2], q[1]}), tris.push_back({q[0], q[3], q[2]});
        }
    }
  TriangleMesh t;
  t.positions.resize(Eigen::Index(p.size()), 3);
  for (std::size_t i = 0; i < p.size(); ++i) t.positions.row(Eigen::Index(i)) = p[i].transpose();
  t.triangles.resize(Eigen::Index(tris.size()), 3);
  for (std::size_t i = 0; i < tris.size(); ++i) t.triangles.row(Eigen::Index(i)) << tris[i][0], tris[i][1], tris[i][2];
  return t;
}

TEST(Convert, FlatRegionsOfACoordinateFieldGiveOnePoleEach) {
  // Height along z on a cube: the top and bottom faces are plateaus of
  // hundreds of equal values. Ties are broken below the smallest gap, so
  // each plateau holds one extremum and becomes one pole.
  const TriangleMesh t = grid_cube(12);
  ASSERT_NO_THROW(analyse_triangles(t));
  const ConvertResult r = convert_to_pam(t, coordinate_field(t, {0, 0, 1}), quick(30));
  EXPECT_FALSE(validate(r.pam));
  EXPECT_EQ(euler(r.pam), 2);
  EXPECT_EQ(r.report.poles, 2u);
}

TEST(Convert, SeveralPartsConvertSeparately) {
  const TriangleMesh a = make_creature({4, 32}), b = make_creature({2, 32});
  const TriangleMesh t = concatenate(a, b, {0, 0, 4});
  const ConvertResult r = convert_to_pam(t, automatic_field(t), quick(50));
  EXPECT_FALSE(validate(r.pam));
  EXPECT_EQ(r.report.components, 2u);
  EXPECT_EQ(euler(r.pam), 4);
  EXPECT_EQ(r.report.poles, 6u + 4u);
}

TEST(Convert, UniformSamplingAndFieldSpacingAreValidToo) {
  const TriangleMesh t = make_creature({4, 32});
  const Eigen::VectorXd f = automatic_field(t);
  ConvertOptions o = quick(50);
  o.adaptive_sampling = false;
  o.spacing = LevelSpacing::Field;
  const ConvertResult r = convert_to_pam(t, f, o);
  EXPECT_FALSE(validate(r.pam));
  EXPECT_EQ(r.report.poles, 6u);
  // The paper's control: samples on the middle level set the resolution.
  ConvertOptions few = quick(50), many = quick(50);
  few.zero_level_samples = 12;
  many.zero_level_samples = 48;
  EXPECT_LT(convert_to_pam(t, f, few).report.faces, convert_to_pam(t, f, many).report.faces);
}

TEST(Convert, ProgressReportsStagesInOrderAndCancelLeavesNothing) {
  const TriangleMesh t = make_creature({2, 24});
  const Eigen::VectorXd f = automatic_field(t);
  ConvertOptions o = quick(30);
  int last_stage = -1;
  bool fractions_ok = true;
  o.progress = [&](ConvertStage s, double x) {
    EXPECT_GE(int(s), last_stage);
    last_stage = int(s);
    fractions_ok &= x >= 0 && x <= 1;
    return true;
  };
  convert_to_pam(t, f, o);
  EXPECT_EQ(last_stage, int(ConvertStage::Report));
  EXPECT_TRUE(fractions_ok);
  o.progress = [](ConvertStage s, double) { return s != ConvertStage::Dual; };
  try {
    convert_to_pam(t, f, o);
    FAIL() << "not cancelled";
  } catch (const ConvertError& e) {
    EXPECT_EQ(e.kind, ConvertErrorKind::Cancelled);
  }
}

// --- automatic constraints --------------------------------------------------

TEST(AutoConstraints, OneTipPerLimbAndARoot) {
  for (std::uint32_t legs : {0u, 4u, 8u}) {
    const CreatureOptions co{legs, 32};
    const TriangleMesh t = make_creature(co);
    const Protrusions p = find_protrusions(t, analyse_triangles(t));
    ASSERT_EQ(p.roots.size(), 1u);
    EXPECT_EQ(p.tips.size() + 1, legs + 2) << legs << " legs";
    // Root and tips are the creature's extremities.
    std::vector<std::uint32_t> all = p.tips;
    all.push_back(p.roots[0]);
    for (std::uint32_t v : all) {
      double best = INFINITY;
      for (const Eigen::Vector3d& tip : creature_tips(co)) best = std::min(best, (t.positions.row(v).transpose() - tip).norm());
      EXPECT_LT(best, 0.05 * diagonal_of(t));
    }
  }
}

// --- bad input ----------------------------------------------------------------

void expect_error(const TriangleMesh& t, const Eigen::VectorXd& f, ConvertErrorKind kind, const std::string& words) {
  try {
    convert_to_pam(t, f, quick(20));
    ADD_FAILURE() << "accepted; expected an error mentioning '" << words << "'";
  } catch (const ConvertError& e) {
    EXPECT_EQ(int(e.kind), int(kind)) << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TriangleMesh octahedron() {
  TriangleMesh t;
  t.positions.resize(6, 3);
  t.positions << 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1;
  t.triangles.resize(8, 3);
  t.triangles << 0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5;
  return t;
}

Eigen::VectorXd height(const TriangleMesh& t) { return t.positions.col(2); }

TEST(ConvertBadInput, EachProblemIsNamed) {
  const TriangleMesh good = octahedron();
  {  // open boundary
    TriangleMesh t = good;
    t.triangles.conservativeResize(7, 3);
    expect_error(t, height(t), ConvertErrorKind::InvalidMesh, "open");
  }
  {  // non-manifold edge: a third triangle on edge 0-2
    TriangleMesh t = good;
    t.positions.conservativeResize(7, 3);
    t.positions.row(6) << 0.5, 0.5, 0.5;
    t.triangles.conservativeResize(9, 3);
    t.triangles.row(8) << 0, 2, 6;
    expect_error(t, height(t), ConvertErrorKind::InvalidMesh, "edge");
  }
  {  // non-manifold vertex: two octahedra sharing one vertex
    TriangleMesh b = good;
    b.positions.col(0).array() += 2;  // vertex 1 of b lands on vertex 0 of a
    TriangleMesh t = concatenate(good, b, Eigen::Vector3d::Zero());
    for (Eigen::Index r = 0; r < t.triangles.rows(); ++r)
      for (int c = 0; c < 3; ++c)
        if (t.triangles(r, c) == 6 + 1) t.triangles(r, c) = 0;
    expect_error(t, height(t), ConvertErrorKind::InvalidMesh, "vertex");
  }
  {  // zero-area face: a vertex moved onto the segment of two others
    TriangleMesh t = good;
    t.positions.row(4) << 0.5, 0.5, 0;
    expect_error(t, height(t), ConvertErrorKind::InvalidMesh, "zero area");
  }
  {  // duplicate face: two triangles on the same three vertices (a closed pillow)
    TriangleMesh t;
    t.positions.resize(3, 3);
    t.positions << 0, 0, 0, 1, 0, 0, 0, 1, 0;
    t.triangles.resize(2, 3);
    t.triangles << 0, 1, 2, 0, 2, 1;
    expect_error(t, height(t), ConvertErrorKind::InvalidMesh, "duplicate");
  }
  {  // NaN coordinate
    TriangleMesh t = good;
    t.positions(3, 1) = NAN;
    expect_error(t, Eigen::VectorXd::Zero(6), ConvertErrorKind::NonFinite, "vertex 3");
  }
  // Field problems.
  expect_error(good, Eigen::VectorXd::Zero(5), ConvertErrorKind::InvalidArgument, "5 values for 6 vertices");
  Eigen::VectorXd nan_field = height(good);
  nan_field[2] = NAN;
  expect_error(good, nan_field, ConvertErrorKind::NonFinite, "vertex 2");
  expect_error(good, Eigen::VectorXd::Constant(6, 3.0), ConvertErrorKind::InvalidArgument, "constant");
}

TEST(ConvertBadInput, ConstraintProblemsAreNamed) {
  const TriangleMesh t = make_creature({2, 24});
  FieldConstraints conflicting;
  conflicting.vertices = {{0, 0.0}, {0, 1.0}, {5, 1.0}};
  EXPECT_THROW(
      {
        try {
          harmonic_field(t, conflicting);
        } catch (const FieldError& e) {
          EXPECT_NE(std::string(e.what()).find("two values"), std::string::npos) << e.what();
          throw;
        }
      },
      FieldError);
  EXPECT_THROW(harmonic_field(t, FieldConstraints{}), FieldError);  // missing
  FieldConstraints one_value;
  one_value.vertices = {{0, 1.0}, {9, 1.0}};
  EXPECT_THROW(harmonic_field(t, one_value), FieldError);
  // A part without constraints.
  const TriangleMesh two = concatenate(t, t, {0, 0, 5});
  FieldConstraints first_only;
  first_only.vertices = {{0, 0.0}, {9, 1.0}};
  EXPECT_THROW(harmonic_field(two, first_only), FieldError);
}

TEST(ConvertBadInput, BadOptions) {
  const TriangleMesh t = octahedron();
  ConvertOptions o = quick();
  o.slices = 1;
  EXPECT_THROW(convert_to_pam(t, height(t), o), ConvertError);
  o = quick();
  o.target_edge = -1;
  EXPECT_THROW(convert_to_pam(t, height(t), o), ConvertError);
}

// --- the shared real meshes ---------------------------------------------------

struct RealMesh {
  const char* file;
  std::uint32_t genus;
  // Hand-picked tips (model coordinates, read off the shapes): the first
  // gets 0, the others 1.
  std::vector<Eigen::Vector3d> tips;
};

const std::vector<RealMesh>& real_meshes() {
  static const std::vector<RealMesh> meshes = {
      {"arm_libigl.obj", 0, {{-0.894, 0.186, -0.040}, {0.893, -0.314, 0.044}}},
      {"armadillo_29170_odedstein.obj",
       0,
       {{0.343, 0.235, 0.378}, {-0.379, 0.325, 0.282}, {0.023, -0.272, -0.364}, {-0.205, -0.567, -0.082}, {0.326, -0.567, 0.043}}},
      {"bunny_6966_libigl.off", 0, {{-0.011, 0.182, -0.028}, {0.013, 0.035, -0.020}, {-0.080, 0.136, 0.050}, {-0.067, 0.180, -0.060}}},
      {"fertility_libigl.off",
       4,
       {{-59.044, 63.316, 1.566}, {64.807, -40.292, -6.590}, {-17.770, 15.422, 35.040}, {-20.178, 14.484, -35.419}}},
      {"hand_closed_smpl.obj",
       0,
       {{-0.077, 0.009, 0.029}, {0.181, 0.845, 0.057}, {-0.402, 0.544, 0.143}, {-0.136, 0.892, 0.055}, {0.314, 0.664, 0.106},
        {0.043, 0.937, 0.035}}},
      {"human_man_smpl.obj",
       0,
       {{0.026, 1.788, 0.008}, {-0.918, 1.441, -0.060}, {0.920, 1.440, -0.061}, {-0.077, 0.001, 0.176}, {0.068, 0.005, 0.175}}},
      {"knight_decimated.off",
       0,
       {{0.720, 0.828, 0.463}, {0.383, 0.061, 0.588}, {0.524, 0.948, 0.560}, {0.270, 0.331, 0.450}, {0.616, 0.060, 0.594},
        {0.717, 0.327, 0.479}}},
      {"koala_low.obj",
       0,
       {{0.998, -1.376, 1.951}, {-1.246, 3.501, 3.513}, {-0.879, -1.372, -3.181}, {-0.898, -1.372, 1.562}, {1.051, -1.372, -3.065}}},
      {"maxplanck_head_10540_libigl.obj", 0, {{48.993, -190.129, 106.835}, {14.720, 142.986, 83.453}}},
      {"penguin.obj",
       0,
       {{-0.803, -0.754, -0.001}, {0.055, 1.303, 0.148}, {0.589, -1.555, 0.497}, {0.842, -0.710, -0.054}, {-0.556, -1.553, 0.312}}},
      {"spot_triangulated.obj", 0, {{0.126, -0.664, 0.877}, {-0.197, 0.928, -0.312}, {0.227, -0.725, 0.093}, {-0.227, -0.725, 0.093}}},
  };
  return meshes;
}

using test::shared_data;

void check_real_conversion(const TriangleMesh& t, const RealMesh& m, const Eigen::VectorXd& f, const char* mode) {
  SCOPED_TRACE(std::string(m.file) + ", " + mode);
  ConvertOptions o;
  o.slices = 150;
  const ConvertResult r = convert_to_pam(t, f, o);
  EXPECT_FALSE(validate(r.pam)) << validate(r.pam).message;
  EXPECT_EQ(r.report.genus, m.genus);
  EXPECT_EQ(euler(r.pam), 2 - 2 * long(m.genus)) << "the PAM's genus differs from the input's";
  EXPECT_EQ(r.report.components, 1u);
  EXPECT_LT(r.report.max_distance, 0.02);
  EXPECT_LT(r.report.rms_distance, 0.005);
}

TEST(ConvertSharedData, EveryMeshInBothModes) {
  const fs::path data = shared_data();
  if (data.empty() || !fs::is_directory(data)) GTEST_SKIP() << "the shared test meshes are absent (" << data.string() << ")";
  std::size_t converted = 0;
  for (const RealMesh& m : real_meshes()) {
    const fs::path path = data / m.file;
    if (!fs::exists(path)) continue;
    const TriangleMesh t = triangles_from_polygons(read_polygons(path.string()));
    check_real_conversion(t, m, automatic_field(t), "automatic");
    FieldConstraints c;
    for (std::size_t i = 0; i < m.tips.size(); ++i) c.vertices.emplace_back(nearest_vertex(t, m.tips[i]), i == 0 ? 0.0 : 1.0);
    check_real_conversion(t, m, harmonic_field(t, c), "hand-given tips");
    ++converted;
  }
  if (converted == 0) GTEST_SKIP() << "none of the expected meshes is in " << data.string();
}

// A coordinate field along each axis converts every shared mesh (degenerate
// saddles of a height field included).
TEST(ConvertSharedData, CoordinateFieldAlongEveryAxis) {
  const fs::path data = shared_data();
  if (data.empty() || !fs::is_directory(data)) GTEST_SKIP() << "the shared test meshes are absent (" << data.string() << ")";
  std::size_t converted = 0;
  for (const RealMesh& m : real_meshes()) {
    const fs::path path = data / m.file;
    if (!fs::exists(path)) continue;
    const TriangleMesh t = triangles_from_polygons(read_polygons(path.string()));
    for (int axis = 0; axis < 3; ++axis) {
      SCOPED_TRACE(std::string(m.file) + ", axis " + std::to_string(axis));
      ConvertOptions o;
      o.report_distance = false;
      try {
        const ConvertResult r = convert_to_pam(t, coordinate_field(t, Eigen::Vector3d::Unit(axis)), o);
        EXPECT_FALSE(validate(r.pam)) << validate(r.pam).message;
        EXPECT_EQ(euler(r.pam), 2 - 2 * long(m.genus));
      } catch (const ConvertError& e) {
        ADD_FAILURE() << e.what();
      }
    }
    ++converted;
  }
  if (converted == 0) GTEST_SKIP() << "none of the expected meshes is in " << data.string();
}

TEST(ConvertSharedData, AutomaticPolesAtFingertipsHeadHandsAndFeet) {
  const fs::path data = shared_data();
  if (data.empty() || !fs::is_directory(data)) GTEST_SKIP() << "the shared test meshes are absent";
  std::size_t checked = 0;
  for (const RealMesh& m : real_meshes()) {
    const std::string name = m.file;
    if (name != "hand_closed_smpl.obj" && name != "human_man_smpl.obj") continue;
    const fs::path path = data / m.file;
    if (!fs::exists(path)) continue;
    SCOPED_TRACE(name);
    const TriangleMesh t = triangles_from_polygons(read_polygons(path.string()));
    ConvertOptions o;
    o.slices = 150;
    o.report_distance = false;
    const ConvertResult r = convert_to_pam(t, automatic_field(t), o);
    // The hand: the five fingertips (all tips but the wrist, listed first);
    // the man: head, hands and feet (all five tips).
    const std::size_t first = name == "hand_closed_smpl.obj" ? 1 : 0;
    for (std::size_t i = first; i < m.tips.size(); ++i)
      EXPECT_LT(nearest_pole(r.pam, m.tips[i]), 0.05 * diagonal_of(t)) << "tip " << i;
    // One leaf per protrusion; the man's thumbs stand out of his hands and
    // are protrusions of their own (the tip finder gives them a pole each).
    const std::size_t thumbs = name == "human_man_smpl.obj" ? 2 : 0;
    EXPECT_EQ(skeleton_leaves(r.pam), m.tips.size() + thumbs) << "one leaf per protrusion";
    ++checked;
  }
  if (checked == 0) GTEST_SKIP() << "hand_closed_smpl.obj and human_man_smpl.obj are absent";
}

}  // namespace
}  // namespace pam
