// Global untangling (FoldoverFreeMap.h) on the unit-cube grid: a map whose interior has
// collapsed is made a bijection again with the boundary fixed, and with the boundary sliding
// in its faces no face vertex leaves its plane and no boundary triangle folds. From a valid
// but compressed map, the solves give the compressed half its volume back.
#include "parameterization/FoldoverFreeMap.h"
#include "parameterization/VolumeParameterization.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace pillow;

namespace
{
bool onBoundary(const Eigen::RowVector3d& p) { return (p.array() == 0).any() || (p.array() == 1).any(); }

// The unit-cube grid's boundary vertices sliding: face vertices in their face, with edges also
// the edge vertices along their edge (corners fixed); the boundary triangles guard the faces.
void slideBoundary(const TetMesh& cube, bool edges, std::vector<char>& freeAxes, std::vector<GuardTriangle>& guards)
{
  for (Eigen::Index v = 0; v < cube.vertices.rows(); ++v)
  {
    const Eigen::RowVector3d p = cube.vertices.row(v);
    const auto onFace = (p.array() == 0) || (p.array() == 1);
    if (onFace.count() == 1 || (edges && onFace.count() == 2))
    {
      freeAxes[v] = kFreeVertex;
      for (int k = 0; k < 3; ++k)
        if (onFace[k])
          freeAxes[v] = static_cast<char>(freeAxes[v] & ~(1 << k));
    }
  }
  const TetBoundary boundary = boundaryOfTetMesh(cube);
  for (Eigen::Index t = 0; t < boundary.surface.triangles.rows(); ++t)
  {
    GuardTriangle g;
    for (int c = 0; c < 3; ++c)
      g.vertices[c] = boundary.tetVertex(boundary.surface.triangles(t, c));
    const Eigen::RowVector3d p = cube.vertices.row(g.vertices[0]);
    for (int k = 0; k < 3; ++k)
      if (cube.vertices(g.vertices[1], k) == p[k] && cube.vertices(g.vertices[2], k) == p[k])
        g.axis = k;
    guards.push_back(g);
  }
}

// The 4×4×4 grid stretched to a 6×1×1 bar (the physical mesh, an arm), its map the unit cube
// with every interior vertex squeezed towards one corner: reflected through it, most tets fold.
struct Folded
{
  TetMesh physical;
  Eigen::MatrixX3d x;
  std::vector<char> freeAxes;
};

Folded foldedBar()
{
  Folded f;
  const TetMesh cube = test::unitCubeTetMesh(4);
  f.physical = cube;
  f.physical.vertices.col(0) *= 6.0;
  f.x = cube.vertices;
  f.freeAxes.assign(static_cast<size_t>(f.x.rows()), kFixedVertex);
  for (Eigen::Index v = 0; v < f.x.rows(); ++v)
    if (!onBoundary(cube.vertices.row(v)))
    {
      f.x.row(v) = Eigen::RowVector3d(0.3, 0.3, 0.3) - 0.5 * (cube.vertices.row(v) - Eigen::RowVector3d(0.3, 0.3, 0.3));
      f.freeAxes[v] = kFreeVertex;
    }
  return f;
}

// The folds were real and are gone: every tet positive, the volume 1, and every coordinate
// not free exactly where it was (entry).
void expectUnfolded(const Folded& f, const Eigen::MatrixX3d& entry, const FoldoverFreeReport& r)
{
  EXPECT_GT(r.invertedBefore, 50);
  EXPECT_EQ(r.invertedAfter, 0);
  double volume = 0;
  for (Eigen::Index t = 0; t < f.physical.tets.rows(); ++t)
  {
    EXPECT_GT(signedTetVolume(f.x, f.physical.tets, t), 0.0);
    volume += signedTetVolume(f.x, f.physical.tets, t);
  }
  EXPECT_NEAR(volume, 1.0, 1e-12);
  for (Eigen::Index v = 0; v < f.x.rows(); ++v)
    for (int k = 0; k < 3; ++k)
      if (!(f.freeAxes[v] >> k & 1))
        EXPECT_EQ(f.x(v, k), entry(v, k));
}
} // namespace

