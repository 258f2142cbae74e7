// Volume parameterization onto the unit cube (VolumeParameterization.h): linear precision on
// the cube itself, exact boundary conditions, and a bijection (no inverted tet, volume 1) on a
// warped cube and on an ellipsoid.
#include "mesh/TetEdgeSplit.h"
#include "parameterization/MeanValueMap.h"
#include "parameterization/VolumeParameterization.h"
#include "TestBoxMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace pillow;

namespace
{
struct Parameterized
{
  TetMesh input;
  VolumeParameterization param;
};

Parameterized parameterizeBox(const TetMesh& mesh, int n, const VolumeParameterizationOptions& options = {})
{
  const Eigen::MatrixX3d reference = test::unitCubeTetMesh(n).vertices;
  const TetBoundary boundary = boundaryOfTetMesh(mesh);
  return { mesh, parameterizeVolume(mesh, boundary, test::referenceCubeSegmentation(boundary, reference), options) };
}

// Untangling freedom on a unit-cube grid: the vertices inside the cube free, the rest fixed.
std::vector<char> innerVerticesFree(const TetMesh& mesh)
{
  std::vector<char> free(static_cast<size_t>(mesh.vertices.rows()), kFixedVertex);
  for (Eigen::Index i = 0; i < mesh.vertices.rows(); ++i)
    if ((mesh.vertices.row(i).array() > 0).all() && (mesh.vertices.row(i).array() < 1).all())
      free[i] = kFreeVertex;
  return free;
}

VolumeParameterizationOptions lowerDistortion()
{
  VolumeParameterizationOptions options;
  options.distortionIterations = 300;
  options.distortionBelow = HUGE_VAL; // every vertex: on these meshes no tet is compressed
  options.distortionAbove = 0;        // nor crushed
  return options;
}

double parameterVolume(const VolumeParameterization& p)
{
  double v = 0;
  for (Eigen::Index t = 0; t < p.mesh.tets.rows(); ++t)
    v += signedTetVolume(p.cubeCoords, p.mesh.tets, t);
  return v;
}

// Boundary vertices of every patch lie exactly on its cube face.
void expectExactBoundary(const VolumeParameterization& p)
{
  ASSERT_EQ(p.patchOfTriangle.size(), static_cast<size_t>(p.boundary.surface.triangles.rows()));
  for (Eigen::Index f = 0; f < p.boundary.surface.triangles.rows(); ++f)
    for (int c = 0; c < 3; ++c)
    {
      const int v = p.boundary.tetVertex(p.boundary.surface.triangles(f, c));
      const int patch = p.patchOfTriangle[f];
      EXPECT_EQ(p.cubeCoords(v, patch / 2), patch % 2);
    }
}
} // namespace

TEST(VolumeParameterization, LinearPrecisionOnTheUnitCube)
{
  for (int n : { 3, 4 })
  {
    const Parameterized r = parameterizeBox(test::unitCubeTetMesh(n), n);
    EXPECT_EQ(r.param.splitEdges, 0);
    ASSERT_EQ(r.param.mesh.vertices.rows(), r.input.vertices.rows());
    EXPECT_EQ(r.param.invertedHarmonic, 0);
    EXPECT_EQ(r.param.untangle.invertedAfter, 0);
    EXPECT_LT((r.param.cubeCoords - r.input.vertices).cwiseAbs().maxCoeff(), 1e-9) << "n = " << n;
    expectExactBoundary(r.param);
  }
}

TEST(VolumeParameterization, LoweringTheDistortionKeepsTheExactMapOfTheCube)
{
  // The identity is the energy's minimum (J = I in every tet and boundary triangle) and the
  // harmonic map's answer: the distortion solve, boundary sliding, must leave it in place.
  const Parameterized r = parameterizeBox(test::unitCubeTetMesh(4), 4, lowerDistortion());
  EXPECT_TRUE(r.param.distortionLowered);
  EXPECT_NEAR(r.param.minVolumeRatioBefore, 1.0, 1e-9);
  EXPECT_NEAR(r.param.minVolumeRatio, 1.0, 1e-9);
  EXPECT_LT((r.param.cubeCoords - r.input.vertices).cwiseAbs().maxCoeff(), 1e-9);
  expectExactBoundary(r.param);
}

