// Units and position do not matter: the same solid or mesh scaled by 1e-6 and 1e6 and moved
// 1e6 away from the origin gives the same quality and certificate, boundary fitting error,
// segmentation, cube parameterization, pillow partition and fitted solids.
#include "analysis/BoundaryDistance.h"
#include "analysis/FitMetrics.h"
#include "analysis/Quality.h"
#include "fitting/PillowFitting.h"
#include "io/GismoXml.h"
#include "mesh/MeshValidation.h"
#include "parameterization/VolumeParameterization.h"
#include "segmentation/CubeSegmentation.h"
#include "TestBoxMeshes.h"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace pillow;

namespace
{
struct Placement
{
  double scale;
  double shift; // added to every coordinate after scaling
  const char* name;
};
const Placement kPlacements[] = { { 1e-6, 0, "scaled by 1e-6" }, { 1e6, 0, "scaled by 1e6" },
  { 1, 1e6, "moved by 1e6" } };

Eigen::MatrixX3d placed(const Eigen::MatrixX3d& x, const Placement& p)
{
  return (x * p.scale).array() + p.shift;
}

std::vector<BSplineSolid> placed(std::vector<BSplineSolid> solids, const Placement& p)
{
  for (BSplineSolid& h : solids)
    h.coefs = placed(h.coefs, p);
  return solids;
}

double relativeDifference(double a, double b)
{
  return std::abs(a - b) / std::max(std::abs(a), std::abs(b));
}

void expectSameQuality(const QualityReport& q, const QualityReport& ref, double scale, const char* what)
{
  EXPECT_NEAR(q.minScaledJacobian, ref.minScaledJacobian, 1e-9) << what;
  EXPECT_NEAR(q.avgScaledJacobian, ref.avgScaledJacobian, 1e-9) << what;
  EXPECT_NEAR(q.lowSJVolumeRatio, ref.lowSJVolumeRatio, 1e-9) << what;
  EXPECT_LT(relativeDifference(q.volume, ref.volume * scale * scale * scale), 1e-9) << what;
  EXPECT_EQ(q.certifiedPositive, ref.certifiedPositive) << what;
  EXPECT_EQ(q.uncertifiedElements, ref.uncertifiedElements) << what;
  EXPECT_EQ(q.negativeElements, ref.negativeElements) << what;
}

struct PartitionRun
{
  CubeSegmentation segmentation;
  VolumeParameterization param;
  PillowPartitionResult partition;
};

// The core of the PillowPartition filter: validation, automatic segmentation, cube map, cut.
PartitionRun partitionOf(const TetMesh& input)
{
  TetMesh mesh;
  std::vector<int> vertexMap;
  const ValidationResult valid = prepareTetMesh(input, mesh, vertexMap);
  if (!valid.ok)
    throw std::runtime_error(valid.message);
  PartitionRun r;
  const TetBoundary boundary = boundaryOfTetMesh(mesh);
  r.segmentation = segmentBoundary(boundary.surface);
  r.param = parameterizeVolume(mesh, boundary, r.segmentation);
  r.partition = partitionPillow(r.param.mesh, r.param.cubeCoords);
  return r;
}

double blockVolume(const PillowSubVolume& b)
{
  double v = 0;
  for (Eigen::Index t = 0; t < b.mesh.tets.rows(); ++t)
    v += signedTetVolume(b.mesh.vertices, b.mesh.tets, t);
  return v;
}

TetMesh placed(TetMesh m, const Placement& p)
{
  m.vertices = placed(m.vertices, p);
  return m;
}
} // namespace

TEST(ScaleInvariance, QualityAndCertificate)
{
  const std::vector<BSplineSolid> sample =
    readGismoXml(std::string(PILLOW_SOURCE_DIR) + "/Data/sample_solids.xml").patches;
  for (const auto& solids : { pillowedUnitCube(), sample })
  {
    const QualityReport ref = assessQuality(solids);
    for (const Placement& p : kPlacements)
      expectSameQuality(assessQuality(placed(solids, p)), ref, p.scale, p.name);
  }
}

TEST(ScaleInvariance, BoundaryFittingError)
{
  const MultiPatch mp = readGismoXml(std::string(PILLOW_SOURCE_DIR) + "/Data/sample_solids.xml");
  const Eigen::MatrixX3d points = 1.02 * test::unitCubeTetMesh(4).vertices.array() - 0.01;
  const FitError ref = boundaryFittingError(mp, points);
  EXPECT_GT(ref.rmsRel, 1e-3);
  for (const Placement& p : kPlacements)
  {
    MultiPatch moved = mp;
    moved.patches = placed(mp.patches, p);
    const FitError e = boundaryFittingError(moved, placed(points, p));
    EXPECT_LT(relativeDifference(e.rmsRel, ref.rmsRel), 1e-6) << p.name;
    EXPECT_LT(relativeDifference(e.maxRel, ref.maxRel), 1e-6) << p.name;
  }
}

