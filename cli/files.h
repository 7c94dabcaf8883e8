// cli/files.h — reading the commands' inputs (PAM files, triangle meshes,
// the built-in creature) and writing their outputs, all through pam.h.
#pragma once

#include "common.h"

#include <cstdint>
#include <string>
#include <vector>

namespace pamesh::cli {

// A triangle mesh held by the tool: the arrays pam_convert_run and
// pam_mesh_refit take.
struct TriangleArrays {
  std::vector<double> positions;         // 3 per vertex
  std::vector<std::uint32_t> triangles;  // 3 per triangle
  std::size_t vertex_count() const { return positions.size() / 3; }
  std::size_t triangle_count() const { return triangles.size() / 3; }
};

// The built-in creature's size when the command line does not say. The C
// ABI's creature call takes both as plain arguments (it has no options
// struct to read defaults from), so the tool chooses them, here only.
inline constexpr std::uint32_t kCreatureLegs = 4;
inline constexpr std::uint32_t kCreatureResolution = 64;

// The built-in branching creature (§4's demo input) into `t`, through
// query-then-fill. Returns the library's status (PAM_ERR_INVALID_ARGUMENT
// for legs or resolution out of range, the message naming the limit); `t`
// is unspecified on failure. Prints nothing. Cost O(resolution^3).
pam_status make_creature(TriangleArrays& t, std::uint32_t legs, std::uint32_t resolution);

// Reads a PAM file (OBJ, PLY or OFF) for `command`. On failure prints why
// (the violated rule to stdout for a file that is not a PAM, the library's
// reason to stderr otherwise) and returns null. Cost O(file size).
MeshPtr load_pam(const std::string& command, const std::string& file);

// Reads any polygon mesh file (OBJ, PLY or OFF) as triangle arrays, every
// polygon split into a fan (so a PAM file can be a source too); the
// function the arrays go to checks that they are closed and manifold. On
// failure prints "pamesh: COMMAND: the source mesh: <reason naming the
// file>" and returns false. Cost O(file size).
bool read_triangle_mesh(const std::string& command, const std::string& path, TriangleArrays& t);

// The mesh's vertex positions (3 per vertex). Prints and returns false on failure.
bool read_positions(const pam_mesh* mesh, std::vector<double>& out);

// Whether `path` can be written, checked before any work: the path is not
// a directory and its folder exists and accepts a new file (found by
// creating and removing an empty probe file there; the outputs themselves
// are written beside the target and renamed over it, so an existing file
// is replaced, never truncated first; an existing device or FIFO passes,
// being written in place). Touches nothing else. On failure
// prints "pamesh: COMMAND: cannot write 'PATH': <reason>" and returns false.
bool check_writable(const std::string& command, const std::string& path);

// The triangle mesh as OBJ (1-based, %.17g so it reads back bit-identical),
// with `comment` in its header. Written to `<path>.partial` and renamed, so
// a failure leaves any previous file as it was (a device or FIFO is written
// in place). Prints and returns false on failure.
bool write_triangle_obj(const TriangleArrays& t, const std::string& path, const char* comment);

// The line skeleton of §3 as OBJ: one `v` per node (its barycentre), one
// `l` per arc (a region joining two nodes; a self-loop repeats the node).
// Written like write_triangle_obj.
bool write_skeleton_obj(const pam_mesh* mesh, const std::string& path);

// Saves the PAM to `output` (OBJ, PLY or OFF by extension) and, when the
// names are not empty, the skeleton OBJ and a glTF 2.0 file. Tries every
// file and prints each failure; false if any failed.
bool write_outputs(const pam_mesh* mesh, const std::string& output, const std::string& skeleton,
                   const std::string& gltf);

}  // namespace pamesh::cli
