#include "fitting/SmoothFair.h"

#include "fitting/GridFit.h"

#include <stdexcept>

namespace pillow
{

std::vector<ControlGrid> concatenatedGrids(const std::vector<BSplineSolid>& solids)
{
  std::vector<ControlGrid> grids;
  int offset = 0;
  for (const auto& h : solids)
  {
    ControlGrid g = gridOf(h);
    g.offset = offset;
    offset += g.numPoints();
    grids.push_back(g);
  }
  return grids;
}

std::vector<EdgePair> interfaceEdgePairs(const MultiPatch& mp)
{
  const auto grids = concatenatedGrids(mp.patches);
  std::vector<EdgePair> pairs;
  for (const auto& f : mp.interfaces)
  {
    const int p = f.first.patch, q = f.second.patch;
    if (p < 0 || q < 0 || p >= static_cast<int>(grids.size()) || q >= static_cast<int>(grids.size()))
      throw std::invalid_argument("interfaceEdgePairs: interface names a missing patch");
    const ControlGrid &gp = grids[p], &gq = grids[q];
    const int dp = (f.first.side - 1) / 2, dq = (f.second.side - 1) / 2;
    const bool up = (f.first.side - 1) % 2 == 1, uq = (f.second.side - 1) % 2 == 1;
    for (int d = 0; d < 3; ++d)
      if (d != dp && gp.sizes[d] != gq.sizes[f.dirMap[d]])
        throw std::invalid_argument("interfaceEdgePairs: the two faces' control grids differ");
    if (gp.sizes[dp] < 2 || gq.sizes[dq] < 2)
      throw std::invalid_argument("interfaceEdgePairs: a patch has one layer of control points");
    std::array<int, 3> a{ 0, 0, 0 }, hi = gp.sizes;
    hi[dp] = 1;
    for (a[2] = 0; a[2] < hi[2]; ++a[2])
      for (a[1] = 0; a[1] < hi[1]; ++a[1])
        for (a[0] = 0; a[0] < hi[0]; ++a[0])
        {
          std::array<int, 3> face = a, inner = a, fq{}, iq{};
          face[dp] = up ? gp.sizes[dp] - 1 : 0;
          inner[dp] = up ? gp.sizes[dp] - 2 : 1;
          for (int d = 0; d < 3; ++d)
            if (d != dp)
            {
              const int e = f.dirMap[d];
              fq[e] = f.dirOrientation[d] ? a[d] : gq.sizes[e] - 1 - a[d];
            }
          iq = fq;
          fq[dq] = uq ? gq.sizes[dq] - 1 : 0;
          iq[dq] = uq ? gq.sizes[dq] - 2 : 1;
          // Both edges point from the first patch into the second (Prop. 4).
          pairs.push_back({ { gp.point(inner[0], inner[1], inner[2]), gp.point(face[0], face[1], face[2]) },
            { gq.point(fq[0], fq[1], fq[2]), gq.point(iq[0], iq[1], iq[2]) } });
        }
  }
  return pairs;
}

SmoothFairResult smoothAndFair(const std::vector<BSplineSolid>& solids,
  const std::vector<EdgePair>& pairs, const SmoothFairOptions& o)
{
  if (!(o.lambdaF >= 0 && o.lambdaF <= 1))
    throw std::invalid_argument("smoothAndFair: λf must lie in [0, 1]");
  const auto grids = concatenatedGrids(solids);
  const int N = grids.empty() ? 0 : grids.back().offset + grids.back().numPoints();
  ControlPoints X0(N, 3);
  std::vector<char> fixed(N, 0);
  std::vector<FairnessOperator> fair;
  for (size_t s = 0; s < solids.size(); ++s)
  {
    if (!solids[s].isConsistent())
      throw std::invalid_argument("smoothAndFair: inconsistent solid");
    const ControlGrid& g = grids[s];
    X0.middleRows(g.offset, g.numPoints()) = solids[s].coefs;
    for (int k = 0; k < g.sizes[2]; ++k)
      for (int j = 0; j < g.sizes[1]; ++j)
        for (int i = 0; i < g.sizes[0]; ++i)
          fixed[g.point(i, j, k)] = g.onBoundary(i, j, k);
    fair.emplace_back(std::vector<KnotVector>(solids[s].basis.begin(), solids[s].basis.end()),
      o.fairSamplesPerSpan);
  }
  for (const auto& pr : pairs)
    for (int r : { pr.first.first, pr.first.second, pr.second.first, pr.second.second })
      if (r < 0 || r >= N)
        throw std::invalid_argument("smoothAndFair: edge pair outside the solids' points");
  auto validity = solidValidity(solids, grids, N, o.validity);
  const double L = boundingBoxDiagonal(X0);
  const double wFair = o.lambdaF / (L > 0 ? L * L : 1.0), wSmooth = 1 - o.lambdaF;

  GFDProblem p;
  p.fixed = fixed;
  p.validity = validity.get();
  double len = 0;
  for (const auto& g : grids)
    len += meanEdgeLength(g, X0) / grids.size();
  p.characteristicLength = len > 0 ? len : 1;
  p.energy = [&](const ControlPoints& X, ControlPoints* grad) {
    double e = smoothnessEnergy(X, pairs, wSmooth, grad);
    for (size_t s = 0; s < grids.size(); ++s)
    {
      const ControlGrid& g = grids[s];
      Eigen::MatrixX3d gs = Eigen::MatrixX3d::Zero(g.numPoints(), 3);
      e += fair[s].value(X.middleRows(g.offset, g.numPoints()), wFair, grad ? &gs : nullptr);
      if (grad)
        grad->middleRows(g.offset, g.numPoints()) += gs;
    }
    return e;
  };
  // Jacobi preconditioner: the diagonal of the fairness Hessian plus the smoothness terms'
  // curvature scale 2/(P |e|²) on the points of each pair.
  Eigen::VectorXd diag = Eigen::VectorXd::Zero(N);
  for (size_t s = 0; s < grids.size(); ++s)
    diag.segment(grids[s].offset, grids[s].numPoints()) = 2 * wFair * fair[s].diagonal();
  for (const auto& pr : pairs)
    for (const auto& e : { pr.first, pr.second })
    {
      const double l2 = (X0.row(e.second) - X0.row(e.first)).squaredNorm();
      if (l2 > 0)
        for (int r : { e.first, e.second })
          diag(r) += 2 * wSmooth / (pairs.size() * l2);
    }
  for (int i = 0; i < N; ++i)
    if (!(diag(i) > 0))
      diag(i) = 1;
  p.precondition = [diag](const ControlPoints& r) {
    return ControlPoints(r.array().colwise() / diag.array());
  };
  SmoothFairResult out;
  out.report = minimizeGFD(p, X0, o.gfd);
  out.solids = solids;
  for (size_t s = 0; s < solids.size(); ++s)
    out.solids[s].coefs = out.report.X.middleRows(grids[s].offset, grids[s].numPoints());
  return out;
}

} // namespace pillow
