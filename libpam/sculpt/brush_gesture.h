// libpam/sculpt — sculpting and smoothing as interactive gestures (§6
// "Sculpting and Smoothing": "two-finger spreading and gathering gestures
// sculpt the shape, creating dents or bumps ... The PAM structure makes it
// easy to find the rib loops that are closest to the touch points and
// affected by the contouring ... A patting gesture is used for smoothing.")
//
// begin() finds the vertices within the brush's reach once (a walk over the
// rib and spine edges from the touched vertex, O(affected · valence)) and
// captures their positions, normals and fall-off weights; update() writes
// them from the captured positions (never accumulating), allocates nothing
// and costs O(affected); end() writes one journal step, cancel() restores
// bit for bit.
#pragma once

#include "journal/journal.h"
#include "mesh/mesh.h"
#include "sculpt/camera.h"
#include "sculpt/pick_index.h"

#include <cstdint>
#include <span>
#include <vector>

namespace pam {

enum class BrushMode : std::uint8_t {
  // Displace along the begin normals: update(amount) with amount > 0 a bump,
  // < 0 a dent (model units at the brush centre).
  Displace = 0,
  // Laplacian smoothing along the rib loops ("contour the model along ...
  // the ribs"): each vertex moves towards the mean of its two rib
  // neighbours; update(amount) with amount in [0, 1] the fraction at the
  // centre.
  SmoothRibs = 1,
};

struct BrushOptions {
  BrushMode mode = BrushMode::Displace;
  // Smoothing iterations computed at begin (the target of amount = 1).
  std::uint32_t smooth_iterations = 3;
  // Touch form: pick radius (pixels).
  double pick_pixels = 40;
};

class BrushGesture {
 public:
  // Starts a brush stroke at vertex `centre` (not a pole) with reach
  // `radius` (model units): the affected vertices are those connected to
  // the centre through rib and spine edges whose begin positions lie within
  // `radius` of the centre's; their weight is the fall-off
  // (1 − (d / radius)²)², d the distance to the centre. Cost O(affected ·
  // valence) plus smoothing's O(iterations · affected). Throws
  // OutOfRangeError (bad id), std::invalid_argument (a pole, radius not
  // positive and finite), std::logic_error (already active). Nothing changes
  // on a throw.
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
  void cancel();
  bool active() const { return mesh_ != nullptr; }

  std::uint64_t stamp() const { return stamp_; }
  // The vertices written since `stamp` (a view valid until the next begin).
  std::span<const std::uint32_t> changed_since(std::uint64_t stamp) const;
  std::span<const std::uint32_t> affected() const { return ids_; }
  std::span<const double> weights() const { return weight_; }

 private:
  void write_begin_positions();
  Mesh* mesh_ = nullptr;
  std::uint64_t topology_revision_ = 0;
  BrushMode mode_ = BrushMode::Displace;
  std::vector<std::uint32_t> ids_;
  std::vector<double> weight_;
  std::vector<OpenMesh::Vec3d> begin_pos_, direction_;  // direction: normal, or smoothing offset
  std::uint64_t stamp_ = 0, written_stamp_ = 0;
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
  // centre. SmoothRibs: the fraction |change of spread| / spread at begin,
  // at most 1. Throws NonFiniteError for a non-finite sample. O(affected),
  // allocates nothing.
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

}  // namespace pam
