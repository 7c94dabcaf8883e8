// libpam/sculpt — sweeping a circle along a skeletal curve: the PAM regions
// that §6 builds for a new shape or branch (polar regions at the curve's
// ends, annular regions between its loops).
#pragma once

#include "journal/journal.h"
#include "mesh/mesh.h"

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace pam {

// Resample a polyline at (about) equal arc-length steps of `spacing`: the
// first and last points are kept and the step is adjusted so it divides the
// length. `values` (one per point, may be empty) are interpolated alongside
// into `out_values`. O(n + length / spacing). Throws std::invalid_argument
// for fewer than 2 points, a zero-length curve or a spacing not positive.
std::vector<OpenMesh::Vec3d> resample_polyline(std::span<const OpenMesh::Vec3d> points,
                                               std::span<const double> values, double spacing,
                                               std::vector<double>* out_values = nullptr);

// Laplacian smoothing of a polyline's interior points, `rounds` times with
// weight 1/2 (ends kept). O(n · rounds).
void smooth_polyline(std::vector<OpenMesh::Vec3d>& points, int rounds);

// Total length of a polyline. O(n).
double polyline_length(std::span<const OpenMesh::Vec3d> points);

// The geometry of a swept tube: rib loops of the same vertex count, in
// order along the curve, each loop counter-clockwise about the curve's
// direction (so faces point outward), and optional poles before the first
// and after the last loop.
struct TubeLoops {
  std::vector<std::vector<OpenMesh::Vec3d>> loops;
  std::optional<OpenMesh::Vec3d> start_pole, end_pole;
};

// Loops of `spines` vertices around centres[i] with radius radii[i], in
// planes perpendicular to the curve, framed by parallel transport from
// `first_axis` (projected on the first plane; any vector if zero) so the
// tube does not twist. Throws std::invalid_argument for fewer than 3 spines
// or mismatched sizes. O(centres · spines).
TubeLoops sweep_circles(std::span<const OpenMesh::Vec3d> centres, std::span<const double> radii,
                        std::uint32_t spines, OpenMesh::Vec3d first_axis = OpenMesh::Vec3d(0, 0, 0));

// Append the tube to `mesh` as new vertices, edges and faces, labelled
// directly (loop edges ribs, the others spines): a closed component when
// both poles are given, else an open one whose pole-less end loop is a
// boundary of rib edges. Nothing existing changes. One LocalPatchStep.
// Returns the first new vertex id; new vertices are loops in order (loop i
// vertex k at first + i * spines + k), then the start pole, then the end
// pole. Cost O(tube). Throws std::invalid_argument (fewer than 1 loop, loops
// of unequal or < 3 size, an open tube with poles at neither end... a tube
// must end in a pole or a boundary on each side) or NonFiniteError.
std::uint32_t append_tube(Mesh& mesh, Journal* journal, const TubeLoops& tube);

// The boundary half-edge of an open tube appended at `first` whose boundary
// is loop `loop` (0 or the last), oriented as a boundary half-edge (no face).
HH tube_boundary(const Mesh& mesh, std::uint32_t first, std::uint32_t spines, std::uint32_t loop);

}  // namespace pam