TEST(ScaleInvariance, SegmentationParameterizationAndPartition)
{
  for (const TetMesh& mesh : { test::warpedCubeTetMesh(4), test::ellipsoidTetMesh(4) })
  {
    const PartitionRun ref = partitionOf(mesh);
    for (const Placement& p : kPlacements)
    {
      const PartitionRun r = partitionOf(placed(mesh, p));
      EXPECT_EQ(r.segmentation.patchOfTriangle, ref.segmentation.patchOfTriangle) << p.name;
      EXPECT_EQ(r.segmentation.cornerVertex, ref.segmentation.cornerVertex) << p.name;
      ASSERT_EQ(r.param.cubeCoords.rows(), ref.param.cubeCoords.rows()) << p.name;
      EXPECT_LT((r.param.cubeCoords - ref.param.cubeCoords).cwiseAbs().maxCoeff(), 1e-9) << p.name;
      EXPECT_EQ(r.param.untangle.invertedAfter, 0) << p.name;
      for (int b = 0; b < kPillowBlocks; ++b)
      {
        const PillowSubVolume &x = r.partition.blocks[b], &y = ref.partition.blocks[b];
        ASSERT_EQ(x.mesh.tets.rows(), y.mesh.tets.rows()) << p.name << ", block " << b;
        // Where the frustum map folds tets, unfoldBlockCoords moves vertices in block
        // coordinates. Which tets fold there is decided by rounding (slivers of volume ~1e-12
        // of their neighbours'), and the untangling, an iterative nonlinear solve that stops
        // on counts, amplifies the difference at the vertices it moves (up to ~0.1 in block
        // coordinates; 14 to 32 of the 556 vertices of the warped cube's block 5). Only
        // vertices round the folds may differ, and what stays folded must not.
        EXPECT_EQ(x.foldedTets, y.foldedTets) << p.name << ", block " << b;
        int differing = 0;
        for (Eigen::Index v = 0; v < x.blockCoords.rows(); ++v)
          differing += (x.blockCoords.row(v) - y.blockCoords.row(v)).cwiseAbs().maxCoeff() > 1e-3;
        EXPECT_LE(differing, x.blockCoords.rows() / 10) << p.name << ", block " << b;
        EXPECT_LT(relativeDifference(blockVolume(x), blockVolume(y) * std::pow(p.scale, 3)), 1e-6)
          << p.name << ", block " << b;
      }
    }
  }
}

TEST(ScaleInvariance, FittedSolids)
{
  const PillowPartitionResult ref = test::syntheticPillowPartition(6, [](const Eigen::Vector3d& c) {
    return Eigen::Vector3d(c[0] + 0.08 * std::sin(M_PI * c[1]), 1.2 * c[1], c[2] + 0.05 * c[0] * c[1]);
  });
  PillowFitOptions o;
  o.grid = { 5, 5, 5, 4 };
  o.maxIterations = 40;
  auto fitted = [&](const PillowPartitionResult& p) {
    PillowFit fit = pillowInitialSolids(p, o);
    pillowFitCurves(fit, p, o);
    pillowFitSurfaces(fit, p, o);
    pillowFitSolids(fit, p, o);
    return fit.solids;
  };
  const std::vector<BSplineSolid> solids = fitted(ref);
  const QualityReport q0 = assessQuality(solids);
  const FitError e0 = pillowFittingError(solids, ref);
  for (const Placement& p : kPlacements)
  {
    PillowPartitionResult moved = ref;
    for (PillowSubVolume& b : moved.blocks)
      b.mesh.vertices = placed(b.mesh.vertices, p);
    const std::vector<BSplineSolid> s = fitted(moved);
    const QualityReport q = assessQuality(s);
    const FitError e = pillowFittingError(s, moved);
    EXPECT_TRUE(q.certifiedPositive) << p.name;
    // Measured: 1e-15 when scaled, 1e-11 (SJ) and 1e-7 (fitting error) when moved, where
    // the coordinates keep 1e-10 of the unit size.
    EXPECT_LT(relativeDifference(q.minScaledJacobian, q0.minScaledJacobian), 1e-8) << p.name;
    EXPECT_LT(relativeDifference(q.avgScaledJacobian, q0.avgScaledJacobian), 1e-8) << p.name;
    EXPECT_LT(relativeDifference(e.rmsRel, e0.rmsRel), 1e-5) << p.name;
    double moveRel = 0; // largest control-point difference, relative to the unit cube's size
    for (size_t i = 0; i < s.size(); ++i)
      moveRel = std::max(moveRel, (s[i].coefs - placed(solids[i].coefs, p)).cwiseAbs().maxCoeff() / p.scale);
    EXPECT_LT(moveRel, 1e-6) << p.name;
  }
}
