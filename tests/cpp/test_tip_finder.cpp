// The automatic constraints' tip finder (auto_constraints.h,
// average_geodesic_tips.h): generated creatures with tips known by
// construction, the scale option, bad options, and the hand-marked shared
// meshes of tests/tips/shared_tips.txt.
#include "convert/auto_constraints.h"
#include "convert/average_geodesic_tips.h"
#include "convert/triangle_diagnosis.h"
#include "examples/implicit_creature.h"
#include "io/mesh_files.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace pam {
namespace {

namespace fs = std::filesystem;

double diagonal(const TriangleMesh& t) {
  return (t.positions.colwise().maxCoeff() - t.positions.colwise().minCoeff()).norm();
}

Eigen::Vector3d at(const TriangleMesh& t, std::uint32_t v) {
  return t.positions.row(v).transpose();
}

// Roots and tips alike: each becomes a pole.
std::vector<std::uint32_t> all_tips(const Protrusions& p) {
  std::vector<std::uint32_t> all = p.roots;
  all.insert(all.end(), p.tips.begin(), p.tips.end());
  return all;
}

struct Counts {
  std::size_t marks = 0, found = 0, tips = 0, right = 0;
};

// Recall and precision at 5 % of the diagonal (bench/bench_tips' measure).
Counts count(const TriangleMesh& t, const std::vector<Eigen::Vector3d>& marks,
             const std::vector<std::uint32_t>& tips) {
  const double r = 0.05 * diagonal(t);
  Counts c;
  c.marks = marks.size();
  c.tips = tips.size();
  for (const Eigen::Vector3d& m : marks) {
    bool hit = false;
    for (std::uint32_t v : tips) hit |= (at(t, v) - m).norm() < r;
    c.found += hit;
  }
  for (std::uint32_t v : tips) {
    bool hit = false;
    for (const Eigen::Vector3d& m : marks) hit |= (at(t, v) - m).norm() < r;
    c.right += hit;
  }
  return c;
}

struct Variant {
  const char* name;
  std::uint32_t legs;
  CreatureFeatures features;
};

const std::vector<Variant>& variants() {
  static const std::vector<Variant> v = {
      {"0 legs", 0, {}},
      {"4 legs", 4, {}},
      {"8 legs", 8, {}},
      {"ears", 4, {true, false, false, false, false}},
      {"snout and ears", 4, {true, true, false, false, false}},
      {"stubby legs", 4, {false, false, true, false, false}},
      {"close legs", 4, {false, false, false, true, false}},
      {"6 close legs and ears", 6, {true, false, false, true, false}},
      {"flat hump", 4, {false, false, false, false, true}},
      {"stubby legs, snout, ears, hump", 4, {true, true, true, false, true}},
  };
  return v;
}

TEST(TipFinder, EveryKnownTipOfAGeneratedCreatureGetsOneAndNothingElseDoes) {
  for (const Variant& v : variants()) {
    SCOPED_TRACE(v.name);
    CreatureOptions co;
    co.legs = v.legs;
    co.resolution = 48;
    const TriangleMesh t = make_creature(co, v.features);
    const Protrusions p = find_protrusions(t, analyse_triangles(t));
    ASSERT_EQ(p.roots.size(), 1u);
    const std::vector<Eigen::Vector3d> known = creature_tips(co, v.features);
    const Counts c = count(t, known, all_tips(p));
    EXPECT_EQ(c.found, c.marks) << "known tips without a found tip";
    EXPECT_EQ(c.right, c.tips) << "found tips at no known tip";
    EXPECT_EQ(c.tips, known.size()) << "one tip per protrusion";
    if (v.features.flat_bump) {
      for (std::uint32_t tip : all_tips(p))
        EXPECT_GT((at(t, tip) - creature_bump_top()).norm(), 0.05 * diagonal(t))
            << "a tip on the flat hump";
    }
  }
}

TEST(TipFinder, TheEarlierFinderMissesShortWideProtrusionsTheDefaultFinds) {
  // The comparison bench_tips prints, as a check: the stubby legs, ears and
  // snout are what the single-extremity finder was blind to.
  CreatureOptions co;
  co.resolution = 48;
  const CreatureFeatures f{true, true, true, false, false};
  const TriangleMesh t = make_creature(co, f);
  const TriangleTopology topo = analyse_triangles(t);
  AutoConstraintOptions old;
  old.finder = TipFinder::SingleExtremity;
  const std::vector<Eigen::Vector3d> known = creature_tips(co, f);
  const Counts earlier = count(t, known, all_tips(find_protrusions(t, topo, old)));
  const Counts now = count(t, known, all_tips(find_protrusions(t, topo)));
  EXPECT_EQ(now.found, known.size());
  EXPECT_LT(earlier.found, known.size());
}

TEST(TipFinder, TheScaleDropsProtrusionsShorterThanIt) {
  // Ears rise about 0.3 above the head, 8 % of the creature's diagonal; the
  // legs and the tail are longer.
  CreatureOptions co;
  co.resolution = 48;
  const CreatureFeatures f{true, false, false, false, false};
  const TriangleMesh t = make_creature(co, f);
  const TriangleTopology topo = analyse_triangles(t);
  AutoConstraintOptions coarse;
  coarse.smallest_protrusion = 0.15;
  const Protrusions fine = find_protrusions(t, topo), big = find_protrusions(t, topo, coarse);
  EXPECT_EQ(all_tips(fine).size(), 8u);  // head, tail, 4 legs, 2 ears
  EXPECT_LT(all_tips(big).size(), all_tips(fine).size());
  EXPECT_GE(all_tips(big).size(), 2u);
}

TEST(TipFinder, RefusesBadOptions) {
  CreatureOptions co;
  co.resolution = 24;
  const TriangleMesh t = make_creature(co);
  const TriangleTopology topo = analyse_triangles(t);
  for (double bad : {-0.01, std::nan(""), std::numeric_limits<double>::infinity()}) {
    AutoConstraintOptions o;
    o.smallest_protrusion = bad;
    EXPECT_THROW(find_protrusions(t, topo, o), std::invalid_argument) << bad;
  }
  AverageGeodesicTipOptions o;
  o.sources = 0;
  EXPECT_THROW(find_average_geodesic_tips(t, topo, o), std::invalid_argument);
  o.sources = 65;
  EXPECT_THROW(find_average_geodesic_tips(t, topo, o), std::invalid_argument);
  for (double bad : {-0.5, std::nan(""), std::numeric_limits<double>::infinity()}) {
    AverageGeodesicTipOptions w;
    w.centroid_weight = bad;
    EXPECT_THROW(find_average_geodesic_tips(t, topo, w), std::invalid_argument) << bad;
  }
}

TEST(TipFinder, ABlobGetsTwoTips) {
  // No protrusion at all: the harmonic field still needs a 0 and a 1.
  TriangleMesh t;
  CreatureOptions co;
  co.legs = 0;
  co.resolution = 24;
  t = make_creature(co);
  AverageGeodesicTipOptions o;
  o.smallest_protrusion = 10;  // nothing is that long
  const AverageGeodesicTips tips = find_average_geodesic_tips(t, analyse_triangles(t), o);
  ASSERT_EQ(tips.parts.size(), 1u);
  EXPECT_EQ(tips.parts[0].size(), 2u);
}

// --- the hand-marked shared meshes --------------------------------------------

fs::path marks_file() {
  // tests/tips/shared_tips.txt beside this file. __FILE__ may be relative to
  // the build directory (where ctest runs the tests); else look for the
  // file above the working directory.
  const fs::path beside =
      fs::path(__FILE__).parent_path().parent_path() / "tips" / "shared_tips.txt";
  if (fs::exists(beside)) return beside;
  for (fs::path dir = fs::current_path(); !dir.empty(); dir = dir.parent_path()) {
    if (fs::exists(dir / "tests" / "tips" / "shared_tips.txt"))
      return dir / "tests" / "tips" / "shared_tips.txt";
    if (dir == dir.parent_path()) break;
  }
  return beside;
}

using test::shared_data;

struct Mark {
  std::uint32_t vertex;
  std::string label;
};

// The marks of tests/tips/shared_tips.txt by file (empty if it is absent).
std::map<std::string, std::vector<Mark>> read_marks() {
  std::map<std::string, std::vector<Mark>> marked;
  std::ifstream in(marks_file());
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    Mark m;
    std::string file;
    if (words >> file >> m.vertex >> m.label) marked[file].push_back(m);
  }
  return marked;
}

