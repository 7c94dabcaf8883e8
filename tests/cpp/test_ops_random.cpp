// Randomized sequences of the §3.1 operations on every fixture: refine and
// contract regions and co-regions, incise + cap, cut + attach, remove a
// feature, cut + stitch. Every step is
// validated; each sequence is then undone and compared bit for bit with its
// start. Seeded (PAMESH_TEST_SEED overrides); the seed is printed.
#include "journal/journal.h"
#include "mesh/fixtures.h"
#include "mesh/validate.h"
#include "ops/attach_feature.h"
#include "ops/cap.h"
#include "ops/contract_coregion.h"
#include "ops/contract_region.h"
#include "ops/incise.h"
#include "ops/refine_coregion.h"
#include "ops/refine_region.h"
#include "ops/remove_feature.h"
#include "ops/stitch.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <random>

using namespace pam;
using pam::test::Kernel;
using pam::test::kernel_of;

namespace {

// A straight rib path of n edges from rib half-edge h through valence-4
// vertices, or empty.
std::vector<VH> straight_path(const Mesh& mesh, HH h, std::size_t n) {
  const PolyMesh& m = mesh.poly();
  std::vector<VH> path{m.from_vertex_handle(h)};
  for (std::size_t i = 0; i < n; ++i) {
    if (m.valence(m.to_vertex_handle(h)) != 4) return {};
    // An open incision: stop short of coming round the loop.
    if (std::find(path.begin(), path.end(), m.to_vertex_handle(h)) != path.end()) return {};
    path.push_back(m.to_vertex_handle(h));
    h = m.next_halfedge_handle(m.opposite_halfedge_handle(m.next_halfedge_handle(h)));
  }
  return path;
}

// The rib loop through rib half-edge h if it is a simple loop of valence-4
// vertices, closed (first vertex repeated), or empty.
std::vector<VH> simple_loop(const Mesh& mesh, HH h) {
  const PolyMesh& m = mesh.poly();
  std::vector<VH> loop{m.from_vertex_handle(h)};
  for (std::size_t guard = 0; guard < m.n_vertices(); ++guard) {
    const VH v = m.to_vertex_handle(h);
    if (m.valence(v) != 4) return {};
    loop.push_back(v);
    if (v == loop.front()) return loop;
    h = m.next_halfedge_handle(m.opposite_halfedge_handle(m.next_halfedge_handle(h)));
  }
  return {};
}

// One random operation; false if it was refused (mesh unchanged).
const char* const kOpNames[8] = {"refine region", "refine co-region", "contract region",
                                 "contract co-region", "incise + cap", "cut + attach", "remove",
                                 "cut + stitch"};

bool random_op(Mesh& m, Journal& j, std::mt19937_64& rng, int& op) {
  const FH f(int(rng() % m.n_faces()));
  const HH h(int(rng() % m.poly().n_halfedges()));
  op = int(rng() % 8);
  try {
    switch (op) {
      case 0: refine_region(m, &j, f, 0.2 + 0.6 * double(rng() % 1000) / 1000); return true;
      case 1: refine_coregion(m, &j, f, 0.2 + 0.6 * double(rng() % 1000) / 1000); return true;
      case 2: contract_region(m, &j, f); return true;
      case 3: contract_coregion(m, &j, f); return true;
      case 4: {  // incise + cap
        if (m.kind(h) != EdgeKind::Rib || m.poly().is_boundary(h)) return false;
        auto path = straight_path(m, h, 2 + rng() % 2);
        if (path.empty()) return false;
        InciseResult r = incise(m, &j, path);
        cap_boundary(m, &j, r.boundary);
        return true;
      }
      case 6:
        if (m.kind(h) != EdgeKind::Rib) return false;
        remove_feature(m, &j, h);
        return true;
      case 7: {  // cut a whole loop and stitch it back with a random twist
        if (m.kind(h) != EdgeKind::Rib) return false;
        auto loop = simple_loop(m, h);
        if (loop.size() < 4) return false;
        InciseResult r = incise(m, &j, loop);
        stitch_boundaries(m, &j, r.boundary, r.other_boundary, int(rng() % 5));
        return true;
      }
      default: {  // cut a whole loop + attach a branch on each side
        if (m.kind(h) != EdgeKind::Rib) return false;
        auto loop = simple_loop(m, h);
        if (loop.size() < 4) return false;
        InciseResult r = incise(m, &j, loop);
        const std::uint32_t spines = 3 + std::uint32_t(rng() % 6);
        attach_feature(m, &j, r.boundary, make_branch(1 + rng() % 3, spines), int(rng() % 7));
        attach_feature(m, &j, r.other_boundary, make_branch(1 + rng() % 3, spines), int(rng() % 7));
        return true;
      }
    }
  } catch (const std::domain_error&) {
    return false;
  } catch (const std::invalid_argument&) {
    return false;
  }
}

}  // namespace

TEST(OpsRandom, TwoThousandSequencesValidateAndUndoBitForBit) {
  std::uint64_t seed = 20261213;
  if (const char* env = std::getenv("PAMESH_TEST_SEED")) seed = std::strtoull(env, nullptr, 10);
  std::printf("OpsRandom seed %llu (set PAMESH_TEST_SEED to repeat another)\n",
              static_cast<unsigned long long>(seed));
  std::mt19937_64 rng(seed);
  std::vector<Mesh> fixtures;
  fixtures.push_back(make_capsule(4, 6));
  fixtures.push_back(make_torus(8, 6, 2, 0.5, true));
  fixtures.push_back(make_torus(8, 6, 2, 0.5, false));
  fixtures.push_back(make_octahedron());
  fixtures.push_back(make_junction(2, 2));
  std::size_t applied = 0, refused = 0;
  for (int seq = 0; seq < 2000; ++seq) {
    Mesh m = fixtures[seq % fixtures.size()];
    const Kernel start = kernel_of(m);
    Journal j;
    j.set_budget(SIZE_MAX);
    const int length = 3 + int(rng() % 5);
    for (int step = 0; step < length; ++step) {
      const Kernel before = kernel_of(m);
      const std::size_t steps = j.undo_count();
      int op = -1;
      if (!random_op(m, j, rng, op)) {
        // A refusal changes nothing (an incision whose cap failed is undone
        // through the journal to keep the sequence closed).
        while (j.undo_count() > steps) j.undo(m);
        ASSERT_TRUE(kernel_of(m) == before) << "seed " << seed << " sequence " << seq << " step " << step;
        ++refused;
        continue;
      }
      ++applied;
      const Violation v = validate(m);
      ASSERT_FALSE(v) << "seed " << seed << " sequence " << seq << " step " << step << " ("
                      << kOpNames[op] << "): " << rule_name(v.rule) << ": " << v.message;
    }
    j.undo_all(m);
    ASSERT_TRUE(kernel_of(m) == start) << "seed " << seed << " sequence " << seq;
  }
  std::printf("OpsRandom: %zu operations applied, %zu refused\n", applied, refused);
  EXPECT_GT(applied, 4000u);
}
