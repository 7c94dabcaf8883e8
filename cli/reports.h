// cli/reports.h — what the commands print about a mesh: its summary
// (counts, validity, the structure of §3), the conversion's quality report
// (§4) and the before/after shape of the §5 edits.
#pragma once

#include "common.h"

#include <cstddef>

namespace pamesh::cli {

// Counts, validation and the derived structure of §3 on stdout; with
// `list_skeleton`, every skeleton node and arc too. Returns false when the
// mesh is not a valid PAM (the rule is printed) or a query failed (the
// reason goes to stderr). Cost O(mesh).
bool print_summary(const pam_mesh* mesh, bool list_skeleton);

// The conversion's quality report as aligned "name: value" lines on stdout;
// distances as percentages of the input's bounding-box diagonal, or "not
// measured" when `distance_measured` is false.
void print_report(const pam_convert_report& r, bool distance_measured);

// The mesh's size and the shape of its line skeleton, before and after an edit.
struct Shape {
  pam_counts counts{};
  std::size_t junctions = 0;
};

// Fills `s` from the mesh; prints the library's reason and returns false on failure.
bool read_shape(const pam_mesh* mesh, Shape& s);

// "NAME: BEFORE -> AFTER".
void print_change(const char* name, std::size_t before, std::size_t after);

// Prints the skeleton's nodes and arcs before and after, and returns
// whether its topology is the same: subdivision only puts new loop nodes
// into arcs, which keeps the poles, the junctions and nodes - arcs (the
// graph's Euler characteristic: with the same pieces, the same number of
// cycles).
bool print_skeleton_change(const Shape& a, const Shape& b);

}  // namespace pamesh::cli
