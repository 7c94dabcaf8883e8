// libpam/sculpt — detach, rotate, reposition, paste, copy and clone (§6
// "Branch cut-copy-and-paste"). A BranchEdit is one multi-step gesture: it
// opens a journal group at its first change and closes it at paste, so the
// whole gesture is one undo step; cancel restores the mesh bit for bit.
#pragma once

#include "journal/journal.h"
#include "mesh/mesh.h"
#include "sculpt/mirror_plane.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace pam {

struct PasteResult {
  std::uint32_t first_vertex = 0, vertex_count = 0;  // vertices the paste created (clone, cap)
  std::vector<std::uint32_t> poles;                   // the cap's pole (hole left behind), if any
  bool at_new_place = false;
};

class BranchEdit {
 public:
  enum class Kind { Detached, Copy };

  // Detach: "a short swipe across a branch cuts it by deleting a sequence
  // of spine edges along the rib loop containing the pin point" — the loop
  // through `pin` is cut whole, so the branch on the side of `side` (or the
  // smaller side) is a loose piece of the mesh, and the body keeps a hole.
  // Opens the edit's journal group. Errors (std::invalid_argument: pin a
  // pole or out of range, a junction loop; std::domain_error: the loop does
  // not separate the model) leave mesh and journal unchanged.
  // Cost O(branch + loop).
  static BranchEdit detach(Mesh& mesh, Journal& journal, VH pin, const std::optional<OpenMesh::Vec3d>& side);

  // Copy: the branch beyond the pin's loop, held by the edit (the mesh does
  // not change). Cost O(branch). Errors as detach.
  static BranchEdit copy(const Mesh& mesh, VH pin, const std::optional<OpenMesh::Vec3d>& side);

  Kind kind() const { return kind_; }
  bool placed() const { return placed_; }
  bool finished() const { return finished_; }

  // Spin the branch about its axis (the direction of its first skeletal
  // segment) to `angle` radians from how it was detached or copied; a
  // placed branch is placed again with the new spin. Cost O(branch).
  void rotate(Mesh& mesh, Journal& journal, double angle);

  // Attach the branch at non-pole vertex `target` by the branch-creation
  // procedure (§6: an incision of as many rib edges as the branch's base
  // needs, opened, the branch moved rigidly so its base sits on the opening
  // and its axis follows the surface normal, stitched). A copy is first
  // added to the mesh as a clone. Placing again replaces the last place.
  // With `mirror`, a mirrored clone goes to the target's reflection too
  // (copies only). Errors leave the edit detached/unplaced, as before.
  // Cost O(branch + loop).
  void move_to(Mesh& mesh, Journal& journal, VH target, const std::optional<MirrorPlane>& mirror = std::nullopt);

  // Finish: a detached branch not moved is stitched back at its place; one
  // moved stays at the new place and the hole it left is capped. A copy
  // must be placed; it stays there and the edit can place further clones
  // (each paste one journal step). Closes the group.
  PasteResult paste(Mesh& mesh, Journal& journal);

  // Undo everything since the edit's group opened (bit-exact) and close it.
  void cancel(Mesh& mesh, Journal& journal);

  // The branch's vertices in the mesh now (detached or placed); empty for
  // an unplaced copy. O(branch).
  const std::vector<std::uint32_t>& branch_vertices() const { return current_vertices_; }
  std::size_t branch_vertex_count() const { return feature_.n_vertices(); }

 private:
  BranchEdit() = default;
  void place(Mesh& mesh, Journal& journal, VH target, const std::optional<MirrorPlane>& mirror);
  Kind kind_ = Kind::Detached;
  bool group_open_ = false, placed_ = false, finished_ = false;
  double spin_ = 0;
  std::size_t depth_ = 0;  // the journal's group depth when the edit opened its group
  // Detached state (valid whenever nothing is placed).
  HH hole_, base_;                       // body hole, branch base (boundary half-edges)
  std::vector<std::uint32_t> vertices_;  // the branch's vertices
  std::vector<OpenMesh::Vec3d> at_detach_;
  OpenMesh::Vec3d centre_, axis_;  // base centre and first skeletal direction
  VH placed_target_;
  HH placed_hole_;  // the body's hole after the placement's renumbering
  std::optional<MirrorPlane> placed_mirror_;
  Mesh feature_;  // the branch as an open PAM (a copy; for Detached, its shape)
  std::vector<std::uint32_t> current_vertices_;
};

}  // namespace pam
