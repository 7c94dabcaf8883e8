// libpam/sculpt — branch posing as an interactive gesture (§6 "Branch
// deformation"): "The rib loops containing the pin and pivot points, segment
// the PAM to define deformation extent. The transformation ... is applied to
// the region beyond the pivot point. The transformation smoothly falls-off
// over rib loops in the transition region between the pivot and pin points.
// The region of the PAM on the other side of the pin point is unaffected."
//
// begin() segments once (skeleton walks, one O(V) pass over the vertices'
// skeleton nodes) and captures the affected vertices' positions; update()
// is the per-frame path: it writes those vertices from the captured
// positions (never accumulating), allocates nothing and costs O(affected);
// end() writes one journal step, cancel() restores bit for bit.
#pragma once

#include "journal/journal.h"
#include "mesh/mesh.h"
#include "sculpt/camera.h"
#include "sculpt/gesture_capture.h"
#include "sculpt/mirror_plane.h"
#include "sculpt/pick_index.h"

#include <Eigen/Dense>

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace pam {

struct PoseOptions {
  // §6: "We counter shearing introduced by rotation or translation in the
  // transition region by rotating rib loops" — after the blend, each rib
  // loop on the pin–pivot chain is turned so its best-fit plane is
  // perpendicular to the line joining its two neighbours' barycentres.
  bool rotate_ribs = true;
  // Inferred pin (begin without a pin): the pin loop lies this many times
  // the pivot loop's mean radius back along the skeleton, towards the side
  // of the pivot's loop with more vertices (the body, not the limb).
  double inferred_pin_radii = 2.0;
  // Touch form: how far (pixels) a touch may be from the vertex it picks.
  double pick_pixels = 40;
  // Mirror mode: the same pose also at the reflected place (see begin).
  std::optional<MirrorPlane> mirror;
};

class PoseGesture {
 public:
  // Starts a pose. `pin` and `pivot` are vertex ids on rib loops (not poles)
  // of different skeleton nodes. The pivot's side of the pin's node is the
  // moving side; within it, the nodes reached from the pivot's node without
  // passing back towards the pin are "beyond" (moved rigidly by the
  // transform), the others are the transition. Transition weights: along
  // the skeleton chain pin → pivot (fewest arcs), w = smoothstep(s / S),
  // s the chain length from the pin (barycentre to barycentre, at begin), S
  // the whole chain; a transition node off the chain (a side branch) takes
  // the weight of the chain node it hangs from. The transform is applied
  // about the centre c = the pivot node's barycentre.
  // Cost: structure() (O(V) once after a topology change, then cached), one
  // O(V) pass over vertex nodes, O(nodes + arcs) graph walks, O(affected)
  // captures. Throws OutOfRangeError (bad id), std::invalid_argument (a pole,
  // pin and pivot on one node), std::domain_error (the pin's node does not
  // separate the model), std::logic_error (a gesture is already active).
  // Nothing changes on a throw.
  // Mirror mode (options.mirror): the twin pose's pin and pivot are the
  // non-pole vertices nearest the reflections of the pin's and pivot's
  // positions, and update() gives it the reflected map (L' = M L M,
  // t' = M t, M the reflection) about its own pivot barycentre, in the same
  // gesture. When the twin cannot segment or its vertices meet the first's
  // (a pose at the plane) there is no twin: mirrored() is false. Extra
  // cost: O(V) for the nearest vertices, a second segmentation. Also throws
  // std::invalid_argument for a bad plane.
  void begin(Mesh& mesh, std::uint32_t pin, std::uint32_t pivot, const PoseOptions& options = {});
  // The simpler workflow of §6: "the user sets the pivot point, and the app
  // automatically infers the placement of the pin point". Rule: from the
  // pivot's node walk the skeleton into the side of the pivot's node with
  // more vertices, through rib loops, until the skeletal distance reaches
  // options.inferred_pin_radii × the pivot loop's mean radius; a junction or
  // pole ends the walk at the last rib loop before it. Throws as begin, and
  // std::domain_error when the pivot has no rib loop on that side. Mirror
  // mode as above (the twin infers its own pin by the same rule).
  void begin(Mesh& mesh, std::uint32_t pivot, const PoseOptions& options = {});

  // Per frame: positions p' = c + L (p0 − c) + t for the beyond region, and
  // for a transition node of weight w the blended map (rotation part of L
  // scaled in angle by w, stretch part (1−w) I + w S, translation w t; L =
  // R S its polar decomposition), then the rib rotation (a loop's vertices
  // share one affine map, so its best-fit plane comes from its begin
  // covariance and the turn folds into that map: O(chain loops), no extra
  // pass over the vertices). `transform` is a
  // row-major 4x4 affine matrix [L t; 0 0 0 1] in coordinates centred at c.
  // Throws NonFiniteError (non-finite entry), std::invalid_argument (last
  // row not 0 0 0 1, det L <= 0), std::logic_error (no gesture, or the mesh's
  // topology changed since begin); nothing changes on a throw. O(affected),
  // allocates nothing.
  void update(const Eigen::Matrix4d& transform);

  // Commits: one journal step (a MoveStep named "pose" over the affected
  // vertices holding their begin positions), also when nothing moved.
  // O(affected log affected). Throws std::logic_error without a gesture or
  // when the mesh's connectivity changed since begin.
  void end(Journal& journal) { capture_.end(journal, "pose"); }
  // Restores every affected vertex to its begin position, bit for bit.
  // O(affected). No-op without a gesture; when the connectivity changed
  // since begin (the ids may name other vertices) it only ends the gesture.
  void cancel() { capture_.cancel(); }
  bool active() const { return capture_.active(); }

  // Change reporting for re-upload: the stamp grows with every update and
  // cancel; changed_since(s) lists the vertices written after stamp s
  // (empty when nothing was). O(1) (a view into the gesture's ids, valid
  // until the next begin).
  std::uint64_t stamp() const { return capture_.stamp(); }
  std::span<const std::uint32_t> changed_since(std::uint64_t stamp) const { return capture_.changed_since(stamp); }

  // The segmentation (valid while active): affected vertex ids grouped by
  // node (the first pose's, then the twin's), the pin and pivot nodes, the
  // chain pin → pivot (both included), and the weight of each chain node.
  std::span<const std::uint32_t> affected() const { return capture_.ids(); }
  // The first pose's rigidly moved part (the pivot's node and beyond) and
  // transition.
  std::span<const std::uint32_t> beyond() const {
    return std::span<const std::uint32_t>(capture_.ids()).first(seg_.slot_begin.empty() ? 0 : seg_.slot_begin[1]);
  }
  std::span<const std::uint32_t> transition() const {
    if (seg_.slot_begin.empty()) return {};
    return std::span<const std::uint32_t>(capture_.ids())
        .subspan(seg_.slot_begin[1], seg_.slot_begin.back() - seg_.slot_begin[1]);
  }
  std::uint32_t pin_node() const { return seg_.pin_node; }
  std::uint32_t pivot_node() const { return seg_.pivot_node; }
  const std::vector<std::uint32_t>& chain() const { return seg_.chain; }
  const std::vector<double>& chain_weights() const { return seg_.chain_weight; }
  // Weight of a vertex: 0 unaffected, 1 beyond the pivot. O(affected).
  double vertex_weight(std::uint32_t v) const;
  const OpenMesh::Vec3d& centre() const { return seg_.centre; }
  // Whether the mirrored twin is part of this gesture, and its nodes.
  bool mirrored() const { return mirrored_; }
  std::uint32_t twin_pin_node() const { return twin_.pin_node; }
  std::uint32_t twin_pivot_node() const { return twin_.pivot_node; }

 private:
  // One pose's segmentation. Its slots index the capture's ids: slot 0 =
  // beyond, then one slot per transition node; slot_begin has slots + 1
  // entries.
  struct Segment {
    std::uint32_t pin_node = 0, pivot_node = 0;
    OpenMesh::Vec3d centre{0, 0, 0};
    Eigen::Vector3d pin_centre = Eigen::Vector3d::Zero();
    std::vector<std::uint32_t> slot_begin;
    std::vector<double> slot_weight;
    std::vector<OpenMesh::Vec3d> slot_barycentre;  // at begin
    std::vector<std::int32_t> slot_prev, slot_next;  // chain neighbours' slots (-1 pin, -2 none)
    std::vector<std::uint8_t> slot_rotate;
    std::vector<Eigen::Matrix3d> slot_cov;  // turned loops' covariance at begin
    // Per-update scratch (sized at begin).
    std::vector<Eigen::Matrix3d> slot_linear;
    std::vector<Eigen::Vector3d> slot_offset, slot_centre;
    std::vector<std::uint32_t> chain;
    std::vector<double> chain_weight;
  };
  // Segments for pin node p and pivot node q, appending the affected
  // vertices and their positions to ids / pos.
  static Segment segment(const Mesh& mesh, std::uint32_t p, std::uint32_t q, const PoseOptions& options,
                         std::vector<std::uint32_t>& ids, std::vector<OpenMesh::Vec3d>& pos);
  // The pin node inferred from pivot node q (begin without a pin).
  static std::uint32_t inferred_pin(const Mesh& mesh, std::uint32_t q, std::uint32_t pivot, const PoseOptions& options);
  void start(Mesh& mesh, std::uint32_t p, std::uint32_t q, std::optional<std::uint32_t> pin, std::uint32_t pivot,
             const PoseOptions& options);
  // Writes a segment's vertices for the map p' = c + L (p0 − c) + t.
  void apply(Segment& seg, const Eigen::Matrix3d& L, const Eigen::Vector3d& t);

  GestureCapture capture_;
  Segment seg_, twin_;
  bool mirrored_ = false;
  Eigen::Matrix3d mirror_ = Eigen::Matrix3d::Identity();  // the reflection's linear part
  GenerationMarks mark_;
};

// Two-finger posing (§6): "by placing two fingers on the screen, a pivot
// point is defined and an Affine transform initiated ... a circular twisting
// action for rotation around the view vector, spreading or gathering to
// scale and a pan gesture to translate." Built on PoseGesture.
class PoseTouchGesture {
 public:
  // `pin` (the long press; none = inferred) and the pivot are picked as the
  // visible vertices nearest the touches (within max_pixels); `a0`, `b0` are
  // the two fingers' first samples. `index` is synced with the mesh here.
  // Throws NonFiniteError / std::invalid_argument for a camera that is not
  // finite or singular or bad samples, std::domain_error when no visible
  // vertex is under a touch, and what PoseGesture::begin throws; nothing
  // changes on a throw. Cost: picking plus PoseGesture::begin.
  void begin(Mesh& mesh, PickIndex& index, const Camera& camera, std::optional<TouchSample> pin,
             TouchSample pivot, TouchSample a0, TouchSample b0, const PoseOptions& options = {});
  // The two fingers now: rotation about the view vector by the change of
  // the angle of b − a (the model turns with the fingers on screen), uniform
  // scale |b − a| / |b0 − a0|, and translation of the midpoint's point on
  // the view plane through the centre. Throws NonFiniteError (a sample),
  // std::invalid_argument (fingers on one point), std::logic_error (no
  // gesture). O(affected), allocates nothing.
  void update(TouchSample a, TouchSample b);
  // The 4x4 that update(a, b) applies (for scripts and tests). O(1).
  Eigen::Matrix4d transform_for(TouchSample a, TouchSample b) const;
  void end(Journal& journal) { pose_.end(journal); }
  void cancel() { pose_.cancel(); }
  const PoseGesture& pose() const { return pose_; }

 private:
  PoseGesture pose_;
  Camera camera_;
  TouchSample a0_, b0_;
};

}  // namespace pam
