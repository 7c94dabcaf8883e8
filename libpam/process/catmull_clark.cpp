// libpam/process — Catmull-Clark through OpenSubdiv (§5).
#include "process/catmull_clark.h"

#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <memory>
#include <stdexcept>

namespace pam {
namespace {

namespace osd = OpenSubdiv::OPENSUBDIV_VERSION;

struct Point {
  double x[3];
  void Clear(void* = nullptr) { x[0] = x[1] = x[2] = 0; }
  void AddWithWeight(const Point& p, double w) {
    for (int k = 0; k < 3; ++k) x[k] += w * p.x[k];
  }
};

}  // namespace

CatmullClarkResult catmull_clark(const PolygonArrays& in, int levels) {
  if (levels < 1 || levels > 8) throw std::invalid_argument("Catmull-Clark levels must be between 1 and 8");
  const std::size_t nv = in.positions.size() / 3;
  std::size_t corners = 0;
  for (std::uint32_t s : in.sizes) corners += s;
  if (in.positions.size() % 3 != 0 || corners != in.indices.size() || in.sizes.empty())
    throw std::invalid_argument("Catmull-Clark: inconsistent polygon arrays");
  std::vector<int> sizes(in.sizes.begin(), in.sizes.end()), indices(in.indices.begin(), in.indices.end());
  for (int i : indices)
    if (i < 0 || std::size_t(i) >= nv) throw std::invalid_argument("Catmull-Clark: a face uses a vertex out of range");
  osd::Far::TopologyDescriptor desc;
  desc.numVertices = int(nv);
  desc.numFaces = int(sizes.size());
  desc.numVertsPerFace = sizes.data();
  desc.vertIndicesPerFace = indices.data();
  osd::Sdc::Options sdc;
  sdc.SetVtxBoundaryInterpolation(osd::Sdc::Options::VTX_BOUNDARY_EDGE_ONLY);
  using Factory = osd::Far::TopologyRefinerFactory<osd::Far::TopologyDescriptor>;
  std::unique_ptr<osd::Far::TopologyRefiner> refiner(
      Factory::Create(desc, Factory::Options(osd::Sdc::SCHEME_CATMARK, sdc)));
  if (!refiner) throw std::invalid_argument("Catmull-Clark: OpenSubdiv refused the topology");
  osd::Far::TopologyRefiner::UniformOptions uniform(levels);
  uniform.fullTopologyInLastLevel = true;  // Limit() needs the last level's vertex neighbourhoods
  refiner->RefineUniform(uniform);
  std::vector<Point> verts(std::size_t(refiner->GetNumVerticesTotal()));
  for (std::size_t v = 0; v < nv; ++v)
    for (int k = 0; k < 3; ++k) verts[v].x[k] = in.positions[3 * v + std::size_t(k)];
  osd::Far::PrimvarRefinerReal<double> primvar(*refiner);
  Point* src = verts.data();
  for (int level = 1; level <= levels; ++level) {
    Point* dst = src + refiner->GetLevel(level - 1).GetNumVertices();
    primvar.Interpolate(level, src, dst);
    src = dst;
  }
  const osd::Far::TopologyLevel& last = refiner->GetLevel(levels);
  const int n = last.GetNumVertices();
  std::vector<Point> limit(static_cast<std::size_t>(n));
  primvar.Limit(src, limit);
  CatmullClarkResult out;
  out.mesh.positions.resize(3 * std::size_t(n));
  out.limit.resize(3 * std::size_t(n));
  for (int v = 0; v < n; ++v)
    for (int k = 0; k < 3; ++k) {
      out.mesh.positions[3 * std::size_t(v) + std::size_t(k)] = src[v].x[k];
      out.limit[3 * std::size_t(v) + std::size_t(k)] = limit[std::size_t(v)].x[k];
    }
  for (int f = 0; f < last.GetNumFaces(); ++f) {
    const osd::Far::ConstIndexArray fv = last.GetFaceVertices(f);
    out.mesh.sizes.push_back(std::uint32_t(fv.size()));
    for (int i = 0; i < fv.size(); ++i) out.mesh.indices.push_back(std::uint32_t(fv[i]));
  }
  return out;
}

}  // namespace pam