TEST(FoldoverFreeMap, UnfoldsACollapsedInteriorWithTheBoundaryFixed)
{
  Folded f = foldedBar();
  const Eigen::MatrixX3d entry = f.x;
  const FoldoverFreeReport r = foldoverFreeMap(f.physical.tets, f.physical.vertices, f.x, f.freeAxes);
  expectUnfolded(f, entry, r);
  EXPECT_GT(r.minDet, 0.0);
}

TEST(FoldoverFreeMap, SlidingFaceVerticesStayInTheirFaces)
{
  // The face vertices (not on a cube edge) may slide in their face, guarded by their boundary
  // triangles: the result is a bijection, each face vertex keeps its face coordinate exactly
  // and no boundary triangle flips.
  Folded f = foldedBar();
  std::vector<GuardTriangle> guards;
  slideBoundary(test::unitCubeTetMesh(4), false, f.freeAxes, guards);
  const Eigen::MatrixX3d entry = f.x;
  const FoldoverFreeReport r = foldoverFreeMap(f.physical.tets, f.physical.vertices, f.x, f.freeAxes, guards);
  expectUnfolded(f, entry, r);
  EXPECT_EQ(r.flippedGuards, 0);
  // The terms summed in simplex order whatever the workers: one gives the same map, bit for bit.
  Eigen::MatrixX3d one = entry;
  FoldoverFreeOptions serial;
  serial.threads = 1;
  const FoldoverFreeReport r1 = foldoverFreeMap(f.physical.tets, f.physical.vertices, one, f.freeAxes, guards, serial);
  EXPECT_EQ(one, f.x);
  EXPECT_EQ(r1.solves, r.solves);
}

TEST(FoldoverFreeMap, GivesACompressedHalfOfAValidMapItsVolumeBack)
{
  // The identity of the cube grid composed with x -> x³ (valid: the tets' x steps stay
  // positive), boundary sliding: the half x < 1/2 holds 1/8 of the parameter volume instead of
  // 1/2. The energy's minimum is the identity (J = I in every tet and guard triangle), so the
  // map must move back towards it, end valid and keep every face vertex in its face.
  const TetMesh cube = test::unitCubeTetMesh(6);
  Eigen::MatrixX3d x = cube.vertices;
  x.col(0) = x.col(0).array().cube().matrix();
  std::vector<char> freeAxes(static_cast<size_t>(x.rows()), kFixedVertex);
  for (Eigen::Index v = 0; v < x.rows(); ++v)
    if (!onBoundary(cube.vertices.row(v)))
      freeAxes[v] = kFreeVertex;
  std::vector<GuardTriangle> guards;
  slideBoundary(cube, true, freeAxes, guards);
  const auto halfVolume = [&](const Eigen::MatrixX3d& m) {
    double v = 0;
    for (Eigen::Index t = 0; t < cube.tets.rows(); ++t)
    {
      double cx = 0;
      for (int k = 0; k < 4; ++k)
        cx += cube.vertices(cube.tets(t, k), 0) / 4;
      if (cx < 0.5)
        v += signedTetVolume(m, cube.tets, t);
    }
    return v;
  };
  EXPECT_NEAR(halfVolume(x), 0.125, 0.01);
  const Eigen::MatrixX3d entry = x;
  FoldoverFreeOptions options;
  options.seedDet = HUGE_VAL;
  options.maxIterations = 500;
  const FoldoverFreeReport r = foldoverFreeMap(cube.tets, cube.vertices, x, freeAxes, guards, options);
  EXPECT_EQ(r.invertedBefore, 0);
  EXPECT_EQ(r.invertedAfter, 0);
  EXPECT_EQ(r.flippedGuards, 0);
  EXPECT_GT(r.minDet, 0.0);
  EXPECT_NEAR(halfVolume(x), 0.5, 0.01);
  EXPECT_LT((x - cube.vertices).cwiseAbs().maxCoeff(), 0.01);
  for (Eigen::Index v = 0; v < x.rows(); ++v)
    for (int k = 0; k < 3; ++k)
      if (!(freeAxes[v] >> k & 1))
        EXPECT_EQ(x(v, k), entry(v, k));
}