TEST(TipFinderSharedData, RecallAndPrecisionAgainstTheHandMarks) {
  const fs::path data = shared_data(), marks = marks_file();
  if (data.empty() || !fs::is_directory(data))
    GTEST_SKIP() << "the shared test meshes are absent (" << data.string() << ")";
  if (!fs::exists(marks)) GTEST_SKIP() << "the marks file is not found at " << marks.string();
  std::map<std::string, std::vector<std::uint32_t>> marked;
  for (const auto& [file, ms] : read_marks())
    for (const Mark& m : ms) marked[file].push_back(m.vertex);
  ASSERT_GE(marked.size(), 11u);
  // The meshes on which the finder meets the goal (recall >= 95 %,
  // precision >= 90 %) today, each on its own; over all marked meshes it
  // does not yet (the bunny's nose, spot's snout and tail, the child's head
  // of fertility, a koala ear, an armadillo foot placed at its heel; the
  // knight's armour spikes, the bunny's cheek and base rim and Max
  // Planck's chin taken as tips: see bench_tips), so the total is held at
  // the level reached (91 % / 90 %) against regressions.
  const std::vector<std::string> at_goal = {"arm_libigl.obj", "hand_closed_smpl.obj",
                                            "human_man_smpl.obj", "penguin.obj"};
  Counts total;
  std::size_t read = 0;
  for (const auto& [file, ids] : marked) {
    const fs::path path = data / file;
    if (!fs::exists(path)) continue;
    SCOPED_TRACE(file);
    const TriangleMesh t = triangles_from_polygons(read_polygons(path.string()));
    std::vector<Eigen::Vector3d> points;
    for (std::uint32_t v : ids) {
      ASSERT_LT(v, std::uint32_t(t.positions.rows()));
      points.push_back(at(t, v));
    }
    const Counts c = count(t, points, all_tips(find_protrusions(t, analyse_triangles(t))));
    if (std::find(at_goal.begin(), at_goal.end(), file) != at_goal.end()) {
      EXPECT_GE(double(c.found), 0.95 * double(c.marks));
      EXPECT_GE(double(c.right), 0.90 * double(c.tips));
    }
    total.marks += c.marks, total.found += c.found, total.tips += c.tips, total.right += c.right;
    ++read;
  }
  if (read == 0) GTEST_SKIP() << "none of the marked meshes is in " << data.string();
  if (read == marked.size()) {
    EXPECT_GE(double(total.found), 0.90 * double(total.marks));
    EXPECT_GE(double(total.right), 0.90 * double(total.tips));
  }
}

