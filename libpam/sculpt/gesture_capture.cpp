// libpam/sculpt — the capture / restore / journal contract shared by the §6
// gestures.
#include "sculpt/gesture_capture.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace pam {

Camera checked_camera(const Camera& camera) {
  std::array<double, 16> view{}, projection{};
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      view[std::size_t(4 * r + c)] = camera.view(r, c), projection[std::size_t(4 * r + c)] = camera.projection(r, c);
  return make_camera(view, projection, camera.width, camera.height);
}

std::uint32_t GenerationMarks::next(std::size_t size) {
  if (mark_.size() < size) mark_.resize(size, 0);
  if (generation_ == ~std::uint32_t(0)) std::fill(mark_.begin(), mark_.end(), 0), generation_ = 0;
  return ++generation_;
}

void GestureCapture::start(Mesh& mesh, std::vector<std::uint32_t> ids, std::vector<OpenMesh::Vec3d> begin_pos) {
  ids_ = std::move(ids);
  begin_pos_ = std::move(begin_pos);
  written_stamp_ = stamp_;
  topology_revision_ = mesh.topology_revision();
  mesh_ = &mesh;
}

void GestureCapture::recycle(std::vector<std::uint32_t>& ids, std::vector<OpenMesh::Vec3d>& begin_pos) {
  if (mesh_) return;
  ids.swap(ids_), begin_pos.swap(begin_pos_);
  ids.clear(), begin_pos.clear();
}

Mesh& GestureCapture::live(const char* what) const {
  if (!mesh_) throw std::logic_error(std::string(what) + " without begin");
  if (mesh_->topology_revision() != topology_revision_)
    throw std::logic_error(std::string("the mesh's connectivity changed during the gesture (") + what +
                           "); cancel it");
  return *mesh_;
}

void GestureCapture::wrote() {
  mesh_->positions_changed();
  written_stamp_ = ++stamp_;
}

void GestureCapture::write(const std::vector<OpenMesh::Vec3d>& pos) {
  PolyMesh& m = mesh_->poly();
  for (std::size_t k = 0; k < ids_.size(); ++k) m.point(VH(int(ids_[k]))) = pos[k];
  mesh_->positions_changed();
}

void GestureCapture::end(Journal& journal, const char* name) {
  Mesh& mesh = live("end");
  // A MoveStep captures the current positions as the "before": put the
  // begin positions back, record, then write the final ones again.
  const PolyMesh& m = mesh.poly();
  std::vector<OpenMesh::Vec3d> final_pos(ids_.size());
  for (std::size_t k = 0; k < ids_.size(); ++k) final_pos[k] = m.point(VH(int(ids_[k])));
  write(begin_pos_);
  try {
    journal.record_move(mesh, name, ids_);
  } catch (...) {
    write(final_pos);
    throw;
  }
  write(final_pos);
  mesh_ = nullptr;
}

void GestureCapture::cancel() {
  if (!mesh_) return;
  if (mesh_->topology_revision() != topology_revision_) {  // another mesh now: drop only
    mesh_ = nullptr;
    return;
  }
  write(begin_pos_);
  written_stamp_ = ++stamp_;
  mesh_ = nullptr;
}

std::span<const std::uint32_t> GestureCapture::changed_since(std::uint64_t stamp) const {
  if (stamp < written_stamp_) return ids_;
  return {};
}

}  // namespace pam
