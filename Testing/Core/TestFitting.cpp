// The product's fitting stages (PillowFitting.h: eqs. 16, 20, 24, 25) on pillow partitions with
// known answers, and `--method single` on data sampled from a known B-spline: reproduction of
// maps the splines hold exactly, the points each stage may move, validity kept where least
// squares breaks it, the smoothing stage lowering eq. 25.
#include "analysis/FitMetrics.h"
#include "analysis/Quality.h"
#include "fitting/InitialSolids.h"
#include "fitting/InterfaceEdgePairs.h"
#include "fitting/LeastSquaresFit.h"
#include "fitting/PillowFitData.h"
#include "fitting/PillowFitting.h"
#include "fitting/StageProblem.h"
#include "layout/PillowedPolycube.h"
#include "validity/CertifiedJacobian.h"
#include "validity/ObjectGrid.h"
#include "validity/ObjectPropositions.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>
#include <cmath>
#include <functional>
#include <random>

using namespace pillow;

namespace
{
using Map = std::function<Eigen::Vector3d(const Eigen::Vector3d&)>;

// A valid cubic solid: a smooth, mild deformation of an affine map.
BSplineSolid knownSolid(int n)
{
  const auto kv = KnotVector::uniformClamped(3, n);
  BSplineSolid h = affineSolid({ kv, kv, kv }, Eigen::Vector3d(2, 1.5, 1).asDiagonal(), Eigen::Vector3d::Zero());
  for (Eigen::Index r = 0; r < h.coefs.rows(); ++r)
  {
    const Eigen::Vector3d p = h.coefs.row(r).transpose();
    h.coefs.row(r) += 0.08 * Eigen::RowVector3d(std::sin(2 * p.y()), std::cos(1.5 * p.z()), std::sin(p.x()));
  }
  return h;
}

Eigen::MatrixX3d randomParams(int N, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(0, 1);
  Eigen::MatrixX3d P(N, 3);
  for (int r = 0; r < N; ++r)
    P.row(r) << U(rng), U(rng), U(rng);
  return P;
}

Eigen::MatrixX3d sample(const BSplineSolid& h, const Eigen::MatrixX3d& uvw)
{
  Eigen::MatrixX3d V(uvw.rows(), 3);
  for (Eigen::Index r = 0; r < uvw.rows(); ++r)
    V.row(r) = evaluateSolid(h, uvw.row(r).transpose(), 0).x.transpose();
  return V;
}

const Eigen::Matrix3d kShear = (Eigen::Matrix3d() << 1.2, 0.3, -0.1, 0.1, 0.9, 0.2, 0.05, -0.2, 1.1).finished();

Eigen::Vector3d affine(const Eigen::Vector3d& c)
{
  return kShear * c + Eigen::Vector3d(0.3, -0.2, 0.5);
}

// Cubic in the cube coordinates, so cubic in each block parameter (the block maps are
// trilinear): the cubic splines of the chain hold every block's map exactly.
Eigen::Vector3d cubic(const Eigen::Vector3d& c)
{
  return Eigen::Vector3d(c[0] + 0.1 * c[1] * c[1] * c[2], 1.1 * c[1] + 0.08 * c[0] * c[2] * c[2],
    c[2] + 0.06 * c[0] * c[0] * c[1] - 0.05 * c[0] * c[0] * c[0]);
}

// The fitting weights of the validity terms all 0: E_fit alone, whose minimizer is the map.
PillowFitOptions pureFitOptions()
{
  PillowFitOptions o;
  o.grid = { 5, 5, 5, 4 };
  o.weights.lambdaC = o.weights.lambdaS = o.weights.muS = o.weights.lambdaH = o.weights.muH = 0;
  return o;
}

/// Where a stage's fit is checked: on the blocks' edges, their faces, or throughout.
enum class Where
{
  Edges,
  Faces,
  Volume
};

/// The largest distance between the solids and the map (through the layout's block maps) at 5
/// parameters per direction of every block: on its 12 edges (two of them at 0 or 1), its 6
/// faces (one) or anywhere.
double deviationFrom(const std::vector<BSplineSolid>& solids, const Map& place, Where where,
  const BlockLayout& layout = pillowLayout())
{
  double worst = 0;
  for (int b = 0; b < layout.numBlocks(); ++b)
    for (int k = 0; k <= 4; ++k)
      for (int j = 0; j <= 4; ++j)
        for (int i = 0; i <= 4; ++i)
        {
          const int atSide = (i % 4 == 0) + (j % 4 == 0) + (k % 4 == 0);
          if ((where == Where::Edges && atSide < 2) || (where == Where::Faces && atSide < 1))
            continue;
          const Eigen::Vector3d u(i / 4.0, j / 4.0, k / 4.0);
          worst = std::max(worst, (evaluateSolid(solids[b], u, 0).x - place(layout.toDomain(b, u))).norm());
        }
  return worst;
}

/// Per global row, whether the stage may move it: an inner point of a curve (the curves
/// stage), of a face (the faces stage) or of a solid (the solids and smoothing stages).
std::vector<char> movableRows(const PillowTopology& t, Where what)
{
  std::vector<char> movable(t.numGlobal, 0);
  if (what == Where::Edges)
    for (const PillowEntity& c : t.curves)
      for (size_t i = 1; i + 1 < c.globalIds.size(); ++i)
        movable[c.globalIds[i]] = 1;
  if (what == Where::Faces)
    for (const PillowEntity& f : t.faces)
      for (int v = 1; v + 1 < f.sizes[1]; ++v)
        for (int u = 1; u + 1 < f.sizes[0]; ++u)
          movable[f.globalIds[u + f.sizes[0] * v]] = 1;
  if (what == Where::Volume)
    for (int b = 0; b < t.numBlocks(); ++b)
    {
      const auto n = t.sizes[b];
      for (int k = 1; k + 1 < n[2]; ++k)
        for (int j = 1; j + 1 < n[1]; ++j)
          for (int i = 1; i + 1 < n[0]; ++i)
            movable[t.globalId[b][i + n[0] * (j + n[1] * k)]] = 1;
    }
  return movable;
}

/// The rows that moved from `before` to `after` and may not have (bit for bit).
int strayRows(const PillowFit& before, const PillowFit& after, Where what)
{
  const ControlPoints X0 = gatherGlobal(before.topology, before.solids),
                      X1 = gatherGlobal(after.topology, after.solids);
  const std::vector<char> movable = movableRows(before.topology, what);
  int stray = 0;
  for (Eigen::Index r = 0; r < X0.rows(); ++r)
    stray += !movable[r] && !(X0.row(r).array() == X1.row(r).array()).all();
  return stray;
}

/// The exact solids of a multilinear image of the layout's blocks on the fit's knots: the map at
/// the Greville abscissae (linear precision, per direction).
std::vector<BSplineSolid> exactSolids(const PillowFit& fit, const Map& place, const BlockLayout& layout = pillowLayout())
{
  std::vector<BSplineSolid> exact = fit.solids;
  for (int b = 0; b < layout.numBlocks(); ++b)
  {
    BSplineSolid& h = exact[b];
    const std::array<std::vector<double>, 3> g = { h.basis[0].greville(), h.basis[1].greville(),
      h.basis[2].greville() };
    const auto n = h.sizes();
    for (int l = 0; l < h.numCoefs(); ++l) // local index i + n0 (j + n1 k)
      h.coefs.row(l) =
        place(layout.toDomain(b, Eigen::Vector3d(g[0][l % n[0]], g[1][l / n[0] % n[1]], g[2][l / (n[0] * n[1])])))
          .transpose();
  }
  return exact;
}

/// The curves, faces and solids stages from `initial`, each checked to move only its own points
/// (bit for bit).
struct EntityStagesRun
{
  PillowFit curves, faces, solids;
};

EntityStagesRun runEntityStages(const PillowFit& initial, const PillowPartitionResult& p, const PillowFitOptions& o)
{
  EntityStagesRun r{ initial, {}, {} };
  pillowFitCurves(r.curves, p, o);
  EXPECT_EQ(strayRows(initial, r.curves, Where::Edges), 0);
  r.faces = r.curves;
  pillowFitSurfaces(r.faces, p, o);
  EXPECT_EQ(strayRows(r.curves, r.faces, Where::Faces), 0);
  r.solids = r.faces;
  pillowFitSolids(r.solids, p, o);
  EXPECT_EQ(strayRows(r.faces, r.solids, Where::Volume), 0);
  return r;
}

double maxCoefDifference(const std::vector<BSplineSolid>& a, const std::vector<BSplineSolid>& b)
{
  double d = 0;
  for (size_t s = 0; s < a.size(); ++s)
    d = std::max(d, (a[s].coefs - b[s].coefs).cwiseAbs().maxCoeff());
  return d;
}

/// RMS distance of the solids stage's data (every block's inner vertices, solidData) from the
/// solids at their parameters.
double innerDataRms(const std::vector<BSplineSolid>& solids, const PillowPartitionResult& p)
{
  double sum = 0;
  Eigen::Index count = 0;
  for (int b = 0; b < static_cast<int>(p.blocks.size()); ++b)
  {
    const FitData data = solidData(b, p);
    for (Eigen::Index r = 0; r < data.points.rows(); ++r)
      sum += (evaluateSolid(solids[b], data.params.row(r).transpose(), 0).x - data.points.row(r).transpose())
               .squaredNorm();
    count += data.points.rows();
  }
  return std::sqrt(sum / count);
}

/// Eq. 25 of the solids as the paper states it: (1 − λf) E_smooth over the Prop. 4 pairs of
/// every interface + λf E_fair of every solid over L², L the control points' bbox diagonal.
double eq25(const std::vector<BSplineSolid>& solids, double lambdaF)
{
  const std::vector<ControlGrid> grids = concatenatedGrids(solids);
  ControlPoints X(grids.back().offset + grids.back().numPoints(), 3);
  for (size_t s = 0; s < solids.size(); ++s)
    X.middleRows(grids[s].offset, grids[s].numPoints()) = solids[s].coefs;
  double e = smoothnessEnergy(X, interfaceEdgePairs(computeTopology(solids)), 1 - lambdaF, nullptr);
  const double L = boundingBoxDiagonal(X);
  for (const BSplineSolid& h : solids)
    e += FairnessOperator(std::vector<KnotVector>(h.basis.begin(), h.basis.end()), 4)
           .value(h.coefs, lambdaF / (L * L), nullptr);
  return e;
}
} // namespace

