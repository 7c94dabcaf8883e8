// libpam/sculpt — sculpting and smoothing as interactive gestures (§6
// "Sculpting and Smoothing": "two-finger spreading and gathering gestures
// sculpt the shape, creating dents or bumps ... A patting gesture is used
// for smoothing. 5000 vertices affected by sculpting are determined within
// 0.02 sec.")
//
// begin() finds the vertices within the brush's reach once (a walk over the
// mesh edges from the touched vertex on flat arrays, O(affected · valence))
// and captures their positions, directions and fall-off weights; update()
// writes them from the captured positions (never accumulating), allocates
// nothing and costs O(affected); end() writes one journal step, cancel()
// restores bit for bit.
#pragma once

#include "journal/journal.h"
#include "mesh/mesh.h"
#include "sculpt/camera.h"
#include "sculpt/gesture_capture.h"
#include "sculpt/mirror_plane.h"
#include "sculpt/pick_index.h"

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace pam {

enum class BrushMode : std::uint8_t {
  // Displace along the begin normals (each vertex's face corners' area
  // vectors summed, found in the same walk that finds the vertices):
  // update(amount) with amount > 0 a bump, < 0 a dent (model units at the
  // brush centre).
  Displace = 0,
  // Laplacian smoothing along the rib loops: each vertex moves towards the
  // mean of its rib neighbours; update(amount) with amount in [0, 1] the
  // fraction at the centre.
  SmoothRibs = 1,
  // Patting (§6 "A patting gesture is used for smoothing"): the umbrella
  // Laplacian over all neighbours with Taubin's shrink compensation (a
  // smoothing step λ = 0.6307 then an inflating step μ = −0.6732 per
  // iteration), so bumps and noise flatten while the volume is kept;
  // update(amount) as SmoothRibs.
  Smooth = 2,
};

struct BrushOptions {
  BrushMode mode = BrushMode::Displace;
  // Smoothing iterations computed at begin (the target of amount = 1).
  std::uint32_t smooth_iterations = 3;
  // Touch form: pick radius (pixels).
  double pick_pixels = 40;
  // PatGesture: the fraction of the way to the smoothed shape each pat
  // goes, in (0, 1].
  double pat_fraction = 0.35;
  // Mirror mode: the same brush also at the reflection of its centre
  // across the plane, in the same gesture (see BrushGesture::begin).
  std::optional<MirrorPlane> mirror;
};

class BrushGesture {
 public:
  // Starts a brush stroke at vertex `centre` (not a pole) with reach
  // `radius` (model units): the affected vertices are those connected to
  // the centre through mesh edges whose begin positions lie within `radius`
  // of the centre's; their weight is the fall-off (1 − (d / radius)²)², d
  // the distance to the centre. With options.mirror the twin brush starts at
  // the non-pole vertex nearest the centre's reflection (its own normals
  // and smoothing, so on a mirror-symmetric mesh the result is symmetric)
  // unless its vertices meet the first's: then there is no twin and
  // mirrored() is false. Cost O(affected · valence) plus smoothing's
  // O(iterations · affected · valence), plus O(V) for the twin's nearest
  // vertex; scratch arrays of V entries are kept between gestures. Throws
  // OutOfRangeError (bad id), std::invalid_argument (a pole, radius not
  // positive and finite, a bad mirror plane or pat_fraction),
  // std::logic_error (already active). Nothing changes on a throw.
  void begin(Mesh& mesh, std::uint32_t centre, double radius, const BrushOptions& options = {});
  // Touch form: the centre is the visible vertex under `touch` (the two
  // fingers' midpoint); the radius is the world length on the view plane
  // through it of `radius_pixels` (e.g. half the fingers' spread). Throws
  // as make_camera for a bad camera, std::domain_error when no visible
  // vertex is under the touch, and as begin.
  void begin(Mesh& mesh, PickIndex& index, const Camera& camera, TouchSample touch, double radius_pixels,
             const BrushOptions& options = {});
  // Per frame (see BrushMode). Throws NonFiniteError for a non-finite
  // amount, std::logic_error without a gesture or after a topology change;
  // nothing changes on a throw. O(affected), allocates nothing.
  void update(double amount);
  // One journal step ("sculpt" or "smooth") over the affected vertices with
  // their begin positions. O(affected log affected). Throws
  // std::logic_error without a gesture or after a connectivity change.
  void end(Journal& journal);
  // Restores the begin positions bit for bit. No-op without a gesture;
  // after a connectivity change it only ends the gesture.
  void cancel() { capture_.cancel(); }
  bool active() const { return capture_.active(); }

  std::uint64_t stamp() const { return capture_.stamp(); }
  // The vertices written since `stamp` (a view valid until the next begin).
  std::span<const std::uint32_t> changed_since(std::uint64_t stamp) const { return capture_.changed_since(stamp); }
  // The first brush's vertices (centre first), then the twin's.
  std::span<const std::uint32_t> affected() const { return capture_.ids(); }
  std::span<const double> weights() const { return weight_; }
  // Whether the mirrored twin is part of this gesture; its centre.
  bool mirrored() const { return twin_begin_ < weight_.size(); }
  std::uint32_t twin_centre() const { return mirrored() ? capture_.ids()[twin_begin_] : 0; }

 private:
  // Appends the vertices within `radius` of `centre` (marked `gen`); false
  // when one is already marked `avoid` (the twin meets the first brush).
  // With `normals`, also appends each collected vertex's unit normal.
  bool collect(const Mesh& mesh, std::uint32_t centre, double radius, std::uint32_t gen, std::uint32_t avoid,
               std::vector<std::uint32_t>& ids, std::vector<OpenMesh::Vec3d>& pos,
               std::vector<OpenMesh::Vec3d>* normals);
  GestureCapture capture_;
  BrushMode mode_ = BrushMode::Displace;
  std::vector<double> weight_;
  std::vector<OpenMesh::Vec3d> direction_;  // normal, or smoothing offset
  std::size_t twin_begin_ = 0;
  // Scratch kept between gestures: a vertex's mark (the generation that
  // collected it) and its index in the affected list.
  GenerationMarks mark_;
  std::vector<std::uint32_t> local_;
  std::size_t reserve_ = 0;  // the largest affected count so far
};

// Two-finger sculpting (§6: "If both fingers are inside the model,
// two-finger spreading and gathering gestures sculpt the shape, creating
// dents or bumps, respectively"). Built on BrushGesture.
class BrushTouchGesture {
 public:
  // The brush centre is the visible vertex under the fingers' midpoint, its
  // reach the fingers' spread |b0 − a0| measured on the view plane there.
  // Throws as BrushGesture's touch form, and std::invalid_argument when the
  // fingers are less than a pixel apart. Nothing changes on a throw.
  void begin(Mesh& mesh, PickIndex& index, const Camera& camera, TouchSample a0, TouchSample b0,
             const BrushOptions& options = {});
  // Displace: the amount is how far the fingers gathered (> 0, a bump) or
  // spread (< 0, a dent), in model units on the view plane through the
  // centre. SmoothRibs and Smooth: the fraction |change of spread| / spread
  // at begin, at most 1. Throws NonFiniteError for a non-finite sample.
  // O(affected), allocates nothing.
  void update(TouchSample a, TouchSample b);
  // The amount update(a, b) applies. O(1).
  double amount_for(TouchSample a, TouchSample b) const;
  void end(Journal& journal) { brush_.end(journal); }
  void cancel() { brush_.cancel(); }
  const BrushGesture& brush() const { return brush_; }

 private:
  BrushGesture brush_;
  BrushMode mode_ = BrushMode::Displace;
  double spread0_pixels_ = 1, model_per_pixel_ = 1;
  TouchSample a0_, b0_;
};

// Patting (§6 "A patting gesture is used for smoothing"): each tap of the
// finger on the spot smooths it a little more. Built on BrushGesture.
class PatGesture {
 public:
  // The brush centre is the visible vertex under `tap`, its reach
  // `radius_pixels` on the view plane there. The mode is options.mode when
  // it is a smoothing mode (Smooth or SmoothRibs), else Smooth. Throws as
  // BrushGesture's touch form, and std::invalid_argument for a pat_fraction
  // outside (0, 1]. Nothing changes on a throw.
  void begin(Mesh& mesh, PickIndex& index, const Camera& camera, TouchSample tap, double radius_pixels,
             const BrushOptions& options = {});
  // After `pats` pats the amount is 1 − (1 − f)^pats, f = pat_fraction (0
  // pats: the begin shape). Throws std::logic_error without a gesture.
  // O(affected), allocates nothing.
  void update(std::uint32_t pats);
  // The amount update(pats) applies. O(1).
  double amount_for(std::uint32_t pats) const;
  void end(Journal& journal) { brush_.end(journal); }
  void cancel() { brush_.cancel(); }
  bool active() const { return brush_.active(); }
  const BrushGesture& brush() const { return brush_; }

 private:
  BrushGesture brush_;
  double fraction_ = 0.35;
};

}  // namespace pam
