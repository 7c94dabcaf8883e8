// Cutting a model in two (§3.1): cut a whole loop, take one piece out as
// its own mesh, cap both; each piece is a valid PAM.
#include "journal/journal.h"
#include "mesh/fixtures.h"
#include "mesh/validate.h"
#include "ops/cap.h"
#include "ops/incise.h"
#include "ops/split_component.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

using namespace pam;
using pam::test::Kernel;
using pam::test::kernel_of;

TEST(OpsSplitComponent, CutAtALoopGivesTwoCappablePieces) {
  Mesh m = make_capsule(5, 6);
  std::vector<VH> loop;
  for (int k = 0; k < 6; ++k) loop.push_back(VH(1 + 6 + k));  // loop 1
  loop.push_back(loop.front());
  Journal j;
  InciseResult cut = incise(m, &j, loop);
  const Kernel opened = kernel_of(m);
  const std::size_t total_faces = m.n_faces();
  // The copied side's face: the one on cut.other_boundary's twin.
  const FH other_face = m.poly().opposite_face_handle(cut.other_boundary);
  SplitResult s = split_component(m, &j, other_face);
  EXPECT_EQ(m.n_faces() + s.piece.n_faces(), total_faces);
  const ValidateOptions open{.check_positions = true, .allow_rib_boundaries = true};
  ASSERT_FALSE(validate(m, open)) << validate(m, open).message;
  ASSERT_FALSE(validate(s.piece, open)) << validate(s.piece, open).message;
  ASSERT_EQ(boundary_loops(m).size(), 1u);
  ASSERT_EQ(boundary_loops(s.piece).size(), 1u);
  cap_boundary(m, &j, boundary_loops(m)[0][0]);
  cap_boundary(s.piece, nullptr, boundary_loops(s.piece)[0][0]);
  EXPECT_FALSE(validate(m));
  EXPECT_FALSE(validate(s.piece));
  EXPECT_EQ(m.structure().poles.size() + s.piece.structure().poles.size(), 4u);
  ASSERT_TRUE(j.undo(m));  // cap
  ASSERT_TRUE(j.undo(m));  // split
  EXPECT_TRUE(kernel_of(m) == opened);
  // The whole mesh cannot be split off.
  Mesh whole = make_capsule(2, 5);
  const Kernel wk = kernel_of(whole);
  EXPECT_THROW(split_component(whole, &j, FH(0)), std::invalid_argument);
  EXPECT_TRUE(kernel_of(whole) == wk);
}