// Every stage on the pillow partition of an affine image of the unit cube, E_fit alone: the
// exact solids (the map at the Greville abscissae) are the minimizer, each stage brings the
// points it moves onto them and leaves every other point bit for bit.
TEST(Fitting, StagesReproduceAnAffineImageOfThePillowedCube)
{
  const PillowPartitionResult p = test::syntheticPillowPartition(8, affine);
  const PillowFitOptions o = pureFitOptions();
  PillowFit fit = pillowInitialSolids(p, o);
  EXPECT_NE(fit.log.find("initial solids valid"), std::string::npos) << fit.log;
  const std::vector<BSplineSolid> exact = exactSolids(fit, affine);
  const double start = maxCoefDifference(fit.solids, exact);
  const FitError e0 = pillowFittingError(fit.solids, p);
  // The layouts' measure (block coordinates) is the pillow's (cube coordinates through the
  // block maps) where the partition is unfolded, as here.
  EXPECT_NEAR(layoutFittingError(fit.solids, p).rmsRel, e0.rmsRel, 1e-12 * e0.rmsRel + 1e-15);
  const auto [curves, faces, solids] = runEntityStages(fit, p, o);
  const FitError e = pillowFittingError(solids.solids, p);
  std::cout << "control points off the exact ones: initial " << start << ", solids "
            << maxCoefDifference(solids.solids, exact) << "; fitting error " << e0.rmsRel << " -> "
            << e.rmsRel << " (max " << e.maxRel << "); edges " << deviationFrom(curves.solids, affine, Where::Edges)
            << ", faces " << deviationFrom(faces.solids, affine, Where::Faces) << "\n";
  EXPECT_GT(start, 1e-4); // the sampled start is off them: the stages have work to do
  EXPECT_LT(deviationFrom(curves.solids, affine, Where::Edges), 1e-9);
  EXPECT_LT(deviationFrom(faces.solids, affine, Where::Faces), 1e-9);
  EXPECT_LT(maxCoefDifference(solids.solids, exact), 1e-9);
  EXPECT_LT(e.rmsRel, 1e-10);
  EXPECT_LT(e.maxRel, 1e-9);
  // det J: the core's is constant, det A / 27 (the core is a third of the cube per direction);
  // the frusta's that of the exact solids.
  const double coreDet = kShear.determinant() / 27;
  for (int b = 0; b < kPillowBlocks; ++b)
    for (int r = 0; r < 27; ++r)
    {
      const Eigen::Vector3d u((r % 3) / 2.0, (r / 3 % 3) / 2.0, (r / 9) / 2.0);
      const double det = evaluateSolid(solids.solids[b], u, 1).jacobian.determinant();
      const double want = b == 0 ? coreDet : evaluateSolid(exact[b], u, 1).jacobian.determinant();
      EXPECT_NEAR(det, want, 1e-8 * std::abs(want)) << "block " << b << " at " << u.transpose();
    }
  EXPECT_TRUE(assessQuality(solids.solids).certifiedPositive);
}

