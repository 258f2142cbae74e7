// Parameter correction (ParameterCorrection.h): foot points on curves and surfaces with known
// answers, and the fitting chain's boundary coming closer to data whose parameters are
// distorted along the surface.
#include "analysis/BoundaryDistance.h"
#include "analysis/Quality.h"
#include "fitting/ParameterCorrection.h"
#include "fitting/PillowFitting.h"
#include "spline/MultiPatch.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

using namespace pillow;

namespace
{
// Degree 3 on 6 uniform coefficients with control points at the Greville abscissae of
// x = (2t, 0, 0): the curve is that line, parameterized linearly (linear precision).
BSplineCurve straightCurve()
{
  BSplineCurve c;
  c.basis = KnotVector::uniformClamped(3, 6);
  const std::vector<double> g = c.basis.greville();
  c.coefs = ControlPoints::Zero(6, 3);
  for (int i = 0; i < 6; ++i)
    c.coefs(i, 0) = 2 * g[i];
  return c;
}

// z = u² over [0,1]² (quadratic in u, exact in degree 3), x = u, y = v.
BSplineSurface parabolicSurface()
{
  BSplineSurface s;
  s.basis = { KnotVector::uniformClamped(3, 5), KnotVector::uniformClamped(3, 4) };
  const std::vector<double> gu = s.basis[0].greville(), gv = s.basis[1].greville();
  const std::vector<double>& k = s.basis[0].knots;
  s.coefs.resize(20, 3);
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 5; ++i)
    {
      // Control ordinates of u² on a cubic basis: the blossom, averages of products of
      // pairs of the three knots k[i+1..i+3].
      const double a = k[i + 1], b = k[i + 2], c = k[i + 3];
      s.coefs.row(s.index(i, j)) << gu[i], gv[j], (a * b + a * c + b * c) / 3.0;
    }
  return s;
}
} // namespace

TEST(ParameterCorrection, FootPointsOnALineAreTheOrthogonalProjectionsClampedToTheEndsWithinReach)
{
  const BSplineCurve c = straightCurve();
  Eigen::MatrixX3d points(4, 3);
  points << 0.5, 0.3, 0, 1.2, 0, -0.4, 2.5, 0.1, 0, -0.2, 0.2, 0.2;
  Eigen::MatrixXd params(4, 1);
  params << 0.9, 0.1, 0.5, 0.5;
  // Within reach 0.35 only the first (0.3 off the line) and the last (0.346 off its end).
  Eigen::MatrixXd reached = params;
  EXPECT_EQ(correctParameters(c, points, reached, 0.35), 2);
  EXPECT_NEAR(reached(0), 0.25, 1e-12);
  EXPECT_EQ(reached(1), 0.1);
  EXPECT_EQ(reached(2), 0.5);
  EXPECT_DOUBLE_EQ(reached(3), 0.0);
  EXPECT_EQ(correctParameters(c, points, params, 1.0), 4);
  EXPECT_NEAR(params(0), 0.25, 1e-12);
  EXPECT_NEAR(params(1), 0.6, 1e-12);
  EXPECT_DOUBLE_EQ(params(2), 1.0); // beyond the end: the end
  EXPECT_DOUBLE_EQ(params(3), 0.0);
  // Already at their foot points: nothing moves.
  EXPECT_EQ(correctParameters(c, points, params, 1.0), 0);
}

TEST(ParameterCorrection, FootPointsOnAParabolicSurfaceAreWherePointsLeftItAlongItsNormal)
{
  const BSplineSurface s = parabolicSurface();
  // The surface reproduces z = u² (checks the blossom control points).
  const Eigen::Matrix3d d = evaluateSurface(s, 0.37, 0.8);
  EXPECT_NEAR(d(0, 2), 0.37 * 0.37, 1e-14);
  const int n = 50;
  Eigen::MatrixX3d points(n, 3);
  Eigen::MatrixXd params(n, 2), start(n, 2);
  for (int i = 0; i < n; ++i)
  {
    const double u = 0.1 + 0.8 * i / (n - 1.0), v = 0.2 + 0.6 * ((i * 7) % n) / n;
    // A point off the surface along its normal (−2u, 0, 1): its foot point is (u, v).
    const Eigen::Vector3d normal = Eigen::Vector3d(-2 * u, 0, 1).normalized();
    points.row(i) = (Eigen::Vector3d(u, v, u * u) + 0.05 * normal).transpose();
    start.row(i) << u + 0.15 * std::sin(7.0 * i), v - 0.1 * std::cos(5.0 * i);
  }
  params = start;
  EXPECT_EQ(correctParameters(s, points, params, 1.0), n);
  for (int i = 0; i < n; ++i)
  {
    const double u = 0.1 + 0.8 * i / (n - 1.0), v = 0.2 + 0.6 * ((i * 7) % n) / n;
    EXPECT_NEAR(params(i, 0), u, 1e-10) << i;
    EXPECT_NEAR(params(i, 1), v, 1e-10) << i;
  }
}

namespace
{
// A unit cube with a bump on its top and bottom, z += 0.15 sin(πx) sin(πy), sampled at
// parameters distorted along every axis (t + 0.12 sin 2πt keeps 0, ½ and 1): the partition's
// parameters of each vertex are not where a coarse spline of the bump would put it.
Eigen::Vector3d bumpedCube(const Eigen::Vector3d& c)
{
  Eigen::Vector3d t = c;
  for (int d = 0; d < 3; ++d)
    t[d] += 0.12 * std::sin(2 * M_PI * c[d]);
  t[2] += 0.15 * std::sin(M_PI * t[0]) * std::sin(M_PI * t[1]) * (2 * t[2] - 1);
  return t;
}

double meshToSolid(int rounds)
{
  const PillowPartitionResult p = test::syntheticPillowPartition(8, bumpedCube);
  PillowFitOptions o;
  o.grid = { 5, 5, 5, 4 };
  o.maxIterations = 60;
  o.parameterCorrection = rounds;
  PillowFit fit = pillowInitialSolids(p, o);
  pillowFitCurves(fit, p, o);
  pillowFitSurfaces(fit, p, o);
  EXPECT_TRUE(assessQuality(fit.solids).certifiedPositive) << rounds;
  const MultiPatch mp = computeTopology(fit.solids);
  const double measured = pillowBoundaryDistance(mp, p).meshToSolidMax;
  // The pipeline's mesh side starts from the parameters, which the correction left behind; its
  // max is still the distance of the vertices on the outer faces to the solids' boundary.
  std::vector<Eigen::Vector3d> outer;
  test::forOuterVertices(p, [&](int b, Eigen::Index v) {
    outer.push_back(p.blocks[b].mesh.vertices.row(v).transpose());
  });
  Eigen::MatrixX3d points(static_cast<Eigen::Index>(outer.size()), 3);
  for (size_t i = 0; i < outer.size(); ++i)
    points.row(static_cast<Eigen::Index>(i)) = outer[i].transpose();
  EXPECT_NEAR(measured, boundaryFittingError(mp, points).maxRel, 1e-12) << rounds;
  return measured;
}
} // namespace

TEST(ParameterCorrection, BringsTheFittedBoundaryCloserToDistortedData)
{
  const double paper = meshToSolid(0), corrected = meshToSolid(2);
  std::cout << "mesh-to-solid max: fixed parameters " << paper << ", corrected " << corrected << "\n";
  EXPECT_LT(corrected, 0.7 * paper);
}
