// libpam/convert — parts turned to face outward (outward_orientation.h).
#include "convert/outward_orientation.h"

#include <Eigen/Geometry>

namespace pam {

std::vector<double> part_signed_volumes(const TriangleMesh& mesh, const TriangleTopology& topo) {
  std::vector<double> volume(topo.component_count, 0.0);
  std::vector<Eigen::Index> origin(topo.component_count, -1);
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    const std::uint32_t part = topo.triangle_component[std::size_t(t)];
    if (origin[part] < 0) origin[part] = mesh.triangles(t, 0);
    // About a vertex of the part, so far-off models lose no precision.
    const Eigen::Vector3d o = mesh.positions.row(origin[part]).transpose();
    const Eigen::Vector3d a = mesh.positions.row(mesh.triangles(t, 0)).transpose() - o,
                          b = mesh.positions.row(mesh.triangles(t, 1)).transpose() - o,
                          c = mesh.positions.row(mesh.triangles(t, 2)).transpose() - o;
    volume[part] += a.dot(b.cross(c)) / 6.0;
  }
  return volume;
}

std::vector<std::uint32_t> orient_outward(TriangleMesh& mesh, TriangleTopology& topo) {
  const std::vector<double> volume = part_signed_volumes(mesh, topo);
  std::vector<std::uint32_t> flipped;
  for (std::uint32_t p = 0; p < volume.size(); ++p)
    if (volume[p] < 0) flipped.push_back(p);
  if (flipped.empty()) return flipped;
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    if (volume[topo.triangle_component[std::size_t(t)]] >= 0) continue;
    std::swap(mesh.triangles(t, 1), mesh.triangles(t, 2));
    // Corners (a, b, c) -> (a, c, b): the edges a-c, c-b, b-a are the old
    // edges 2, 1, 0.
    std::swap(topo.corner_edge[3 * std::size_t(t)], topo.corner_edge[3 * std::size_t(t) + 2]);
  }
  return flipped;
}

}  // namespace pam
