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
std::size_t GroupStep::bytes() const {
  std::size_t total = sizeof(GroupStep) + name().capacity();
  for (const auto& s : steps_) total += s->bytes();
  return total;
}

void Journal::checked() const {
#ifdef PAMESH_JOURNAL_CHECKS
  check_invariants();
#endif
}

void Journal::record(std::unique_ptr<Step> step) {
  const std::size_t size = step->bytes();
  if (!open_.empty()) {
    // An open group's steps count at once, so the budget sees them and the
    // group's size at its end is what was added while it was open.
    open_.back().group->add(std::move(step));
    open_.back().bytes += size;
    bytes_ += size;
    enforce_budget();
    checked();
    return;
  }
  bytes_ += size;
  push_done({std::move(step), size});
  checked();
}

void Journal::push_done(Entry entry) {
  // entry.bytes is already in bytes_.
  for (const Entry& r : redo_) bytes_ -= r.bytes;
  redo_.clear();
  undo_.push_back(std::move(entry));
  enforce_budget();
}

void Journal::record_move(const Mesh& mesh, std::string name, std::vector<std::uint32_t> ids) {
  record(std::make_unique<MoveStep>(std::move(name), mesh, std::move(ids)));
}

void Journal::replace(Mesh& mesh, Mesh replacement, std::string name) {
  std::swap(mesh, replacement);
  record(std::make_unique<SnapshotStep>(std::move(name), std::move(replacement)));
}

void Journal::recount(Entry& entry) {
  // A snapshot holds the other mesh after a swap: its size changes here and
  // only here, so the total follows it exactly.
  const std::size_t now = entry.step->bytes();
  bytes_ = bytes_ - entry.bytes + now;
  entry.bytes = now;
}

bool Journal::undo(Mesh& mesh) {
  if (!open_.empty()) throw std::logic_error("cannot undo while a journal group is open");
  if (undo_.empty()) return false;
  Entry e = std::move(undo_.back());
  undo_.pop_back();
  e.step->undo(mesh);
  recount(e);
  redo_.push_back(std::move(e));
  enforce_budget();
  checked();
  return true;
}

bool Journal::redo(Mesh& mesh) {
  if (!open_.empty()) throw std::logic_error("cannot redo while a journal group is open");
  if (redo_.empty()) return false;
  Entry e = std::move(redo_.back());
  redo_.pop_back();
  e.step->redo(mesh);
  recount(e);
  undo_.push_back(std::move(e));
  enforce_budget();
  checked();
  return true;
}

void Journal::begin_group(std::string name) {
  auto group = std::make_unique<GroupStep>(std::move(name));
  const std::size_t size = group->bytes();
  open_.push_back({std::move(group), size});
  bytes_ += size;
  enforce_budget();
  checked();
}

void Journal::end_group() {
  if (open_.empty()) throw std::logic_error("end_group without a matching begin_group");
  OpenGroup g = std::move(open_.back());
  open_.pop_back();
  if (g.group->empty()) {
    bytes_ -= g.bytes;
  } else if (!open_.empty()) {
    // Nested: the inner group joins the outer one, already counted.
    open_.back().group->add(std::move(g.group));
    open_.back().bytes += g.bytes;
  } else {
    push_done({std::move(g.group), g.bytes});
  }
  checked();
}

void Journal::cancel_group(Mesh& mesh) {
  if (open_.empty()) throw std::logic_error("cancel_group without a matching begin_group");
  OpenGroup g = std::move(open_.back());
  open_.pop_back();
  bytes_ -= g.bytes;
  g.group->undo(mesh);
  checked();
}

void Journal::absorb(Journal&& other, std::string name) {
  if (!other.open_.empty()) throw std::logic_error("cannot absorb a journal with an open group");
  if (other.undo_.empty()) return;
  auto group = std::make_unique<GroupStep>(std::move(name));
  for (Entry& e : other.undo_) group->add(std::move(e.step));
  other.clear();
  record(std::move(group));
}

void Journal::set_budget(std::size_t bytes) {
  budget_ = bytes;
  enforce_budget();
  checked();
}

void Journal::enforce_budget() {
  // Oldest undo steps first, then the redo steps farthest from the present
  // (the front of redo_). The most recent undo step, the next redo step and
  // open groups stay: what the user just did or undid is never lost to the
  // budget. Only a budget of 0, which asks for no undo at all, drops them.
  const std::size_t keep = budget_ == 0 ? 0 : 1;
  while (bytes_ > budget_ && undo_.size() > keep) {
    bytes_ -= undo_.front().bytes;
    undo_.pop_front();
  }
  while (bytes_ > budget_ && redo_.size() > keep) {
    bytes_ -= redo_.front().bytes;
    redo_.pop_front();
  }
}

void Journal::clear() {
  if (!open_.empty()) throw std::logic_error("cannot clear the journal while a group is open");
  undo_.clear();
  redo_.clear();
  bytes_ = 0;
  checked();
}

void Journal::check_invariants() const {
  auto fail = [](const std::string& what) { throw std::logic_error("journal invariant: " + what); };
  std::size_t sum = 0;
  auto add = [&](const char* where, std::size_t i, const Step& step, std::size_t counted) {
    if (step.bytes() != counted)
      fail(std::string(where) + " step " + std::to_string(i) + " (" + step.name() + ") counted " +
           std::to_string(counted) + " bytes but holds " + std::to_string(step.bytes()));
    sum += counted;
  };
  for (std::size_t i = 0; i < undo_.size(); ++i) add("undo", i, *undo_[i].step, undo_[i].bytes);
  for (std::size_t i = 0; i < redo_.size(); ++i) add("redo", i, *redo_[i].step, redo_[i].bytes);
  for (std::size_t i = 0; i < open_.size(); ++i) add("open group", i, *open_[i].group, open_[i].bytes);
  if (sum != bytes_)
    fail("total " + std::to_string(bytes_) + " bytes but the steps add up to " + std::to_string(sum));
  // Over budget only by what may not be dropped: the newest undo step, the
  // next redo step and the open groups.
  const std::size_t keep = budget_ == 0 ? 0 : 1;
  if (bytes_ > budget_ && redo_.size() > keep) fail("over budget with redo steps left to drop");
  if (bytes_ > budget_ && undo_.size() > keep) fail("over budget with old undo steps left to drop");
}

}  // namespace pam
