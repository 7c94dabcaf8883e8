// libpam/journal — undo/redo with groups and a memory budget.
#include "journal/journal.h"

#include <algorithm>
#include <stdexcept>

namespace pam {

MoveStep::MoveStep(std::string name, const Mesh& mesh, std::vector<std::uint32_t> ids)
    : Step(std::move(name)), ids_(std::move(ids)) {
  // One entry per vertex, so swapping in any order restores it exactly even
  // when the caller moved a vertex twice.
  std::sort(ids_.begin(), ids_.end());
  ids_.erase(std::unique(ids_.begin(), ids_.end()), ids_.end());
  const auto* p = mesh.poly().points();
  if (ids_.empty()) {
    positions_.assign(p, p + mesh.n_vertices());
  } else {
    positions_.reserve(ids_.size());
    for (std::uint32_t v : ids_) positions_.push_back(p[v]);
  }
}

void MoveStep::swap(Mesh& mesh) {
  // Swapping (rather than re-applying deltas) makes undo/redo bit-exact.
  const auto* p = mesh.poly().points();
  if (ids_.empty()) {
    for (std::size_t i = 0; i < positions_.size(); ++i) {
      OpenMesh::Vec3d cur = p[i];
      mesh.set_point(VH(int(i)), positions_[i]);
      positions_[i] = cur;
    }
  } else {
    for (std::size_t i = 0; i < ids_.size(); ++i) {
      OpenMesh::Vec3d cur = p[ids_[i]];
      mesh.set_point(VH(int(ids_[i])), positions_[i]);
      positions_[i] = cur;
    }
  }
}

std::size_t MoveStep::bytes() const {
  return sizeof(*this) + ids_.capacity() * sizeof(std::uint32_t) +
         positions_.capacity() * sizeof(OpenMesh::Vec3d) + name().capacity();
}

void GroupStep::undo(Mesh& mesh) {
  for (auto it = steps_.rbegin(); it != steps_.rend(); ++it) (*it)->undo(mesh);
}
void GroupStep::redo(Mesh& mesh) {
  for (auto& s : steps_) s->redo(mesh);
}
void GroupStep::add(std::unique_ptr<Step> step) {
  bytes_ += step->bytes();
  steps_.push_back(std::move(step));
}

void Journal::record(std::unique_ptr<Step> step) {
  if (!open_.empty()) {
    open_.back()->add(std::move(step));
    return;
  }
  push_done(std::move(step));
}

void Journal::push_done(std::unique_ptr<Step> step) {
  for (auto& r : redo_) bytes_ -= r->bytes();
  redo_.clear();
  bytes_ += step->bytes();
  undo_.push_back(std::move(step));
  enforce_budget();
}

void Journal::record_move(const Mesh& mesh, std::string name, std::vector<std::uint32_t> ids) {
  record(std::make_unique<MoveStep>(std::move(name), mesh, std::move(ids)));
}

void Journal::replace(Mesh& mesh, Mesh replacement, std::string name) {
  std::swap(mesh, replacement);
  record(std::make_unique<SnapshotStep>(std::move(name), std::move(replacement)));
}

bool Journal::undo(Mesh& mesh) {
  if (!open_.empty()) throw std::logic_error("cannot undo while a journal group is open");
  if (undo_.empty()) return false;
  std::unique_ptr<Step> s = std::move(undo_.back());
  undo_.pop_back();
  s->undo(mesh);
  redo_.push_back(std::move(s));
  return true;
}

bool Journal::redo(Mesh& mesh) {
  if (!open_.empty()) throw std::logic_error("cannot redo while a journal group is open");
  if (redo_.empty()) return false;
  std::unique_ptr<Step> s = std::move(redo_.back());
  redo_.pop_back();
  s->redo(mesh);
  undo_.push_back(std::move(s));
  return true;
}

void Journal::begin_group(std::string name) {
  open_.push_back(std::make_unique<GroupStep>(std::move(name)));
}

void Journal::end_group() {
  if (open_.empty()) throw std::logic_error("end_group without a matching begin_group");
  std::unique_ptr<GroupStep> g = std::move(open_.back());
  open_.pop_back();
  if (g->empty()) return;
  record(std::move(g));
}

void Journal::absorb(Journal&& other, std::string name) {
  if (other.undo_.empty()) return;
  auto group = std::make_unique<GroupStep>(std::move(name));
  for (auto& step : other.undo_) group->add(std::move(step));
  other.undo_.clear();
  other.redo_.clear();
  other.bytes_ = 0;
  record(std::move(group));
}

void Journal::set_budget(std::size_t bytes) {
  budget_ = bytes;
  enforce_budget();
}

void Journal::enforce_budget() {
  // Drop undo history oldest-first, then redo history farthest-first.
  while (bytes_ > budget_ && !undo_.empty()) {
    bytes_ -= undo_.front()->bytes();
    undo_.pop_front();
  }
  while (bytes_ > budget_ && !redo_.empty()) {
    bytes_ -= redo_.front()->bytes();
    redo_.erase(redo_.begin());
  }
}

void Journal::clear() {
  if (!open_.empty()) throw std::logic_error("cannot clear the journal while a group is open");
  undo_.clear();
  redo_.clear();
  bytes_ = 0;
}

}  // namespace pam