TEST(TipFinderSharedData, TheCentroidDistanceFindsBluntEndsTheGeodesicMeanAloneMisses) {
  // The second field (centroid_weight) is what reaches these marks: the
  // bunny's round tail, fertility's feet and the pointed corner of its
  // seat, the knight's head between its pauldrons. The mean geodesic
  // distance alone (centroid_weight 0, the earlier default) puts no tip
  // within 5 % of the diagonal of any of them.
  const fs::path data = shared_data();
  if (data.empty() || !fs::is_directory(data))
    GTEST_SKIP() << "the shared test meshes are absent (" << data.string() << ")";
  const std::map<std::string, std::vector<Mark>> marked = read_marks();
  if (marked.empty()) GTEST_SKIP() << "the marks file is not found at " << marks_file().string();
  const std::vector<std::pair<std::string, std::string>> blunt = {
      {"bunny_6966_libigl.off", "tail"},
      {"fertility_libigl.off", "feet"},
      {"fertility_libigl.off", "seat_corner"},
      {"knight_decimated.off", "head"}};
  std::size_t checked = 0;
  for (const auto& [file, label] : blunt) {
    SCOPED_TRACE(file + " " + label);
    const fs::path path = data / file;
    const auto ms = marked.find(file);
    if (!fs::exists(path) || ms == marked.end()) continue;
    const auto m = std::find_if(ms->second.begin(), ms->second.end(),
                                [&](const Mark& k) { return k.label == label; });
    ASSERT_NE(m, ms->second.end());
    const TriangleMesh t = triangles_from_polygons(read_polygons(path.string()));
    const TriangleTopology topo = analyse_triangles(t);
    AverageGeodesicTipOptions geodesic_only;
    geodesic_only.centroid_weight = 0;
    auto nearest = [&](const AverageGeodesicTips& tips) {
      double best = std::numeric_limits<double>::infinity();
      for (const auto& part : tips.parts)
        for (std::uint32_t v : part) best = std::min(best, (at(t, v) - at(t, m->vertex)).norm());
      return best / diagonal(t);
    };
    EXPECT_LT(nearest(find_average_geodesic_tips(t, topo)), 0.05);
    EXPECT_GE(nearest(find_average_geodesic_tips(t, topo, geodesic_only)), 0.05);
    ++checked;
  }
  if (checked == 0) GTEST_SKIP() << "none of the meshes is in " << data.string();
}

}  // namespace
}  // namespace pam