// The same on a cubic image: the stages' fits reproduce the known curved solids (the map
// itself, on every block's edges, faces and throughout), certified valid.
TEST(Fitting, StagesReproduceACubicImageOfThePillowedCube)
{
  const PillowPartitionResult p = test::syntheticPillowPartition(8, cubic);
  const PillowFitOptions o = pureFitOptions();
  PillowFit fit = pillowInitialSolids(p, o);
  const double start = deviationFrom(fit.solids, cubic, Where::Volume);
  pillowFitCurves(fit, p, o);
  const double edges = deviationFrom(fit.solids, cubic, Where::Edges);
  pillowFitSurfaces(fit, p, o);
  const double faces = deviationFrom(fit.solids, cubic, Where::Faces);
  pillowFitSolids(fit, p, o);
  const double volume = deviationFrom(fit.solids, cubic, Where::Volume);
  const FitError e = pillowFittingError(fit.solids, p);
  std::cout << "off the map: initial " << start << ", edges " << edges << ", faces " << faces
            << ", volume " << volume << "; fitting error " << e.rmsRel << "\n";
  EXPECT_GT(start, 1e-4);
  EXPECT_LT(edges, 1e-9);
  EXPECT_LT(faces, 1e-9);
  EXPECT_LT(volume, 1e-9);
  EXPECT_LT(e.rmsRel, 1e-10);
  EXPECT_TRUE(assessQuality(fit.solids).certifiedPositive);
}