TEST(VolumeParameterization, LoweringTheDistortionOfAWarpedCubeKeepsABijection)
{
  const Parameterized r = parameterizeBox(test::warpedCubeTetMesh(6), 6, lowerDistortion());
  EXPECT_TRUE(r.param.distortionLowered);
  EXPECT_EQ(countInvertedTets(r.param.cubeCoords, r.param.mesh.tets), 0);
  EXPECT_NEAR(parameterVolume(r.param), 1.0, 1e-12);
  EXPECT_GT(r.param.minVolumeRatio, 0.0);
  expectExactBoundary(r.param);
}

TEST(VolumeParameterization, TheDistortionIsLoweredWhereTheHarmonicMapCrushesItsShare)
{
  // The warped cube's harmonic map crushes nothing: at the default share the map stays the
  // untangled harmonic one, bit for bit. Counting tets below 0.9 of their share as crushed,
  // the gate is inclusive: lowered at exactly the share crushed, not at the next double.
  const TetMesh warped = test::warpedCubeTetMesh(6);
  VolumeParameterizationOptions harmonic;
  harmonic.distortionIterations = 0;
  const Parameterized plain = parameterizeBox(warped, 6, harmonic);
  VolumeParameterizationOptions gated = lowerDistortion();
  gated.distortionAbove = VolumeParameterizationOptions{}.distortionAbove;
  const Parameterized kept = parameterizeBox(warped, 6, gated);
  EXPECT_EQ(kept.param.crushedShare, 0.0);
  EXPECT_EQ(kept.param.crushedShareKept, 0.0);
  EXPECT_FALSE(kept.param.distortionLowered);
  EXPECT_EQ(kept.param.cubeCoords, plain.param.cubeCoords);

  gated.crushedBelow = 0.9;
  const double share = parameterizeBox(warped, 6, gated).param.crushedShareKept;
  ASSERT_GT(share, gated.distortionAbove);
  gated.distortionAbove = share;
  const Parameterized lowered = parameterizeBox(warped, 6, gated);
  EXPECT_TRUE(lowered.param.distortionLowered);
  EXPECT_GT((lowered.param.cubeCoords - plain.param.cubeCoords).cwiseAbs().maxCoeff(), 1e-6);
  gated.distortionAbove = std::nextafter(share, 1.0);
  EXPECT_FALSE(parameterizeBox(warped, 6, gated).param.distortionLowered);
}

TEST(VolumeParameterization, WarpedCubeIsABijection)
{
  const Parameterized r = parameterizeBox(test::warpedCubeTetMesh(6), 6);
  EXPECT_EQ(r.param.untangle.invertedAfter, 0);
  EXPECT_NEAR(parameterVolume(r.param), 1.0, 1e-12);
  EXPECT_GE(r.param.cubeCoords.minCoeff(), 0.0);
  EXPECT_LE(r.param.cubeCoords.maxCoeff(), 1.0);
  expectExactBoundary(r.param);
  // Chord length along the x edge through corner 0 (grid vertices 0..n, in order).
  const int n = 6;
  double total = 0;
  std::vector<double> arc(1, 0.0);
  for (int i = 1; i <= n; ++i)
    arc.push_back(total += (r.input.vertices.row(i) - r.input.vertices.row(i - 1)).norm());
  for (int i = 0; i <= n; ++i)
  {
    EXPECT_NEAR(r.param.cubeCoords(i, 0), arc[i] / total, 1e-15);
    EXPECT_EQ(r.param.cubeCoords(i, 1), 0.0);
    EXPECT_EQ(r.param.cubeCoords(i, 2), 0.0);
  }
}

