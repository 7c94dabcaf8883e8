// §6 tools under random use: 500 seeded gesture sequences mixing shape
// creation, branch creation (mirrored or not), extension, delete,
// detach/rotate/move/paste, copy/clone and cancel with §3.1 operations
// (refinement, contraction, vertex moves). After every step the mesh is a
// valid PAM and the journal grew by exactly one step; a refused step left
// the mesh bit-identical; at the end undoing everything gives the start back
// bit for bit and redoing everything the end. Seeded (PAMESH_TEST_SEED
// overrides); the seed is printed.
#include "journal/journal.h"
#include "mesh/fixtures.h"
#include "mesh/normals.h"
#include "mesh/validate.h"
#include "ops/contract_region.h"
#include "ops/move_vertices.h"
#include "ops/refine_coregion.h"
#include "ops/refine_region.h"
#include "sculpt/branch_create.h"
#include "sculpt/branch_delete.h"
#include "sculpt/branch_edit.h"
#include "sculpt/pick.h"
#include "sculpt/rib_walk.h"
#include "sculpt/shape_from_stroke.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

using namespace pam;
using pam::test::Kernel;
using pam::test::kernel_of;

namespace {

using Vec = OpenMesh::Vec3d;

struct Counts {
  int done = 0, refused = 0;
};

VH random_vertex(const Mesh& m, std::mt19937_64& rng, bool pole) {
  for (int tries = 0; tries < 50; ++tries) {
    const VH v(int(std::uniform_int_distribution<std::size_t>(0, m.n_vertices() - 1)(rng)));
    if (is_pole(m, v) == pole) return v;
  }
  return VH();
}

std::vector<Vec> random_curve(const Mesh& m, VH v, std::mt19937_64& rng, double length) {
  std::normal_distribution<double> g(0, 1);
  const Vec n = vertex_normal(m, v);
  Vec dir = n + 0.6 * Vec(g(rng), g(rng), g(rng));
  if (dir.norm() < 1e-6) dir = n;
  dir.normalize();
  const Vec bend = 0.3 * Vec(g(rng), g(rng), g(rng));
  std::vector<Vec> c;
  for (int i = 0; i < 8; ++i) {
    const double s = length * i / 7.0;
    c.push_back(m.point(v) + s * dir + (s * s / length) * bend);
  }
  return c;
}

// One random step; returns false when it was refused (then the mesh must be
// unchanged, which the caller checks).
bool random_step(Mesh& m, Journal& j, std::mt19937_64& rng, std::string& what) {
  std::uniform_real_distribution<double> u(0, 1);
  const int kind = std::uniform_int_distribution<int>(0, 10)(rng);
  const double size = 1.0;
  switch (kind) {
    case 0:
    case 1: {
      what = "create branch";
      const VH v = random_vertex(m, rng, false);
      if (!v.is_valid()) return false;
      BranchOptions o;
      if (u(rng) < 0.3) o.mirror = MirrorPlane{Vec(0, 0, 0), Vec(1, 0, 0)};
      double perimeter = 1;
      try {
        perimeter = walk_length(m, rib_loop_walk(m, v));
      } catch (const std::invalid_argument&) {
      }
      create_branch(m, &j, v, random_curve(m, v, rng, size * (0.5 + u(rng))), perimeter * (0.1 + 0.3 * u(rng)), o);
      return true;
    }
    case 2: {
      what = "extend branch";
      const VH p = random_vertex(m, rng, true);
      if (!p.is_valid()) return false;
      extend_branch(m, &j, p, random_curve(m, p, rng, size * (0.3 + u(rng))));
      return true;
    }
    case 3: {
      what = "delete branch";
      const VH v = random_vertex(m, rng, false);
      if (!v.is_valid()) return false;
      std::optional<Vec> side;
      if (const VH p = random_vertex(m, rng, true); p.is_valid() && u(rng) < 0.5) side = m.point(p);
      delete_branch(m, &j, v, side,
                    u(rng) < 0.2 ? std::optional<MirrorPlane>(MirrorPlane{Vec(0, 0, 0), Vec(1, 0, 0)}) : std::nullopt);
      return true;
    }
    case 4:
    case 5: {
      const bool copy = kind == 5;
      what = copy ? "copy and clone" : "detach and paste";
      const VH v = random_vertex(m, rng, false), t = random_vertex(m, rng, false);
      if (!v.is_valid() || !t.is_valid()) return false;
      std::optional<Vec> side;
      if (const VH p = random_vertex(m, rng, true); p.is_valid() && u(rng) < 0.5) side = m.point(p);
      BranchEdit e = copy ? BranchEdit::copy(m, v, side) : BranchEdit::detach(m, j, v, side);
      try {
        if (u(rng) < 0.7) e.rotate(m, j, 6.28 * u(rng));
        const double roll = u(rng);
        if (copy || roll < 0.6) e.move_to(m, j, t);
        if (u(rng) < 0.3) e.rotate(m, j, 6.28 * u(rng));
        if (u(rng) < 0.15) {
          e.cancel(m, j);
          return false;  // a cancelled gesture changes nothing
        }
        e.paste(m, j);
      } catch (...) {
        e.cancel(m, j);
        throw;
      }
      return true;
    }
    case 6: {
      what = "create shape";
      std::vector<Vec> c{Vec(3 + u(rng), u(rng), u(rng)), Vec(4 + u(rng), 1 + u(rng), u(rng)), Vec(5, 2, 1)};
      std::vector<double> r{0.3, 0.4, 0.2};
      ShapeOptions o;
      o.spines = std::uint32_t(6 + 6 * u(rng));
      create_shape(m, &j, c, r, o);
      return true;
    }
    case 7:
      what = "refine region";
      refine_region(m, &j, FH(int(std::uniform_int_distribution<std::size_t>(0, m.n_faces() - 1)(rng))), 0.5);
      return true;
    case 8:
      what = "refine co-region";
      refine_coregion(m, &j, FH(int(std::uniform_int_distribution<std::size_t>(0, m.n_faces() - 1)(rng))), 0.5);
      return true;
    case 9:
      what = "contract region";
      contract_region(m, &j, FH(int(std::uniform_int_distribution<std::size_t>(0, m.n_faces() - 1)(rng))));
      return true;
    default: {
      what = "move vertices";
      std::vector<std::uint32_t> ids;
      std::vector<double> pos;
      for (int k = 0; k < 5; ++k) {
        const std::uint32_t id = std::uint32_t(std::uniform_int_distribution<std::size_t>(0, m.n_vertices() - 1)(rng));
        ids.push_back(id);
        const Vec p = m.point(VH(int(id))) + 0.02 * Vec(u(rng), u(rng), u(rng));
        pos.insert(pos.end(), {p[0], p[1], p[2]});
      }
      set_positions(m, &j, ids, pos);
      return true;
    }
  }
}

std::string run_sequence(std::uint64_t seed, Counts& counts) {
  std::mt19937_64 rng(seed);
  Mesh m = make_capsule(std::uint32_t(6 + seed % 4), std::uint32_t(12 + 2 * (seed % 3)), 1.0, 5.0);
  Journal j;
  const Kernel start = kernel_of(m);
  const int steps = 4 + int(seed % 3);
  for (int s = 0; s < steps; ++s) {
    const Kernel before = kernel_of(m);
    const std::size_t undo = j.undo_count();
    std::string what;
    bool done = false;
    try {
      done = random_step(m, j, rng, what);
    } catch (const std::invalid_argument&) {
    } catch (const std::domain_error&) {
    } catch (const OutOfRangeError&) {
    } catch (const NonFiniteError&) {
    } catch (const std::exception& e) {
      return "seed " + std::to_string(seed) + " step " + std::to_string(s) + " (" + what +
             "): unexpected error: " + e.what();
    }
    const std::string where = "seed " + std::to_string(seed) + " step " + std::to_string(s) + " (" + what + ")";
    if (!done) {
      ++counts.refused;
      if (!(kernel_of(m) == before)) return where + ": a refused or cancelled step changed the mesh";
      if (j.undo_count() != undo) return where + ": a refused step changed the journal";
      continue;
    }
    ++counts.done;
    if (const Violation v = validate(m)) return where + ": not a valid PAM: " + v.message;
    if (j.undo_count() != undo + 1) return where + ": expected one journal step, got " + std::to_string(j.undo_count() - undo);
    if (j.group_depth() != 0) return where + ": a journal group was left open";
  }
  const Kernel end = kernel_of(m);
  while (j.undo(m)) {
  }
  if (!(kernel_of(m) == start)) return "seed " + std::to_string(seed) + ": undoing everything is not exact";
  while (j.redo(m)) {
  }
  if (!(kernel_of(m) == end)) return "seed " + std::to_string(seed) + ": redoing everything is not exact";
  return {};
}

}  // namespace

TEST(SculptRandom, FiveHundredGestureSequencesStayValidAndUndoExactly) {
  std::uint64_t seed = 20261217;
  if (const char* env = std::getenv("PAMESH_TEST_SEED")) seed = std::strtoull(env, nullptr, 10);
  std::printf("SculptRandom seed %llu (set PAMESH_TEST_SEED to repeat another)\n", static_cast<unsigned long long>(seed));
  Counts counts;
  for (std::uint64_t s = 0; s < 500; ++s) {
    const std::string error = run_sequence(seed + s, counts);
    ASSERT_TRUE(error.empty()) << error;
  }
  std::printf("SculptRandom: %d steps done, %d refused or cancelled\n", counts.done, counts.refused);
  EXPECT_GT(counts.done, 1000);
}
