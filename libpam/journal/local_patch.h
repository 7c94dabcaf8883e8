// libpam/journal — journal steps for local topology changes (refine,
// contract, incise, attach, cap, remove: §3.1), recorded in O(touched).
//
// A LocalEdit captures, before an operation, the raw connectivity records
// (vertex: point and out-halfedge; halfedge: next, prev, to-vertex, face;
// edge: label; face: halfedge) of every element in the closed stars of the
// vertices the operation may change, and the element counts. After the
// operation it captures the same elements again plus every element created
// (ids past the old counts). Undo writes the old records back and truncates
// the arrays; redo grows them and writes the new records, so both are
// bit-identical in positions, connectivity, labels and ids.
#pragma once

#include "journal/journal.h"
#include "mesh/mesh.h"

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <unordered_set>
#include <vector>

namespace pam {

// The records of a set of elements and the element counts.
struct KernelRecords {
  struct Vertex {
    int id;
    OpenMesh::Vec3d point;
    int halfedge;
  };
  struct Halfedge {
    int id, next, prev, to, face;
  };
  struct Edge {
    int id;
    EdgeKind kind;
  };
  struct Face {
    int id, halfedge;
  };
  std::size_t n_vertices = 0, n_edges = 0, n_faces = 0;
  std::vector<Vertex> vertices;
  std::vector<Halfedge> halfedges;
  std::vector<Edge> edges;
  std::vector<Face> faces;
  std::size_t bytes() const;
};

// Element id sets (sorted, unique) whose records an edit saves.
struct ElementSet {
  std::vector<int> vertices, halfedges, edges, faces;
  void add_star(const PolyMesh& m, VH v);  // v, its half-edges, edges, faces
  void normalize();                        // sort + unique
};

KernelRecords capture(const Mesh& mesh, const ElementSet& set);
// Resize the mesh to the recorded counts, then write every record.
void restore(Mesh& mesh, const KernelRecords& records);

class LocalPatchStep final : public Step {
 public:
  LocalPatchStep(std::string name, KernelRecords before, KernelRecords after)
      : Step(std::move(name)), before_(std::move(before)), after_(std::move(after)) {}
  void undo(Mesh& mesh) override { restore(mesh, before_); }
  void redo(Mesh& mesh) override { restore(mesh, after_); }
  std::size_t bytes() const override { return sizeof(*this) + before_.bytes() + after_.bytes(); }

 private:
  KernelRecords before_, after_;
};

// Brackets one local operation: construct before touching the mesh with the
// vertices whose stars the operation may change; then either finish() (the
// step for the journal) or rollback() (exact restore after a failure).
class LocalEdit {
 public:
  LocalEdit(Mesh& mesh, std::span<const VH> vertices);
  // Save the star of v too (elements not saved yet), before the operation
  // changes any of it; elements already saved are left alone. O(star log).
  void touch(VH v);
  std::unique_ptr<Step> finish(std::string name);
  void rollback();

 private:
  Mesh& mesh_;
  ElementSet set_;    // ids saved by the constructor, sorted
  ElementSet added_;  // ids saved later by touch()
  std::unordered_set<int> have_[4];  // membership of added_'s four kinds
  std::unordered_set<int> starred_;  // vertices whose whole star is saved
  KernelRecords before_;
};

}  // namespace pam