TEST(VolumeParameterization, CrushedShareCountsTheVolumeTheHarmonicMapCompresses)
{
  // On the cube the map is the identity: every tet holds exactly its share, none is crushed;
  // with the threshold above 1 every tet counts, the whole volume.
  const Parameterized cube = parameterizeBox(test::unitCubeTetMesh(4), 4);
  EXPECT_EQ(cube.param.crushedShare, 0.0);
  VolumeParameterizationOptions all;
  all.crushedBelow = 1.5;
  EXPECT_NEAR(parameterizeBox(test::unitCubeTetMesh(4), 4, all).param.crushedShare, 1.0, 1e-12);

  // The measure without untangling is the first try's: the same number on a warped cube,
  // where the tets' shares vary (a threshold between the smallest and largest ratio).
  const TetMesh warped = test::warpedCubeTetMesh(6);
  const TetBoundary boundary = boundaryOfTetMesh(warped);
  const CubeSegmentation seg = test::referenceCubeSegmentation(boundary, test::unitCubeTetMesh(6).vertices);
  VolumeParameterizationOptions some;
  some.crushedBelow = 0.9;
  const VolumeParameterization p = parameterizeVolume(warped, boundary, seg, some);
  EXPECT_GT(p.crushedShare, 0.0);
  EXPECT_LT(p.crushedShare, 1.0);
  EXPECT_EQ(crushedVolumeShare(warped, boundary, seg, some), p.crushedShare);
}

TEST(VolumeParameterization, EllipsoidIsABijection)
{
  const Parameterized r = parameterizeBox(test::ellipsoidTetMesh(8), 8);
  for (Eigen::Index t = 0; t < r.input.tets.rows(); ++t)
    ASSERT_GT(signedTetVolume(r.input.vertices, r.input.tets, t), 0.0);
  EXPECT_EQ(r.param.untangle.invertedAfter, 0);
  EXPECT_NEAR(parameterVolume(r.param), 1.0, 1e-12);
  expectExactBoundary(r.param);
}

TEST(VolumeParameterization, UntanglesAFoldedInterior)
{
  // Move an interior vertex of the exact cube far across its neighbours: tets fold, the
  // untangler must restore a bijection (every tet positive, the volume stays 1).
  const int n = 4;
  const TetMesh mesh = test::unitCubeTetMesh(n);
  Eigen::MatrixX3d x = mesh.vertices;
  const int v = 1 + (n + 1) * (1 + (n + 1) * 1); // grid point (1,1,1)/n
  x.row(v) = Eigen::RowVector3d(0.6, 0.55, 0.5);
  const std::vector<char> movable = innerVerticesFree(mesh);
  const UntangleReport rep = untangleTets(mesh.tets, x, movable);
  EXPECT_GT(rep.invertedBefore, 0);
  EXPECT_EQ(rep.invertedAfter, 0);
  double vol = 0;
  for (Eigen::Index t = 0; t < mesh.tets.rows(); ++t)
  {
    EXPECT_GT(signedTetVolume(x, mesh.tets, t), 0.0);
    vol += signedTetVolume(x, mesh.tets, t);
  }
  EXPECT_NEAR(vol, 1.0, 1e-12);
}