// The solids stage (eq. 24) on data of a folded map, x + 0.3 sin(2πx) (x_x < 0 around the
// core), from the valid solids of the unfolded cube: unconstrained least squares folds the
// core, the stage lowers the fitting error and keeps every solid valid, in both modes, moving
// the solids' inner control points only.
TEST(Fitting, SolidsStageStaysValidWhereLeastSquaresFolds)
{
  const Map identity = [](const Eigen::Vector3d& c) { return c; };
  const Map folded = [](const Eigen::Vector3d& c) {
    return Eigen::Vector3d(c[0] + 0.3 * std::sin(2 * M_PI * c[0]), c[1], c[2]);
  };
  const PillowPartitionResult p = test::syntheticPillowPartition(8, identity),
                              f = test::syntheticPillowPartition(8, folded);
  for (PillowValidity mode : { PillowValidity::Paper, PillowValidity::Certified })
  {
    PillowFitOptions o;
    o.grid = { 6, 6, 6, 4 };
    o.validity = mode;
    o.maxIterations = mode == PillowValidity::Paper ? 40 : 10; // certificates are costly
    PillowFit fit = pillowInitialSolids(p, o);
    ASSERT_EQ(solidsConstraint(fit, o)->countViolations(gatherGlobal(fit.topology, fit.solids)), 0);
    if (mode == PillowValidity::Paper)
    {
      // The core's least squares on the folded data, its boundary fixed: not valid.
      const BSplineSolid& core = fit.solids[0];
      const std::vector<KnotVector> b(core.basis.begin(), core.basis.end());
      const FitData data = solidData(0, f);
      const FitTerm term = makeFitTerm(b, data.params, data.points);
      std::vector<char> fixed(core.numCoefs());
      const ControlGrid g = gridOf(core);
      for (int k = 0; k < g.sizes[2]; ++k)
        for (int j = 0; j < g.sizes[1]; ++j)
          for (int i = 0; i < g.sizes[0]; ++i)
            fixed[g.local(i, j, k)] = g.onBoundary(i, j, k);
      BSplineSolid lsq = core;
      lsq.coefs = leastSquaresFit(term, FairnessOperator(b).assemble(), 1e-6, core.coefs, fixed);
      EXPECT_GT(prop3Violations(lsq), 0);
      int negative = 0;
      for (const ElementCertificate& c : certifySolid(lsq, kCertifyDepth))
        negative += c.sign == JacobianSign::NonPositive;
      EXPECT_GT(negative, 0);
    }
    const double before = innerDataRms(fit.solids, f);
    PillowFit fitted = fit;
    pillowFitSolids(fitted, f, o);
    const double after = innerDataRms(fitted.solids, f);
    std::cout << (mode == PillowValidity::Paper ? "paper" : "certified") << ": fitting error of the folded data "
              << before << " -> " << after << "\n" << fitted.log;
    EXPECT_LT(after, (mode == PillowValidity::Paper ? 0.85 : 0.8) * before);
    EXPECT_EQ(strayRows(fit, fitted, Where::Volume), 0);
    EXPECT_EQ(solidsConstraint(fitted, o)->countViolations(gatherGlobal(fitted.topology, fitted.solids)), 0);
    if (mode == PillowValidity::Paper)
      for (const BSplineSolid& h : fitted.solids)
        EXPECT_EQ(prop3Violations(h, Prop3Test::Exhaustive), 0);
    else
      EXPECT_TRUE(assessQuality(fitted.solids).certifiedPositive);
  }
}

