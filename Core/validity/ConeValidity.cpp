#include "validity/ConeValidity.h"

#include "validity/MinimumCone.h"
#include "validity/TripleProducts.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pillow
{

ConeValidity::ConeValidity(int numPoints, const ConeValidityOptions& options)
  : numPoints_(numPoints)
  , opt_(options)
{
}

int ConeValidity::edgeId(int from, int to)
{
  if (from < 0 || to < 0 || from >= numPoints_ || to >= numPoints_ || from == to)
    throw std::invalid_argument("ConeValidity: edge outside the control-point array");
  const long long key = static_cast<long long>(from) * numPoints_ + to;
  auto it = edgeLookup_.find(key);
  if (it != edgeLookup_.end())
    return it->second;
  const int id = static_cast<int>(edgeFrom_.size());
  edgeFrom_.push_back(from);
  edgeTo_.push_back(to);
  edgeLookup_.emplace(key, id);
  return id;
}

void ConeValidity::addCondition(int proposition, const std::array<EdgeList, 3>& edges,
  const std::array<Vectors, 3>& fixed)
{
  if (proposition < 1 || proposition > 3)
    throw std::invalid_argument("ConeValidity: proposition must be 1, 2 or 3");
  Condition c;
  c.kind = proposition;
  for (int s = 0; s < 3; ++s)
  {
    c.edge[s] = static_cast<int>(edgeIds_.size());
    c.fixed[s] = static_cast<int>(fixedVecs_.size());
    if (s < proposition)
    {
      for (const auto& e : edges[s])
        edgeIds_.push_back(edgeId(e.first, e.second));
      fixedVecs_.insert(fixedVecs_.end(), fixed[s].begin(), fixed[s].end());
    }
  }
  c.edge[3] = static_cast<int>(edgeIds_.size());
  c.fixed[3] = static_cast<int>(fixedVecs_.size());
  conds_.push_back(c);
  finalized_ = false;
}

void ConeValidity::addGridConditions(const ControlGrid& g)
{
  const int dim = g.dim;
  for (int d = 0; d < dim; ++d)
    if (g.degrees[d] < 1 || g.sizes[d] <= g.degrees[d])
      throw std::invalid_argument("ConeValidity: grid needs more control points than its degree");
  std::array<int, 3> count{ 1, 1, 1 }, span{ 0, 0, 0 };
  for (int d = 0; d < dim; ++d)
  {
    count[d] = g.sizes[d] - g.degrees[d];
    span[d] = g.degrees[d];
  }
  for (int K = 0; K < count[2]; ++K)
    for (int J = 0; J < count[1]; ++J)
      for (int I = 0; I < count[0]; ++I)
      {
        // Sub-grid G_IJK (eq. 5): points I..I+d_u etc.; set s: its edges along direction s.
        std::array<EdgeList, 3> sets;
        for (int s = 0; s < dim; ++s)
        {
          std::array<int, 3> lo{ I, J, K }, hi{ I + span[0], J + span[1], K + span[2] };
          hi[s] -= 1;
          for (int k = lo[2]; k <= hi[2]; ++k)
            for (int j = lo[1]; j <= hi[1]; ++j)
              for (int i = lo[0]; i <= hi[0]; ++i)
                sets[s].emplace_back(
                  g.point(i, j, k), g.point(i + (s == 0), j + (s == 1), k + (s == 2)));
        }
        addCondition(dim, sets);
      }
}

void ConeValidity::finalize()
{
  if (finalized_)
    return;
  const int nE = static_cast<int>(edgeFrom_.size()), nC = static_cast<int>(conds_.size());
  pointEdgeStart_.assign(numPoints_ + 1, 0);
  for (int e = 0; e < nE; ++e)
  {
    ++pointEdgeStart_[edgeFrom_[e] + 1];
    ++pointEdgeStart_[edgeTo_[e] + 1];
  }
  for (int p = 0; p < numPoints_; ++p)
    pointEdgeStart_[p + 1] += pointEdgeStart_[p];
  pointEdges_.assign(pointEdgeStart_.back(), 0);
  std::vector<int> fill(pointEdgeStart_.begin(), pointEdgeStart_.end() - 1);
  for (int e = 0; e < nE; ++e)
  {
    pointEdges_[fill[edgeFrom_[e]]++] = e;
    pointEdges_[fill[edgeTo_[e]]++] = e;
  }
  edgeCondStart_.assign(nE + 1, 0);
  for (int c = 0; c < nC; ++c)
    for (int q = conds_[c].edge[0]; q < conds_[c].edge[3]; ++q)
      ++edgeCondStart_[edgeIds_[q] + 1];
  for (int e = 0; e < nE; ++e)
    edgeCondStart_[e + 1] += edgeCondStart_[e];
  edgeConds_.assign(edgeCondStart_.back(), 0);
  fill.assign(edgeCondStart_.begin(), edgeCondStart_.end() - 1);
  for (int c = 0; c < nC; ++c)
    for (int q = conds_[c].edge[0]; q < conds_[c].edge[3]; ++q)
    {
      const int e = edgeIds_[q];
      // An edge listed twice in one condition still maps to it once.
      if (fill[e] == edgeCondStart_[e] || edgeConds_[fill[e] - 1] != c)
        edgeConds_[fill[e]++] = c;
    }
  stamp_.assign(nC, 0);
  changedSlot_.assign(nE, -1);
  finalized_ = true;
}

void ConeValidity::unitVectors(const ControlPoints& X, std::vector<Eigen::Vector3d>& T) const
{
  if (X.rows() != numPoints_)
    throw std::invalid_argument("ConeValidity: control-point array of the wrong size");
  T.resize(edgeFrom_.size());
  for (size_t e = 0; e < edgeFrom_.size(); ++e)
  {
    const Eigen::Vector3d d = (X.row(edgeTo_[e]) - X.row(edgeFrom_[e])).transpose();
    const double n = d.norm();
    T[e] = (n > 0 && std::isfinite(n)) ? Eigen::Vector3d(d / n) : Eigen::Vector3d::Zero();
  }
}

void ConeValidity::gatherSets(const Condition& c, const std::vector<Eigen::Vector3d>& T,
  std::array<Vectors, 3>& sets) const
{
  for (int s = 0; s < 3; ++s)
  {
    sets[s].clear();
    for (int q = c.edge[s]; q < c.edge[s + 1]; ++q)
      sets[s].push_back(T[edgeIds_[q]]);
    sets[s].insert(sets[s].end(), fixedVecs_.begin() + c.fixed[s], fixedVecs_.begin() + c.fixed[s + 1]);
  }
}

bool ConeValidity::evaluate(const Condition& c, const std::array<Vectors, 3>& sets, Cone* cones) const
{
  switch (c.kind)
  {
    case 1:
      return prop1Holds(sets[0], opt_.maxAperture);
    case 2:
      return prop2Holds(sets[0], sets[1], opt_.prop2);
    default:
    {
      SetCone k[3];
      const bool ok = prop3WithCones(sets, opt_.prop3, k);
      if (cones)
        for (int s = 0; s < 3; ++s)
          cones[s] = { k[s].axis, k[s].cosine };
      return ok;
    }
  }
}

bool ConeValidity::fullCheck(const ControlPoints& X, std::vector<char>& holds,
  std::vector<Eigen::Vector3d>& T, std::vector<Cone>& cones) const
{
  unitVectors(X, T);
  holds.assign(conds_.size(), 0);
  cones.resize(3 * conds_.size());
  bool all = true;
  std::array<Vectors, 3> sets;
  for (size_t c = 0; c < conds_.size(); ++c)
  {
    gatherSets(conds_[c], T, sets);
    holds[c] = evaluate(conds_[c], sets, &cones[3 * c]);
    all = all && (holds[c] || !conds_[c].enforced);
  }
  return all;
}

bool ConeValidity::trySetReference(const ControlPoints& X)
{
  finalize();
  std::vector<char> holds;
  std::vector<Eigen::Vector3d> T;
  std::vector<Cone> cones;
  if (!fullCheck(X, holds, T, cones))
    return false;
  X_ = X;
  T_.swap(T);
  cones_.swap(cones);
  return true;
}

bool ConeValidity::accepts(const ControlPoints& X)
{
  finalize();
  std::vector<char> holds;
  std::vector<Eigen::Vector3d> T;
  std::vector<Cone> cones;
  return fullCheck(X, holds, T, cones);
}

int ConeValidity::relaxViolated(const ControlPoints& X)
{
  finalize();
  std::vector<char> holds;
  fullCheck(X, holds, T_, cones_);
  X_ = X;
  int relaxed = 0;
  for (size_t c = 0; c < conds_.size(); ++c)
    if (!holds[c] && conds_[c].enforced)
    {
      conds_[c].enforced = false;
      ++relaxed;
    }
  return relaxed;
}

std::vector<char> ConeValidity::holdsAt(const ControlPoints& X)
{
  finalize();
  std::vector<char> holds;
  std::vector<Eigen::Vector3d> T;
  std::vector<Cone> cones;
  fullCheck(X, holds, T, cones);
  return holds;
}

std::vector<char> ConeValidity::pointsOfViolations(const ControlPoints& X)
{
  const std::vector<char> holds = holdsAt(X);
  std::vector<char> points(static_cast<size_t>(X.rows()), 0);
  for (size_t ci = 0; ci < conds_.size(); ++ci)
    if (conds_[ci].enforced && !holds[ci])
      for (int q = conds_[ci].edge[0]; q < conds_[ci].edge[3]; ++q)
        points[edgeFrom_[edgeIds_[q]]] = points[edgeTo_[edgeIds_[q]]] = 1;
  return points;
}

int ConeValidity::countViolations(const ControlPoints& X)
{
  const auto h = holdsAt(X);
  return static_cast<int>(std::count(h.begin(), h.end(), 0));
}

bool ConeValidity::evaluateMove(int ci, const std::vector<std::pair<int, Eigen::Vector3d>>& changed)
{
  const Condition& c = conds_[ci];
  std::array<Vectors, 3> sets;
  std::array<std::vector<int>, 3> moved; // positions of the changed vectors in each set
  for (int s = 0; s < 3; ++s)
  {
    for (int q = c.edge[s]; q < c.edge[s + 1]; ++q)
    {
      const int e = edgeIds_[q];
      if (changedSlot_[e] >= 0)
      {
        moved[s].push_back(static_cast<int>(sets[s].size()));
        sets[s].push_back(changed[changedSlot_[e]].second);
      }
      else
        sets[s].push_back(T_[e]);
    }
    sets[s].insert(sets[s].end(), fixedVecs_.begin() + c.fixed[s], fixedVecs_.begin() + c.fixed[s + 1]);
  }
  if (c.kind != 3)
    return evaluate(c, sets, nullptr);
  for (int s = 0; s < 3; ++s)
    for (int m : moved[s])
      if (sets[s][m].squaredNorm() == 0)
        return false;
  if (opt_.prop3 == Prop3Test::Fast)
  {
    // The reference cones, widened to take in the moved vectors, still enclose every set.
    SetCone k[3];
    for (int s = 0; s < 3; ++s)
    {
      k[s] = { cones_[3 * ci + s].axis, cones_[3 * ci + s].cosine };
      for (int m : moved[s])
        k[s].cosine = std::min(k[s].cosine, k[s].axis.dot(sets[s][m]));
    }
    if (coneBound(k) > kBoundMargin)
      return true;
    // Only triples with a moved vector t can fail; bound them with t exact:
    // t·(β×γ) − ρ_B|γ×t| − ρ_C|t×β| − ρ_Bρ_C (the expansion above with ρ_A = 0).
    double rho[3];
    for (int s = 0; s < 3; ++s)
      rho[s] = k[s].cosine > 0 ? std::sqrt(std::max(0.0, 2 - 2 * k[s].cosine)) : 4.0;
    bool all = true;
    for (int s = 0; s < 3 && all; ++s)
    {
      const int s1 = (s + 1) % 3, s2 = (s + 2) % 3;
      const Eigen::Vector3d &b = k[s1].axis, &c = k[s2].axis;
      for (int m : moved[s])
      {
        const Eigen::Vector3d& t = sets[s][m];
        if (t.dot(b.cross(c)) - rho[s1] * c.cross(t).norm() - rho[s2] * t.cross(b).norm() -
            rho[s1] * rho[s2] <= kBoundMargin)
        {
          all = false;
          break;
        }
      }
    }
    if (all)
      return true;
  }
  // The reference satisfies the condition, so only triples with a moved vector can fail; each
  // moved vector is tested against the other two sets (their extreme rays in the Fast form).
  std::array<Vectors, 3> others = sets;
  if (opt_.prop3 == Prop3Test::Fast)
    for (int s = 0; s < 3; ++s)
    {
      std::vector<int> rays;
      if (!extremeRays(sets[s], rays))
        return false;
      others[s] = select(sets[s], rays);
    }
  for (int s = 0; s < 3; ++s)
    if (!moved[s].empty() &&
      !triplesPositive(select(sets[s], moved[s]), others[(s + 1) % 3], others[(s + 2) % 3]))
      return false;
  return true;
}

bool ConeValidity::acceptsMove(int i, const Eigen::Vector3d& p)
{
  finalize();
  if (X_.rows() != numPoints_)
    throw std::logic_error("ConeValidity: acceptsMove before a reference was set");
  std::vector<std::pair<int, Eigen::Vector3d>> changed;
  for (int q = pointEdgeStart_[i]; q < pointEdgeStart_[i + 1]; ++q)
  {
    const int e = pointEdges_[q];
    const Eigen::Vector3d a = edgeFrom_[e] == i ? p : Eigen::Vector3d(X_.row(edgeFrom_[e]));
    const Eigen::Vector3d b = edgeTo_[e] == i ? p : Eigen::Vector3d(X_.row(edgeTo_[e]));
    const Eigen::Vector3d d = b - a;
    const double n = d.norm();
    changedSlot_[e] = static_cast<int>(changed.size());
    changed.emplace_back(e, (n > 0 && std::isfinite(n)) ? Eigen::Vector3d(d / n) : Eigen::Vector3d::Zero());
  }
  ++stampValue_;
  bool ok = true;
  for (size_t q = 0; q < changed.size() && ok; ++q)
  {
    const int e = changed[q].first;
    for (int r = edgeCondStart_[e]; r < edgeCondStart_[e + 1] && ok; ++r)
    {
      const int c = edgeConds_[r];
      if (stamp_[c] == stampValue_)
        continue;
      stamp_[c] = stampValue_;
      ok = !conds_[c].enforced || evaluateMove(c, changed);
    }
  }
  for (const auto& ch : changed)
    changedSlot_[ch.first] = -1;
  return ok;
}

} // namespace pillow