TEST(VolumeParameterization, UntanglingCanReturnItsStateWithTheFewestInverted)
{
  // Interior vertices of the exact cube scattered (a fixed pseudo-random sequence), a third of
  // them pinned, untangled for six sweeps: the runs take the same path with and without
  // keepFewestInverted, and kept, the map returned has no more inverted tets than the entry
  // map or the last one.
  const int n = 5;
  const TetMesh mesh = test::unitCubeTetMesh(n);
  const std::vector<char> movable = innerVerticesFree(mesh);
  int better = 0;
  for (unsigned seed = 1; seed <= 20; ++seed)
  {
    std::mt19937 random(seed);
    Eigen::MatrixX3d scattered = mesh.vertices;
    for (Eigen::Index i = 0; i < scattered.rows(); ++i)
      for (int k = 0; k < 3 && movable[i]; ++k)
        scattered(i, k) += (double(random()) / double(random.max()) - 0.5) * 2.0 / n;
    // A third of the scattered vertices stay where they are: no run can untangle all.
    std::vector<char> free = movable;
    for (Eigen::Index i = 0; i < scattered.rows(); ++i)
      if (random() % 3 == 0)
        free[i] = kFixedVertex;
    UntangleOptions options;
    options.maxSweeps = 6;
    Eigen::MatrixX3d last = scattered, fewest = scattered;
    const UntangleReport plain = untangleTets(mesh.tets, last, free, options);
    options.keepFewestInverted = true;
    const UntangleReport kept = untangleTets(mesh.tets, fewest, free, options);
    ASSERT_GT(kept.invertedBefore, 0) << "seed " << seed;
    EXPECT_EQ(kept.invertedAfter, countInvertedTets(fewest, mesh.tets)) << "seed " << seed;
    EXPECT_EQ(plain.invertedAfter, countInvertedTets(last, mesh.tets)) << "seed " << seed;
    EXPECT_LE(kept.invertedAfter, std::min(kept.invertedBefore, plain.invertedAfter)) << "seed " << seed;
    better += kept.invertedAfter < plain.invertedAfter;
  }
  EXPECT_GT(better, 0) << "no run ended worse than a state it passed: the test does not test";
}