// The Prop. 4 pairs of eq. 25: one per control point of each shared face, both edges meeting at
// that point (one position in either solid).
TEST(Fitting, InterfaceEdgePairsOfTwoSolidsAndOfThePillowSolids)
{
  const auto kv = KnotVector::uniformClamped(3, 6);
  const BSplineSolid a = affineSolid({ kv, kv, kv }, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
  const BSplineSolid b = affineSolid({ kv, kv, kv }, Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, 1));
  const MultiPatch mp = computeTopology({ a, b });
  ASSERT_EQ(mp.interfaces.size(), 1u);
  const auto pairs = interfaceEdgePairs(mp);
  EXPECT_EQ(pairs.size(), 36u); // the shared 6×6 face
  ControlPoints X(432, 3);
  X << a.coefs, b.coefs;
  for (const EdgePair& pr : pairs)
  {
    EXPECT_EQ((X.row(pr.first.second) - X.row(pr.second.first)).norm(), 0);
    // Both point across the interface, from a (z < 1) into b (z > 1).
    EXPECT_GT(X(pr.first.second, 2) - X(pr.first.first, 2), 0);
    EXPECT_GT(X(pr.second.second, 2) - X(pr.second.first, 2), 0);
  }
  // The pillow solids of grid 5,5,5,4: the core's 6 faces of 5×5 points and the 12 faces
  // between frusta of 5×4.
  const std::vector<BSplineSolid> cube = exactSolids(pillowInitialSolids(
    test::syntheticPillowPartition(4, affine), pureFitOptions()), affine);
  EXPECT_EQ(interfaceEdgePairs(computeTopology(cube)).size(), 6u * 25 + 12u * 20);
}

// The smoothing stage (eq. 25) after the solids stage: the boundary control points of every
// solid stay bit for bit, the solids stay certified, eq. 25 and the kinks across the interfaces
// drop, with the paper's eq. 25 alone and with the product's fitting term, which keeps the
// solids nearer the data.
TEST(Fitting, SmoothFairStageKeepsValidityAndBoundariesAndLowersEq25)
{
  const PillowPartitionResult p = test::syntheticPillowPartition(8, [](const Eigen::Vector3d& c) {
    return Eigen::Vector3d(c[0] + 0.08 * std::sin(M_PI * c[1]), c[1] + 0.06 * std::sin(M_PI * c[2]),
      c[2] + 0.05 * std::sin(M_PI * c[0]) * c[1]);
  });
  PillowFitOptions o;
  o.grid = { 5, 5, 5, 4 };
  o.maxIterations = 40;
  PillowFit fit = pillowInitialSolids(p, o);
  pillowFitCurves(fit, p, o);
  pillowFitSurfaces(fit, p, o);
  pillowFitSolids(fit, p, o);
  const double lf = o.weights.lambdaF;
  const double e0 = eq25(fit.solids, lf);
  const KinkStats k0 = g1Kinks(computeTopology(fit.solids));
  std::vector<double> error;
  for (double fitWeight : { 0.0, o.smoothFitWeight })
  {
    PillowFitOptions s = o;
    s.smoothFitWeight = fitWeight;
    PillowFit smooth = fit;
    pillowSmoothFair(smooth, p, s);
    const double e = eq25(smooth.solids, lf);
    const KinkStats k = g1Kinks(computeTopology(smooth.solids));
    error.push_back(pillowFittingError(smooth.solids, p).rmsRel);
    std::cout << "fit weight " << fitWeight << ": eq. 25 " << e0 << " -> " << e << ", mean kink " << k0.meanDeg
              << " -> " << k.meanDeg << "°, fitting error " << pillowFittingError(fit.solids, p).rmsRel << " -> "
              << error.back() << "\n";
    EXPECT_EQ(strayRows(fit, smooth, Where::Volume), 0);
    EXPECT_TRUE(assessQuality(smooth.solids).certifiedPositive);
    EXPECT_LT(k.meanDeg, 0.95 * k0.meanDeg);
    EXPECT_LT(e, (fitWeight == 0 ? 0.95 : 1.0) * e0);
  }
  // Beyond the paper, the fitting term keeps the smoothed solids nearer the data.
  EXPECT_LT(error[1], 0.5 * error[0]);
}

