// libpam/sculpt — what every §6 gesture shares (DESIGN.md "Interactive
// edits"): the affected vertices and their begin positions, the change
// stamp an app re-uploads by, end (exactly one journal step) and cancel (a
// bit-exact restore).
#pragma once

#include "journal/journal.h"
#include "mesh/mesh.h"
#include "sculpt/camera.h"

#include <cstdint>
#include <span>
#include <vector>

namespace pam {

// The camera after make_camera's checks (finite, positive viewport,
// invertible matrices): the touch forms' first step. Throws as make_camera.
// O(1).
Camera checked_camera(const Camera& camera);

// Per-element marks cleared in O(1) by starting a new generation, kept
// between gestures so a begin costs O(affected), not O(V).
class GenerationMarks {
 public:
  // A fresh generation over elements [0, size): no element carries it yet.
  // O(1), O(size) when the array grows (or once in 2^32 generations).
  std::uint32_t next(std::size_t size);
  std::uint32_t& operator[](std::size_t i) { return mark_[i]; }
  std::uint32_t operator[](std::size_t i) const { return mark_[i]; }

 private:
  std::vector<std::uint32_t> mark_;
  std::uint32_t generation_ = 0;
};

class GestureCapture {
 public:
  // Starts capturing: `ids` are the affected vertices and `begin_pos` their
  // positions now (same length). Call after every check of a begin (it
  // commits). O(1) (takes the vectors over).
  void start(Mesh& mesh, std::vector<std::uint32_t> ids, std::vector<OpenMesh::Vec3d> begin_pos);
  // Without a capture: hands the last capture's arrays, emptied, to the
  // caller to fill for the next start (their memory is reused, so a begin
  // does not touch fresh pages). No-op while active. O(1).
  void recycle(std::vector<std::uint32_t>& ids, std::vector<OpenMesh::Vec3d>& begin_pos);
  bool active() const { return mesh_ != nullptr; }
  // The captured mesh for an update. Throws std::logic_error naming `what`
  // without a capture or when the mesh's connectivity changed since start.
  // O(1).
  Mesh& live(const char* what) const;
  // After an update wrote positions: tells the mesh and advances the stamp.
  // O(1).
  void wrote();
  // One journal MoveStep named `name` over the ids holding their begin
  // positions (the current positions stay). O(affected log affected).
  // Throws std::logic_error without a capture or after a connectivity
  // change; on a journal error the positions stay and the capture goes on.
  void end(Journal& journal, const char* name);
  // Writes the begin positions back bit for bit and ends the capture;
  // after a connectivity change (the ids may name other vertices) it only
  // ends it. No-op without a capture. O(affected).
  void cancel();

  std::uint64_t stamp() const { return stamp_; }
  // The vertices written after `stamp` (all the ids, or none). O(1).
  std::span<const std::uint32_t> changed_since(std::uint64_t stamp) const;
  const std::vector<std::uint32_t>& ids() const { return ids_; }
  const std::vector<OpenMesh::Vec3d>& begin_pos() const { return begin_pos_; }

 private:
  void write(const std::vector<OpenMesh::Vec3d>& pos);
  Mesh* mesh_ = nullptr;
  std::uint64_t topology_revision_ = 0;
  std::vector<std::uint32_t> ids_;
  std::vector<OpenMesh::Vec3d> begin_pos_;
  std::uint64_t stamp_ = 0, written_stamp_ = 0;
};

}  // namespace pam
