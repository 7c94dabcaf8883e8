// libpam/sculpt — the initial shape of §6 ("Initial shape creation"): a
// two-finger stroke becomes a skeletal curve with a radius at each point,
// swept into a closed PAM (polar regions at the ends, annular between).
#pragma once

#include "journal/journal.h"
#include "mesh/mesh.h"
#include "sculpt/camera.h"

#include <cstdint>
#include <span>
#include <vector>

namespace pam {

struct ShapeOptions {
  std::uint32_t spines = 24;  // vertices per rib loop (>= 3)
  // Distance between rib loops along the curve; 0: the mean rib edge length
  // (2 pi r / spines), so quads come out square.
  double loop_spacing = 0;
  int smoothing_rounds = 8;   // Laplacian rounds on the averaged touch track
};

struct ShapeResult {
  std::uint32_t first_vertex = 0, vertex_count = 0;  // the new vertices
  std::uint32_t first_face = 0, face_count = 0;
  std::uint32_t start_pole = 0, end_pole = 0;
};

// 3D form: a skeletal polyline with a radius per point. The curve is
// resampled at the loop spacing (radii interpolated), rib loops sit at the
// interior samples and poles at the first and last point. The shape is
// appended to `mesh` as a new component (the whole mesh when it was empty).
// Errors (std::invalid_argument: fewer than 2 points, sizes, radius not
// positive, options; NonFiniteError): the mesh is then unchanged.
// Changes: appends vertices, edges and faces; one journal step.
// Cost O(new elements).
ShapeResult create_shape(Mesh& mesh, Journal* journal, std::span<const OpenMesh::Vec3d> curve,
                         std::span<const double> radii, const ShapeOptions& options = {});

// Touch form: two finger tracks (paired by their parameter along each
// track) averaged and smoothed into a skeletal curve on the view plane at
// `depth` (view-space distance in front of the eye; <= 0: the depth of the
// model-space origin), the radius at each point half the distance between
// the fingers there. Throws as create_shape and for bad samples.
ShapeResult create_shape_from_touches(Mesh& mesh, Journal* journal, const Camera& camera,
                                      std::span<const TouchSample> first,
                                      std::span<const TouchSample> second, double depth,
                                      const ShapeOptions& options = {});

}  // namespace pam