namespace
{
// The polycube mesh bent smoothly.
Eigen::Vector3d bend(const Eigen::Vector3d& c)
{
  return Eigen::Vector3d(c[0] + 0.06 * std::sin(M_PI * c[1]), c[1] + 0.05 * std::sin(M_PI * c[2]),
    c[2] + 0.04 * std::sin(M_PI * c[0]) * c[1]);
}
} // namespace

// A curved solid on the L-shaped polycube (17 blocks, 6 direction classes): a tet mesh of the
// polycube bent smoothly, its map the identity, partitioned as the product partitions a mapped
// mesh; the product's options with 40 GFD iterations per problem.
struct CurvedLShape
{
  PolycubeCells cells{ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } };
  PillowedPolycube polycube = pillowPolycube(cells);
  TetMesh domainMesh = test::polycubeTetMesh(cells, 6);
  PillowPartitionResult partition = partitionMappedMesh(test::placedMesh(domainMesh, bend), domainMesh.vertices, polycube.layout, 8);
  PillowTopology topology = buildTopology(
    polycube.layout, std::vector<KnotVector>(polycube.layout.numClasses, KnotVector::uniformClamped(3, 5)));
  PillowFitOptions options = [] {
    PillowFitOptions o;
    o.maxIterations = 40;
    return o;
  }();
};

// The stages on a layout of more than seven blocks, the pillowed 2×1×1 box (2 cores, 10 frusta, 5
// direction classes), partitioned from a tet mesh of an affine image of it, E_fit alone: as on the
// pillowed cube, each stage brings the points it moves onto the exact solids and leaves every other
// point bit for bit. The solids tile the image (volume 2 det A), certified, and meet on the
// layout's 31 inner faces, its 10 outer squares the boundary.
TEST(Fitting, StagesReproduceAnAffineImageOfAPillowedBox)
{
  const PolycubeCells cells{ { 0, 0, 0 }, { 1, 0, 0 } };
  const PillowedPolycube box = pillowPolycube(cells);
  const TetMesh domainMesh = test::polycubeTetMesh(cells, 3);
  const PillowPartitionResult p =
    partitionMappedMesh(test::placedMesh(domainMesh, affine), domainMesh.vertices, box.layout, 8);
  const PillowTopology t =
    buildTopology(box.layout, std::vector<KnotVector>(box.layout.numClasses, KnotVector::uniformClamped(3, 5)));
  const PillowFitOptions o = pureFitOptions();
  PillowFit fit = initialSolidsOn(t, p, o);
  ASSERT_EQ(fit.solids.size(), 12u);
  EXPECT_NE(fit.log.find("initial solids valid"), std::string::npos) << fit.log;
  const std::vector<BSplineSolid> exact = exactSolids(fit, affine, box.layout);
  const double start = maxCoefDifference(fit.solids, exact);
  const auto [curves, faces, solids] = runEntityStages(fit, p, o);
  EXPECT_GT(start, 1e-4);
  EXPECT_LT(deviationFrom(curves.solids, affine, Where::Edges, box.layout), 1e-9);
  EXPECT_LT(deviationFrom(faces.solids, affine, Where::Faces, box.layout), 1e-9);
  EXPECT_LT(maxCoefDifference(solids.solids, exact), 1e-9);
  EXPECT_LT(layoutFittingError(solids.solids, p).maxRel, 1e-9);
  const QualityReport q = assessQuality(solids.solids);
  EXPECT_TRUE(q.certifiedPositive);
  EXPECT_NEAR(q.volume, 2 * kShear.determinant(), 1e-9);
  const MultiPatch mp = computeTopology(solids.solids);
  EXPECT_EQ(mp.interfaces.size(), 31u);
  EXPECT_EQ(mp.boundaries.size(), 10u);
  // One partition block per layout block.
  EXPECT_THROW(initialSolidsOn(t, test::syntheticPillowPartition(4, affine), o), std::invalid_argument);
}

