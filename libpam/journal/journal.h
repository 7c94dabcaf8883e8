// libpam/journal — the undo journal: steps, groups, undo/redo and a memory
// budget. Steps that only move vertices store ids and old positions; whole-mesh
// steps store the previous mesh; topology operations add their own Step
// subclass recording what they removed and created (O(touched)).
//
// Accounting is exact by construction: the journal keeps, beside each step,
// the size it counted for it, and its total is always the sum of those
// counted sizes (open groups included). A step whose size changes when it is
// undone or redone (a snapshot swaps a larger mesh for a smaller one) is
// re-counted right then, so a dropped step always subtracts what was added.
#pragma once

#include "mesh/mesh.h"

#include <cstddef>
#include <deque>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace pam {

// One undoable change. undo() and redo() must restore bit-identical state;
// each is called only in the state the other left.
class Step {
 public:
  explicit Step(std::string name) : name_(std::move(name)) {}
  virtual ~Step() = default;
  virtual void undo(Mesh& mesh) = 0;
  virtual void redo(Mesh& mesh) = 0;
  // Memory held now. May change only in undo() and redo() (the journal
  // re-counts the step after each).
  virtual std::size_t bytes() const = 0;
  const std::string& name() const { return name_; }

 private:
  std::string name_;
};

// Vertex moves: the ids and the positions they do not currently have; undo
// and redo both swap, so the round trip is exact. ids empty = all vertices.
class MoveStep final : public Step {
 public:
  // Captures the current positions of `ids` (all vertices when empty; repeats
  // allowed); call before moving them. Cost O(k log k) for k ids.
  MoveStep(std::string name, const Mesh& mesh, std::vector<std::uint32_t> ids);
  void undo(Mesh& mesh) override { swap(mesh); }
  void redo(Mesh& mesh) override { swap(mesh); }
  std::size_t bytes() const override;

 private:
  void swap(Mesh& mesh);
  std::vector<std::uint32_t> ids_;
  std::vector<OpenMesh::Vec3d> positions_;
};

// Whole-mesh replacement: holds the mesh that is not current.
class SnapshotStep final : public Step {
 public:
  SnapshotStep(std::string name, Mesh other) : Step(std::move(name)), other_(std::move(other)) {}
  void undo(Mesh& mesh) override { std::swap(mesh, other_); }
  void redo(Mesh& mesh) override { std::swap(mesh, other_); }
  std::size_t bytes() const override { return sizeof(*this) + other_.memory_bytes(); }

 private:
  Mesh other_;
};

// Several steps undone and redone as one (a gesture).
class GroupStep final : public Step {
 public:
  explicit GroupStep(std::string name) : Step(std::move(name)) {}
  void undo(Mesh& mesh) override;
  void redo(Mesh& mesh) override;
  // The sum over the steps it holds (their sizes may change on undo/redo).
  // Cost O(steps).
  std::size_t bytes() const override;
  void add(std::unique_ptr<Step> step) { steps_.push_back(std::move(step)); }
  bool empty() const { return steps_.empty(); }

 private:
  std::vector<std::unique_ptr<Step>> steps_;
};

class Journal {
 public:
  static constexpr std::size_t kDefaultBudget = std::size_t{256} << 20;

  // Append a step describing a change already applied (or about to be: a
  // step's constructor captures the state it must restore). Clears redo.
  // Inside a group the step joins the group. Cost O(1) amortised.
  void record(std::unique_ptr<Step> step);

  // Convenience for the common cases (one line per operation):
  //   journal.record_move(mesh, "name", ids);   // then move the vertices
  //   journal.replace(mesh, std::move(new_mesh), "name");
  void record_move(const Mesh& mesh, std::string name, std::vector<std::uint32_t> ids);
  void replace(Mesh& mesh, Mesh replacement, std::string name);

  bool can_undo() const { return !undo_.empty(); }
  bool can_redo() const { return !redo_.empty(); }
  // Return false when there is nothing to undo/redo; throw std::logic_error
  // inside an open group.
  bool undo(Mesh& mesh);
  bool redo(Mesh& mesh);

  void begin_group(std::string name);
  // Throws std::logic_error without an open group.
  void end_group();
  std::size_t group_depth() const { return open_.size(); }
  // Undo every step of the innermost open group (newest first) and drop it,
  // so the mesh is exactly as it was at that begin_group (a cancelled
  // gesture). Redo steps cleared by the group's steps stay cleared. Throws
  // std::logic_error without an open group. Cost: the group's undo.
  void cancel_group(Mesh& mesh);

  // Move every undo step of `other` (oldest first) into one group step of
  // this journal named `name` (nothing if `other` is empty). Lets an
  // operation made of several steps run on a scratch journal, roll back
  // through it on failure, and land as one step on success.
  void absorb(Journal&& other, std::string name);
  // Undo every step (for rolling back a scratch journal). Throws
  // std::logic_error inside an open group.
  void undo_all(Mesh& mesh) {
    while (undo(mesh)) {
    }
  }

  // The budget drops the oldest undo steps, then the redo steps farthest from
  // the present, until bytes() <= budget() — but never the most recent undo
  // step, the next redo step nor an open group: the last change can always be
  // undone (and the last undo redone), so bytes() may exceed the budget by
  // those. A budget of 0 disables undo: every finished step is dropped.
  // Applied after every record, undo, redo and end of group. Cost O(dropped).
  void set_budget(std::size_t bytes);
  std::size_t budget() const { return budget_; }
  // Memory held by every step, open groups included (exact: see the header).
  std::size_t bytes() const { return bytes_; }
  std::size_t undo_count() const { return undo_.size(); }
  std::size_t redo_count() const { return redo_.size(); }
  const std::string* undo_name() const {
    return undo_.empty() ? nullptr : &undo_.back().step->name();
  }
  void clear();

  // Checks the accounting invariant: bytes() is the sum of the counted sizes,
  // each counted size is the step's current bytes(), and the budget holds as
  // documented at set_budget. Throws std::logic_error naming what is off.
  // Cost O(steps). Runs after every journal operation when the library is
  // built with PAMESH_JOURNAL_CHECKS (the sanitizer build); tests call it too.
  void check_invariants() const;

 private:
  // A step and the size the journal counted for it.
  struct Entry {
    std::unique_ptr<Step> step;
    std::size_t bytes;
  };
  // An open group and what it holds so far (counted in bytes_ while open).
  struct OpenGroup {
    std::unique_ptr<GroupStep> group;
    std::size_t bytes;
  };
  void push_done(Entry entry);
  void enforce_budget();
  void recount(Entry& entry);
  void checked() const;
  std::deque<Entry> undo_;
  std::deque<Entry> redo_;  // back() is the next redo
  std::vector<OpenGroup> open_;
  std::size_t bytes_ = 0;
  std::size_t budget_ = kDefaultBudget;
};

}  // namespace pam
