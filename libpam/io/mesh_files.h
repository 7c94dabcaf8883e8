// libpam/io — OBJ, PLY and OFF with exact double precision, keeping every
// face as written; labels are recomputed on load (§3). (Not OpenMesh's IO: its
// 9.0 readers and writers round coordinates to float.)
#pragma once

#include "mesh/build_mesh.h"
#include "mesh/errors.h"
#include "mesh/label.h"
#include "mesh/mesh.h"

#include <stdexcept>
#include <string>

namespace pam {

// IoError (missing/unreadable/unwritable file, unsupported extension): see
// mesh/errors.h.

// Read a polygon mesh (.obj, .ply, .off; extension case-insensitive) as
// arrays, faces and vertices in file order. Every face of 3 or more corners
// is kept as written (any degree, repeated or non-manifold corners included)
// so that check_polygons can name what is wrong with file ids; a face of
// fewer than 3 corners is a format error (naming the line, or the PLY face). PLY may be ASCII or
// binary; OFF must be ASCII. Throws IoError for a missing, unreadable or
// malformed file (naming the path and, for text, the line) or an unknown
// extension. Cost O(file size).
PolygonArrays read_polygons(const std::string& path);

// read_polygons + build_pam. Throws IoError or build_pam's errors.
Mesh load_mesh(const std::string& path, const LabelOptions& options = {});

// Write .obj, .ply (ASCII) or .off: vertices and faces in id order, each
// coordinate in the shortest decimal form that reads back bit-identical.
// Writes `<path>.partial` and renames it over `path`, so a failure leaves any
// previous file intact. Throws IoError (unknown extension, unwritable
// location). Cost O(V + F).
void save_mesh(const Mesh& mesh, const std::string& path);

// The same for polygon arrays of any face degree (pole quadrangulation and
// Catmull-Clark results, which are not PAMs): same formats, number forms
// and `.partial`-then-rename. Throws std::invalid_argument for inconsistent
// arrays (positions not whole vertices, sizes not adding up to the indices,
// a face below 3 corners, an index beyond the vertices), IoError as
// save_mesh. Cost O(V + F log F).
void save_polygons(const PolygonArrays& mesh, const std::string& path);

}  // namespace pam