// The whole chain on a curved image of the pillowed L-shape (17 blocks, 6 direction classes),
// the product's options: every stage's solids certified, each stage moving only its own points,
// eq. 25 lowering the kinks, the quality pass keeping the boundary where the faces put it.
TEST(Fitting, ChainOnACurvedPillowedLShape)
{
  const CurvedLShape l;
  const PillowPartitionResult& p = l.partition;
  const PillowFitOptions& o = l.options;
  PillowFit fit = initialSolidsOn(l.topology, p, o);
  ASSERT_EQ(fit.solids.size(), 17u);
  const double e0 = layoutFittingError(fit.solids, p).rmsRel;
  const auto [curves, faces, solids] = runEntityStages(fit, p, o);
  PillowFit smooth = solids;
  pillowSmoothFair(smooth, p, o);
  EXPECT_EQ(strayRows(solids, smooth, Where::Volume), 0);
  const KinkStats k0 = g1Kinks(computeTopology(solids.solids)), k = g1Kinks(computeTopology(smooth.solids));
  const double e = layoutFittingError(solids.solids, p).rmsRel;
  std::cout << "fitting error " << e0 << " -> " << e << "; mean kink " << k0.meanDeg << " -> " << k.meanDeg << "°\n";
  EXPECT_LT(e, 0.5 * e0);
  EXPECT_LT(k.meanDeg, k0.meanDeg);
  for (const PillowFit* f : std::initializer_list<const PillowFit*>{ &fit, &curves, &faces, &solids, &smooth })
    EXPECT_TRUE(assessQuality(f->solids).certifiedPositive);
  PillowFit raised = smooth;
  pillowRaiseJacobian(raised, o);
  const QualityReport q0 = assessQuality(smooth.solids), q = assessQuality(raised.solids);
  EXPECT_TRUE(q.certifiedPositive);
  EXPECT_GE(q.minScaledJacobian, q0.minScaledJacobian);
  EXPECT_NEAR(q.volume, q0.volume, 1e-3 * q0.volume);
  const MultiPatch mp = computeTopology(raised.solids);
  EXPECT_EQ(mp.interfaces.size(), 44u);
  EXPECT_EQ(mp.boundaries.size(), 14u);
}

// Deterministic on any number of workers: the chain's solids on the L-shape with one and with two
// are the same bit for bit.
TEST(Fitting, ChainOnAPillowedLShapeDoesNotDependOnTheWorkers)
{
  const CurvedLShape l;
  std::vector<std::vector<BSplineSolid>> results;
  for (int threads : { 1, 2 })
  {
    PillowFitOptions o = l.options;
    o.threads = threads;
    PillowFit fit = initialSolidsOn(l.topology, l.partition, o);
    pillowFitCurves(fit, l.partition, o);
    pillowFitSurfaces(fit, l.partition, o);
    pillowFitSolids(fit, l.partition, o);
    pillowSmoothFair(fit, l.partition, o);
    results.push_back(fit.solids);
  }
  for (size_t b = 0; b < results[0].size(); ++b)
    EXPECT_EQ(results[0][b].coefs, results[1][b].coefs) << "block " << b;
}

TEST(Fitting, SingleMethodLeastSquaresReproducesCubicSolid)
{
  const BSplineSolid truth = knownSolid(6);
  const Eigen::MatrixX3d uvw = randomParams(3000, 4);
  LeastSquaresOptions o;
  o.fairness = 1e-12;
  const BSplineSolid h = fitSolidLeastSquares(truth.basis, uvw, sample(truth, uvw), o);
  EXPECT_LT((h.coefs - truth.coefs).cwiseAbs().maxCoeff(), 1e-6);
}
