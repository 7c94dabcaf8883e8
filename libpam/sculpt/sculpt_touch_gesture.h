// libpam/sculpt — the two-finger sculpting gesture of §6 "Sculpting and
// Smoothing", dispatched by what the fingers first touch: "If both fingers
// are inside the model, two-finger spreading and gathering gestures sculpt
// the shape, creating dents or bumps, respectively. If the gesture starts
// with both fingers touching background, we smoothly contour the model
// along both sides of the ribs. If the gesture starts with one finger
// touching model and another touching background, we contour only along
// one side."
#pragma once

#include "journal/journal.h"
#include "mesh/mesh.h"
#include "sculpt/brush_gesture.h"
#include "sculpt/camera.h"
#include "sculpt/contour_gesture.h"
#include "sculpt/pick_index.h"

#include <cstdint>
#include <span>

namespace pam {

enum class SculptKind : std::uint8_t {
  Bump = 0,            // both fingers on the model: BrushTouchGesture (gather: bump, spread: dent)
  Contour = 1,         // both on the background: ContourGesture, both sides
  ContourOneSide = 2,  // one on the model, one off: ContourGesture towards the outside finger
};

struct SculptTouchOptions {
  BrushOptions brush;      // the bump / dent brush
  ContourOptions contour;  // the contour (its pick_pixels picks the model finger's vertex)
  // Both fingers on the background: the centre loop is that of the visible
  // vertex nearest (on screen) the fingers' midpoint within this many
  // pixels; 0: the fingers' spread.
  double contour_pick_pixels = 0;
};

class SculptTouchGesture {
 public:
  // A finger is on the model when the ray through it hits the surface
  // (pick_surface). Both on: a BrushTouchGesture from (a0, b0). Both off:
  // a ContourGesture at the loop of the visible vertex nearest the
  // midpoint, both sides. One on: a ContourGesture at the loop of the
  // visible vertex under the model finger, side = the world direction on
  // the view plane (through that vertex) from the model finger to the
  // outside one. The contour's anisotropic axis is the fingers' initial
  // direction b0 − a0 on that view plane. `index` is synced here. Throws
  // NonFiniteError (a sample), std::invalid_argument (a bad camera, fingers
  // less than a pixel apart, bad options), std::domain_error (no visible
  // vertex where one is needed), std::logic_error (already active); nothing
  // changes on a throw. Cost: two ray casts, the pick (O(V) when the
  // midpoint misses the model), and the chosen gesture's begin.
  void begin(Mesh& mesh, PickIndex& index, const Camera& camera, TouchSample a0, TouchSample b0,
             const SculptTouchOptions& options = {});
  // The fingers now. Bump: BrushTouchGesture::update. Contour: scale
  // |b − a| / |b0 − a0| at the centre loop. Throws NonFiniteError (a
  // sample), std::invalid_argument (the fingers on one point, contour),
  // std::logic_error (no gesture); nothing changes on a throw.
  // O(affected), allocates nothing.
  void update(TouchSample a, TouchSample b);
  // The contour scale update(a, b) applies. O(1).
  double scale_for(TouchSample a, TouchSample b) const;
  void end(Journal& journal);
  void cancel();
  bool active() const;
  SculptKind kind() const { return kind_; }

  // Change reporting as the tools': the stamp grows with every update and
  // cancel, across gestures of either kind; changed_since(s) lists the
  // vertices written after stamp s. O(1).
  std::uint64_t stamp() const;
  std::span<const std::uint32_t> changed_since(std::uint64_t stamp) const;
  std::span<const std::uint32_t> affected() const;
  const BrushTouchGesture& brush() const { return brush_; }
  const ContourGesture& contour() const { return contour_; }

 private:
  BrushTouchGesture brush_;
  ContourGesture contour_;
  SculptKind kind_ = SculptKind::Bump;
  double spread0_pixels_ = 1;
};

}  // namespace pam