TEST(VolumeParameterization, MeanValueMapReproducesAPlane)
{
  // A planar patch with its border fixed at its own positions maps onto itself.
  const TetMesh cube = test::unitCubeTetMesh(5);
  const TetBoundary b = boundaryOfTetMesh(cube);
  std::vector<std::array<int, 3>> tris;
  for (Eigen::Index f = 0; f < b.surface.triangles.rows(); ++f)
  {
    std::array<int, 3> t;
    bool onZ0 = true;
    for (int c = 0; c < 3; ++c)
    {
      t[c] = b.tetVertex(b.surface.triangles(f, c));
      onZ0 = onZ0 && cube.vertices(t[c], 2) == 0;
    }
    if (onZ0)
      tris.push_back(t);
  }
  ASSERT_EQ(tris.size(), 50u);
  std::vector<char> fixed(static_cast<size_t>(cube.vertices.rows()), 1);
  Eigen::MatrixX3d u = cube.vertices;
  for (const auto& t : tris)
    for (int v : t)
      if (cube.vertices(v, 0) > 0 && cube.vertices(v, 0) < 1 && cube.vertices(v, 1) > 0 && cube.vertices(v, 1) < 1)
      {
        fixed[v] = 0;
        u.row(v).setZero();
      }
  meanValueMap(cube.vertices, tris, fixed, u);
  EXPECT_LT((u - cube.vertices).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(VolumeParameterization, EdgeSplitKeepsTheMeshConforming)
{
  const TetMesh cube = test::unitCubeTetMesh(2);
  TetEdgeSplitter s(cube, TetFaceLabels::Constant(cube.tets.rows(), 4, -1));
  // The inner diagonal of cell (0,0,0): corner 0 to the cube centre (6 tets around it).
  const int centre = 1 + 3 * (1 + 3 * 1);
  std::vector<int> labels;
  ASSERT_TRUE(s.edgeFaceLabels(0, centre, labels));
  EXPECT_TRUE(labels.empty()); // an inner edge
  const int m = s.split(0, centre);
  const TetMesh out = s.mesh();
  EXPECT_EQ(m, 27);
  EXPECT_EQ(out.tets.rows(), cube.tets.rows() + 6);
  EXPECT_EQ(out.vertices.row(m), Eigen::RowVector3d(0.25, 0.25, 0.25));
  double vol = 0;
  for (Eigen::Index t = 0; t < out.tets.rows(); ++t)
  {
    EXPECT_GT(signedTetVolume(out.vertices, out.tets, t), 0.0);
    vol += signedTetVolume(out.vertices, out.tets, t);
  }
  EXPECT_NEAR(vol, 1.0, 1e-14);
  // Still closed: the same boundary area, no new boundary faces.
  EXPECT_EQ(boundaryOfTetMesh(out).surface.triangles.rows(), boundaryOfTetMesh(cube).surface.triangles.rows());
  EXPECT_FALSE(s.edgeFaceLabels(0, centre, labels)); // the edge is gone
}

TEST(VolumeParameterization, FaceSplitKeepsTheMeshConforming)
{
  const TetMesh cube = test::unitCubeTetMesh(2);
  TetFaceLabels labels = TetFaceLabels::Constant(cube.tets.rows(), 4, -1);
  labels(0, 3) = 3; // pretend the face opposite local 3 of tet 0 is a patch face
  TetEdgeSplitter s(cube, labels);
  const std::array<int, 3> f{ cube.tets(0, 0), cube.tets(0, 1), cube.tets(0, 2) };
  int around = 0;
  for (Eigen::Index t = 0; t < cube.tets.rows(); ++t)
  {
    int shared = 0;
    for (int k = 0; k < 4; ++k)
      shared += std::find(f.begin(), f.end(), cube.tets(t, k)) != f.end();
    around += shared == 3;
  }
  const int m = s.splitFace(f[0], f[1], f[2]);
  const TetMesh out = s.mesh();
  EXPECT_EQ(m, 27);
  EXPECT_EQ(out.tets.rows(), cube.tets.rows() + 2 * around);
  EXPECT_NEAR((out.vertices.row(m) - (cube.vertices.row(f[0]) + cube.vertices.row(f[1]) + cube.vertices.row(f[2])) / 3.0).norm(), 0.0, 1e-15);
  double vol = 0;
  for (Eigen::Index t = 0; t < out.tets.rows(); ++t)
  {
    EXPECT_GT(signedTetVolume(out.vertices, out.tets, t), 0.0);
    vol += signedTetVolume(out.vertices, out.tets, t);
    for (int k = 0; k < 4; ++k) // the vertex-to-tet index stays exact
    {
      const auto& vt = s.vertexTets(out.tets(t, k));
      EXPECT_EQ(std::count(vt.begin(), vt.end(), static_cast<int>(t)), 1);
    }
  }
  EXPECT_NEAR(vol, 1.0, 1e-14);
  size_t incidences = 0;
  for (int v = 0; v < s.vertexCount(); ++v)
    incidences += s.vertexTets(v).size();
  EXPECT_EQ(incidences, 4 * static_cast<size_t>(out.tets.rows()));
  // The labelled face is now three labelled faces; the new faces are inner.
  EXPECT_EQ((s.faceLabels().array() == 3).count(), 3);
  EXPECT_EQ((s.faceLabels().array() >= 0).count(), 3);
  EXPECT_EQ(s.splitFace(f[0], f[1], f[2]), -1); // the face is gone
}

TEST(VolumeParameterization, UntangleSlidesAFaceVertexWithinItsFace)
{
  // A vertex of the face z = 0 moved across its neighbours in the face folds the tets on it.
  // Fixed, nothing can repair them; free to slide in x and y, untangling does, and the vertex
  // stays exactly in the face.
  const int n = 4;
  const TetMesh mesh = test::unitCubeTetMesh(n);
  const int v = 1 + (n + 1) * 1; // grid point (1,1,0)/n
  std::vector<char> freeAxes = innerVerticesFree(mesh);
  for (const char axes : { kFixedVertex, char(3) })
  {
    Eigen::MatrixX3d x = mesh.vertices;
    x.row(v) = Eigen::RowVector3d(0.6, 0.55, 0.0);
    freeAxes[v] = axes;
    const UntangleReport rep = untangleTets(mesh.tets, x, freeAxes);
    EXPECT_GT(rep.invertedBefore, 0);
    if (axes == kFixedVertex)
    {
      EXPECT_GT(rep.invertedAfter, 0);
      continue;
    }
    EXPECT_EQ(rep.invertedAfter, 0);
    EXPECT_EQ(rep.slidVertices, 1);
    EXPECT_EQ(x(v, 2), 0.0);
    double vol = 0;
    for (Eigen::Index t = 0; t < mesh.tets.rows(); ++t)
      vol += signedTetVolume(x, mesh.tets, t);
    EXPECT_NEAR(vol, 1.0, 1e-12);
  }
}
