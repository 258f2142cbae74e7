#include "fitting/DensityKnots.h"

#include "mesh/BoundarySurface.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace pillow
{

KnotVector densityKnots(const std::vector<double>& samples, const std::vector<double>& weights,
  int nCoefs, int degree, double uniformShare)
{
  if (!(uniformShare > 0.0 && uniformShare <= 1.0))
    throw std::invalid_argument("the knots' uniform share must lie in (0,1]");
  if (samples.size() != weights.size())
    throw std::invalid_argument("density knots: one weight per sample");
  for (size_t i = 0; i < samples.size(); ++i)
    if (!(samples[i] >= 0.0 && samples[i] <= 1.0 && weights[i] >= 0.0))
      throw std::invalid_argument("density knots: samples must lie in [0,1] with weights >= 0");
  const int spans = nCoefs - degree;
  const double total = std::accumulate(weights.begin(), weights.end(), 0.0);
  if (!(total > 0.0) || uniformShare == 1.0 || spans < 2)
    return KnotVector::uniformClamped(degree, nCoefs);
  // Each sample is a box of one uniform span's width centred on it, so a cluster narrower than
  // a span still gets spans of a bounded width, and the mass function is continuous and
  // strictly increasing: the knots are distinct. Boxes reaching past an end are folded back
  // (mirror samples), so evenly spread data give uniform knots rather than wider end spans.
  // The data density is then at most spans (2 spans within half a span of an end, where a box
  // and its mirror overlap), so no span is thinner than 1 / (spans (share + k (1 - share) spans)),
  // k = 1 inside, 2 at the ends.
  const double h = 1.0 / spans;
  std::vector<std::pair<double, double>> boxes;
  for (size_t i = 0; i < samples.size(); ++i)
  {
    boxes.emplace_back(samples[i], weights[i]);
    if (samples[i] < 0.5 * h)
      boxes.emplace_back(-samples[i], weights[i]);
    if (samples[i] > 1.0 - 0.5 * h)
      boxes.emplace_back(2.0 - samples[i], weights[i]);
  }
  std::sort(boxes.begin(), boxes.end());
  std::vector<double> centre(boxes.size()), before(boxes.size() + 1, 0.0);
  for (size_t i = 0; i < boxes.size(); ++i)
  {
    centre[i] = boxes[i].first;
    before[i + 1] = before[i] + boxes[i].second;
  }
  auto dataMass = [&](double x) {
    // Boxes left of x count whole, those over x in part.
    const size_t lo = std::lower_bound(centre.begin(), centre.end(), x - 0.5 * h) - centre.begin();
    const size_t hi = std::upper_bound(centre.begin() + lo, centre.end(), x + 0.5 * h) - centre.begin();
    double m = before[lo];
    for (size_t i = lo; i < hi; ++i)
      m += boxes[i].second * ((x - centre[i]) / h + 0.5);
    return m;
  };
  const double m0 = dataMass(0.0), m1 = dataMass(1.0);
  auto mass = [&](double x) {
    return uniformShare * x + (1.0 - uniformShare) * (dataMass(x) - m0) / (m1 - m0);
  };
  std::vector<double> interior;
  double left = 0.0;
  for (int j = 1; j < spans; ++j)
  {
    const double target = static_cast<double>(j) / spans;
    double a = left, b = 1.0;
    for (int it = 0; it < 60; ++it)
    {
      const double c = 0.5 * (a + b);
      (mass(c) < target ? a : b) = c;
    }
    interior.push_back(0.5 * (a + b));
    left = interior.back();
  }
  return KnotVector::clamped(degree, interior);
}

std::array<KnotVector, 3> densityAxisKnots(const PillowPartitionResult& partition,
  const std::array<int, 4>& grid, int degree, double uniformShare)
{
  std::array<std::vector<double>, 3> samples, weights;
  for (int b = 1; b < kPillowBlocks; ++b)
  {
    const auto ax = frustumFaceAxes(b);
    const TetMesh& mesh = partition.blocks[b].mesh;
    const Eigen::MatrixX3d& s = partition.blocks[b].blockCoords;
    // Area rather than vertex count: the mesh's own grading would otherwise move the knots.
    Eigen::VectorXd area = Eigen::VectorXd::Zero(s.rows());
    for (const auto& f : boundaryFacesWhere(mesh, [&](int v) { return s(v, 2) == 0.0; }))
    {
      const Eigen::RowVector3d e1 = mesh.vertices.row(f[1]) - mesh.vertices.row(f[0]);
      const Eigen::RowVector3d e2 = mesh.vertices.row(f[2]) - mesh.vertices.row(f[0]);
      const double third = e1.cross(e2).norm() / 6.0;
      for (int v : f)
        area[v] += third;
    }
    for (Eigen::Index v = 0; v < s.rows(); ++v)
      if (area[v] > 0.0)
        for (int l = 0; l < 2; ++l)
        {
          samples[ax[l]].push_back(s(v, l));
          weights[ax[l]].push_back(area[v]);
        }
  }
  std::array<KnotVector, 3> knots;
  for (int a = 0; a < 3; ++a)
    knots[a] = densityKnots(samples[a], weights[a], grid[a], degree, uniformShare);
  return knots;
}

} // namespace pillow
