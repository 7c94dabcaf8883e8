// libpam/sculpt — contouring as an interactive gesture (§6 "Sculpting and
// Smoothing": "If the gesture starts with both fingers touching background,
// we smoothly contour the model along both sides of the ribs. If the
// gesture starts with one finger touching model and another touching
// background, we contour only along one side. The PAM structure makes it
// easy to find the rib loops that are closest to the touch points and
// affected by the contouring. Contouring can be isotropic or anisotropic.")
//
// begin() walks the skeleton out from the touched rib loop (each loop's
// vertices gathered along its rib edges, the next loops reached over spine
// edges, skeletal distance barycentre to barycentre), so it costs
// O(affected · valence), never a whole-mesh scan; it captures each vertex's
// begin position, its scaling direction and weight. update() writes
// p = p0 + (scale − 1) w d from the captured positions (never
// accumulating), allocates nothing and costs O(affected); end() writes one
// journal step "contour", cancel() restores bit for bit.
#pragma once

#include "journal/journal.h"
#include "mesh/mesh.h"
#include "sculpt/gesture_capture.h"
#include "sculpt/mirror_plane.h"

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace pam {

struct ContourOptions {
  // Scale only along `axis` projected into each loop's plane (else
  // uniformly in the loop).
  bool anisotropic = false;
  // Skeletal reach (model units along the skeleton) of the fall-off; 0:
  // 1.5 × the touched loop's mean radius.
  double reach = 0;
  // Touch form: how far (pixels) a touch may be from the vertex it picks.
  double pick_pixels = 40;
  // Mirror mode: the same contour also at the loop of the reflected centre.
  std::optional<MirrorPlane> mirror;
};

class ContourGesture {
 public:
  // Starts contouring the rib loop of `loop_vertex` (a non-pole vertex; its
  // node is the centre loop) and the loops within `reach` of it along the
  // skeleton. `side`: zero for both sides (whole loops scaled about their
  // barycentres); non-zero for one side: only loop vertices whose offset
  // from their loop barycentre has a positive component along `side`
  // (projected into the loop's plane) move, weighted by smoothstep of the
  // cosine of the angle to it, so the weight falls smoothly to 0 at the
  // perpendicular and the other side stays bit-identical. `axis`: the
  // anisotropic direction (projected into each loop's plane; ignored when
  // isotropic). A loop's plane is its best fit (smallest principal
  // direction of its begin vertices). With options.mirror the twin starts
  // at the non-pole vertex nearest the reflection of `loop_vertex` with the
  // reflected side and axis, unless its loops meet the first's (then
  // mirrored() is false). Cost: structure() (cached after a topology
  // change), O(affected · valence + loops log loops), O(V) for the twin's
  // nearest vertex. Throws OutOfRangeError (bad id), NonFiniteError (side,
  // axis not finite), std::invalid_argument (a pole, a zero axis when
  // anisotropic, reach negative or not finite, a bad mirror plane),
  // std::logic_error (already active, or the mesh is not labelled).
  // Nothing changes on a throw.
  void begin(Mesh& mesh, std::uint32_t loop_vertex, const OpenMesh::Vec3d& side, const OpenMesh::Vec3d& axis,
             const ContourOptions& options = {});
  // The loop scale factor at the centre loop (1: no change; > 0), falling
  // off with skeletal distance d as 1 + (scale − 1)(1 − smoothstep(d /
  // reach)), so 1 at the reach. Throws NonFiniteError (not finite),
  // std::invalid_argument (scale <= 0), std::logic_error (no gesture, or the
  // connectivity changed); nothing changes on a throw. O(affected),
  // allocates nothing.
  void update(double scale);
  // One journal MoveStep "contour" over the affected vertices holding their
  // begin positions. O(affected log affected). Throws std::logic_error
  // without a gesture or after a connectivity change.
  void end(Journal& journal) { capture_.end(journal, "contour"); }
  // Restores the begin positions bit for bit. No-op without a gesture.
  void cancel() { capture_.cancel(); }
  bool active() const { return capture_.active(); }

  std::uint64_t stamp() const { return capture_.stamp(); }
  std::span<const std::uint32_t> changed_since(std::uint64_t stamp) const { return capture_.changed_since(stamp); }
  // The moving vertices (the first contour's, then the twin's).
  std::span<const std::uint32_t> affected() const { return capture_.ids(); }
  std::span<const double> weights() const { return weight_; }
  // The skeleton nodes within reach (the first contour's, nearest first,
  // then the twin's), their skeletal distances and fall-off weights.
  std::span<const std::uint32_t> loops() const { return loop_node_; }
  std::span<const double> loop_distances() const { return loop_distance_; }
  std::span<const double> loop_weights() const { return loop_weight_; }
  double reach() const { return reach_; }
  // Whether the mirrored twin is part of this gesture.
  bool mirrored() const { return mirrored_; }

 private:
  struct Collected {
    std::vector<std::uint32_t> ids;
    std::vector<OpenMesh::Vec3d> pos, dir;
    std::vector<double> weight;
    std::vector<std::uint32_t> nodes;
    std::vector<double> distance, node_weight;
  };
  // The skeleton walk from `start`'s node; nodes already carrying the mark
  // `avoid` make it fail (false). `reach` 0 is set from the centre loop.
  bool collect(const Mesh& mesh, std::uint32_t start, const OpenMesh::Vec3d& side, const OpenMesh::Vec3d& axis,
               bool anisotropic, double& reach, std::uint32_t gen, std::uint32_t avoid, Collected& out);
  GestureCapture capture_;
  std::vector<OpenMesh::Vec3d> direction_;
  std::vector<double> weight_;
  std::vector<std::uint32_t> loop_node_;
  std::vector<double> loop_distance_, loop_weight_;
  double reach_ = 0;
  bool mirrored_ = false;
  // Scratch kept between gestures (O(affected) begins).
  GenerationMarks vertex_mark_, node_mark_, node_included_;
  std::vector<std::uint32_t> node_slot_;
};

}  // namespace pam
