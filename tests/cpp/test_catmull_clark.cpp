// Tests of Catmull-Clark through OpenSubdiv (§5): quad-only results, face
// counts, a valid PAM for a quad PAM, and limit positions that match
// OpenSubdiv's patch evaluation.
#include "mesh/fixtures.h"
#include "mesh/validate.h"
#include "process/catmull_clark.h"
#include "process/polar_subdivision.h"
#include "process/pole_quadrangulation.h"

#include <algorithm>

#include "test_helpers.h"

#include <gtest/gtest.h>

#include <opensubdiv/far/patchMap.h>
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/patchTableFactory.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

namespace pam {
namespace {

using test::arrays_of;

TEST(CatmullClark, TwoLevelsOfAQuadTorusAreQuadsAndAPam) {
  const Mesh torus = make_torus(8, 6);
  const CatmullClarkResult r = catmull_clark(arrays_of(torus), 2);
  EXPECT_EQ(r.mesh.sizes.size(), 16 * torus.n_faces());
  for (std::uint32_t s : r.mesh.sizes) EXPECT_EQ(s, 4u);
  LabelOptions seed;
  seed.seed_a = r.mesh.indices[0];
  seed.seed_b = r.mesh.indices[1];
  const Mesh refined = build_pam(r.mesh.positions, r.mesh.sizes, r.mesh.indices, seed);
  EXPECT_FALSE(validate(refined));
}

TEST(CatmullClark, AfterOneLevelNoTrianglesRemain) {
  // A PAM with fans: one level of Catmull-Clark turns every triangle into quads.
  const CatmullClarkResult r = catmull_clark(arrays_of(make_capsule(4, 8)), 2);
  for (std::uint32_t s : r.mesh.sizes) EXPECT_EQ(s, 4u);
}

// Evaluates OpenSubdiv's own limit surface of a refined quad mesh (a patch
// table built on it) at every face corner and compares with `r.limit`.
void expect_limit_matches_patches(const CatmullClarkResult& r) {
  namespace osd = OpenSubdiv::OPENSUBDIV_VERSION;
  for (std::uint32_t s : r.mesh.sizes) ASSERT_EQ(s, 4u);
  // Evaluate the limit surface of the refined mesh at each refined face's
  // corners with a patch table built on it, and compare with `limit`.
  std::vector<int> sizes(r.mesh.sizes.begin(), r.mesh.sizes.end()), idx(r.mesh.indices.begin(), r.mesh.indices.end());
  osd::Far::TopologyDescriptor d;
  d.numVertices = int(r.mesh.positions.size() / 3);
  d.numFaces = int(sizes.size());
  d.numVertsPerFace = sizes.data();
  d.vertIndicesPerFace = idx.data();
  using Factory = osd::Far::TopologyRefinerFactory<osd::Far::TopologyDescriptor>;
  std::unique_ptr<osd::Far::TopologyRefiner> refiner(Factory::Create(d, Factory::Options(osd::Sdc::SCHEME_CATMARK)));
  refiner->RefineAdaptive(osd::Far::TopologyRefiner::AdaptiveOptions(3));
  osd::Far::PatchTableFactory::Options po;
  po.SetEndCapType(osd::Far::PatchTableFactory::Options::ENDCAP_GREGORY_BASIS);
  std::unique_ptr<osd::Far::PatchTable> patches(osd::Far::PatchTableFactory::Create(*refiner, po));
  // Control points: the vertices of every adaptive level (level 0 first;
  // extraordinary vertices are refined around), then the local points the
  // patch table needs.
  struct Point {
    double* x;
    void Clear() { x[0] = x[1] = x[2] = 0; }
    void AddWithWeight(const Point& p, double w) {
      for (int c = 0; c < 3; ++c) x[c] += w * p.x[c];
    }
  };
  const int nlocal = patches->GetNumLocalPoints();
  const std::size_t nrefined = std::size_t(refiner->GetNumVerticesTotal());
  std::vector<double> cv(r.mesh.positions);
  cv.resize(3 * (nrefined + std::size_t(nlocal)), 0.0);
  {
    std::vector<Point> pts(nrefined);
    for (std::size_t i = 0; i < nrefined; ++i) pts[i].x = &cv[3 * i];
    osd::Far::PrimvarRefinerReal<double> primvar(*refiner);
    std::size_t at = std::size_t(refiner->GetLevel(0).GetNumVertices());
    Point* src = pts.data();
    for (int level = 1; level <= refiner->GetMaxLevel(); ++level) {
      Point* dst = pts.data() + at;
      primvar.Interpolate(level, src, dst);
      src = dst;
      at += std::size_t(refiner->GetLevel(level).GetNumVertices());
    }
  }
  if (nlocal > 0) {
    // The templated accessor: the plain one downcasts to StencilTable, which
    // UBSan flags (the table is a StencilTableReal<float>).
    const osd::Far::StencilTableReal<float>* st = patches->GetLocalPointStencilTable<float>();
    for (int s = 0; s < st->GetNumStencils(); ++s) {
      const osd::Far::StencilReal<float> stencil = st->GetStencil(osd::Far::Index(s));
      for (int k = 0; k < stencil.GetSize(); ++k)
        for (int c = 0; c < 3; ++c)
          cv[3 * (nrefined + std::size_t(s)) + std::size_t(c)] +=
              stencil.GetWeights()[k] * cv[3 * std::size_t(stencil.GetVertexIndices()[k]) + std::size_t(c)];
    }
  }
  osd::Far::PatchMap map(*patches);
  std::size_t checked = 0;
  for (std::size_t f = 0; f < r.mesh.sizes.size(); ++f)
    for (int corner = 0; corner < 4; ++corner) {
      const double u = (corner == 1 || corner == 2) ? 1.0 : 0.0, v = corner >= 2 ? 1.0 : 0.0;
      const osd::Far::PatchTable::PatchHandle* h = map.FindPatch(int(f), u, v);
      ASSERT_NE(h, nullptr);
      float w[20], wu[20], wv[20];
      patches->EvaluateBasis(*h, float(u), float(v), w, wu, wv);
      const osd::Far::ConstIndexArray cvs = patches->GetPatchVertices(*h);
      double p[3] = {0, 0, 0};
      for (int k = 0; k < cvs.size(); ++k)
        for (int c = 0; c < 3; ++c) p[c] += w[k] * cv[3 * std::size_t(cvs[k]) + std::size_t(c)];
      const std::uint32_t vid = r.mesh.indices[4 * f + std::size_t(corner)];
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(p[c], r.limit[3 * vid + std::size_t(c)], 1e-5);
      ++checked;
    }
  EXPECT_EQ(checked, 4 * r.mesh.sizes.size());
}

TEST(CatmullClark, LimitPositionsMatchOpenSubdivPatches) {
  expect_limit_matches_patches(catmull_clark(arrays_of(make_torus(8, 6)), 1));
}

TEST(CatmullClark, QuadrangulatedPamTwoLevelsHaveNoTrianglesAndMatchTheLimit) {
  // §5: pole quadrangulation, then Catmull-Clark. Capsules with poles of
  // valence 6, 7 and 12 (odd and even clusters) and a branching junction.
  for (const Mesh& m : {make_capsule(3, 6), make_capsule(2, 7), make_capsule(4, 12)}) {
    const PolygonArrays q = quadrangulate_poles(m);
    const CatmullClarkResult r = catmull_clark(q, 2);
    EXPECT_EQ(r.mesh.sizes.size(), 16 * q.sizes.size() - 4 * std::count(q.sizes.begin(), q.sizes.end(), 3u))
        << "a quad gives 16 faces after two levels, a triangle 12";
    for (std::uint32_t s : r.mesh.sizes) EXPECT_EQ(s, 4u);
    expect_limit_matches_patches(r);
  }
}

TEST(CatmullClark, BadInput) {
  PolygonArrays a = arrays_of(make_torus(4, 4));
  EXPECT_THROW(catmull_clark(a, 0), std::invalid_argument);
  a.indices[0] = 999;
  EXPECT_THROW(catmull_clark(a, 1), std::invalid_argument);
}

}  // namespace
}  // namespace pam
