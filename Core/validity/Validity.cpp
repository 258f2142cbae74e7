#include "validity/Validity.h"

#include "validity/CertifiedJacobian.h"
#include "validity/MinimumCone.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace pillow
{

namespace
{

// Rounding allowance of the tests whose exact boundary value is 0 (a regular grid's T^u·V).
constexpr double kDotTol = 1e-12;
// The circular-cone bound must clear this to count as a proof.
constexpr double kBoundMargin = 1e-12;

bool hasZero(const Vectors& v)
{
  for (const auto& x : v)
    if (x.squaredNorm() == 0)
      return true;
  return false;
}

struct SetCone
{
  Eigen::Vector3d axis;
  double cosine;
};

// An enclosing cone of a set: the normalized sum as axis (the paper's T^u of eq. 19/23), the
// smallest dot product as cosine.
SetCone sumCone(const Vectors& v)
{
  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  for (const auto& x : v)
    s += x;
  SetCone c{ Eigen::Vector3d::UnitX(), -1.0 };
  if (s.norm() == 0)
    return c;
  c.axis = s.normalized();
  c.cosine = 1;
  for (const auto& x : v)
    c.cosine = std::min(c.cosine, c.axis.dot(x));
  return c;
}

// Lower bound of a·(b×c) over all unit a, b, c within the three cones: with a = α + δa,
// |δa| <= ρ_A = sqrt(2 - 2 cos θ_A) and |x·(y×z)| <= |x||y||z|, expanding the trilinear form
// gives det(α,β,γ) - ρ_A|β×γ| - ρ_B|γ×α| - ρ_C|α×β| - ρ_Aρ_B - ρ_Aρ_C - ρ_Bρ_C - ρ_Aρ_Bρ_C.
double coneBound(const SetCone* k)
{
  double rho[3];
  for (int s = 0; s < 3; ++s)
  {
    if (k[s].cosine <= 0)
      return -1;
    rho[s] = std::sqrt(std::max(0.0, 2 - 2 * k[s].cosine));
  }
  const Eigen::Vector3d &a = k[0].axis, &b = k[1].axis, &c = k[2].axis;
  return a.dot(b.cross(c)) - rho[0] * b.cross(c).norm() - rho[1] * c.cross(a).norm() -
    rho[2] * a.cross(b).norm() - rho[0] * rho[1] - rho[0] * rho[2] - rho[1] * rho[2] -
    rho[0] * rho[1] * rho[2];
}

// Every t in `vs` (vectors of set s) against all pairs of `others[0] x others[1]` (sets s+1,
// s+2 cyclically): t·(b×c) > 0 is the triple product with t in its own slot.
bool triplesPositive(const Vectors& vs, const Vectors& b, const Vectors& c)
{
  std::vector<Eigen::Vector3d> cr;
  cr.reserve(b.size() * c.size());
  for (const auto& y : b)
    for (const auto& z : c)
      cr.push_back(y.cross(z));
  for (const auto& t : vs)
    for (const auto& x : cr)
      if (t.dot(x) <= 0)
        return false;
  return true;
}

Vectors select(const Vectors& v, const std::vector<int>& idx)
{
  Vectors out;
  out.reserve(idx.size());
  for (int i : idx)
    out.push_back(v[i]);
  return out;
}

} // namespace

bool prop1Holds(const Vectors& T, double maxAperture)
{
  if (T.empty() || hasZero(T))
    return T.empty();
  const CircularCone c = minimumEnclosingCone(T);
  return c.cosHalfAngle > 0 && c.aperture() < maxAperture;
}

bool prop2Holds(const Vectors& Tu, const Vectors& Tv, Prop2Test test)
{
  if (Tu.empty() || Tv.empty() || hasZero(Tu) || hasZero(Tv))
    return false;
  const Eigen::Vector3d U = minimumEnclosingCone(Tu).axis, V = minimumEnclosingCone(Tv).axis;
  if (test == Prop2Test::Paper)
  {
    for (const auto& t : Tu)
      if (!(t.dot(U) > t.dot(V) && t.dot(V) >= -kDotTol))
        return false;
    for (const auto& t : Tv)
      if (!(t.dot(V) > t.dot(U) && t.dot(U) >= -kDotTol))
        return false;
    return true;
  }
  const Eigen::Vector3d N = U.cross(V);
  for (const auto& a : Tu)
  {
    const Eigen::Vector3d w = a.cross(N); // (a×b)·N = b·(N×a) = -b·(a×N)
    for (const auto& b : Tv)
      if (-b.dot(w) <= 0)
        return false;
  }
  return true;
}

double minTripleProduct(const std::array<Vectors, 3>& T)
{
  double m = std::numeric_limits<double>::infinity();
  for (const auto& b : T[1])
    for (const auto& c : T[2])
    {
      const Eigen::Vector3d x = b.cross(c);
      for (const auto& a : T[0])
        m = std::min(m, a.dot(x));
    }
  return m;
}

namespace
{

bool prop3WithCones(const std::array<Vectors, 3>& T, Prop3Test test, SetCone* cones)
{
  for (const auto& s : T)
    if (s.empty() || hasZero(s))
      return false;
  SetCone local[3];
  SetCone* k = cones ? cones : local;
  for (int s = 0; s < 3; ++s)
    k[s] = sumCone(T[s]);
  if (test == Prop3Test::Exhaustive)
    return minTripleProduct(T) > 0;
  if (coneBound(k) > kBoundMargin)
    return true;
  // a·(b×c) is linear in each argument, so positivity on the extreme rays of the three cones
  // implies it on all their positive combinations: the same decision as all triples.
  std::array<std::vector<int>, 3> rays;
  for (int s = 0; s < 3; ++s)
    if (!extremeRays(T[s], rays[s]))
      return false;
  return triplesPositive(select(T[0], rays[0]), select(T[1], rays[1]), select(T[2], rays[2]));
}

} // namespace

bool prop3Holds(const std::array<Vectors, 3>& T, Prop3Test test)
{
  return prop3WithCones(T, test, nullptr);
}

int ValidityConstraint::firstAcceptedWeight(int i, const Eigen::Vector3d& from,
  const Eigen::Vector3d& d, const std::vector<double>& weights)
{
  for (size_t k = 0; k < weights.size(); ++k)
    if (acceptsMove(i, from + weights[k] * d))
      return static_cast<int>(k);
  return -1;
}

std::vector<int> ValidityConstraint::firstAcceptedWeights(const std::vector<int>& points, const ControlPoints& X,
  const ControlPoints& D, const std::vector<double>& weights)
{
  std::vector<int> accepted;
  for (int i : points)
    accepted.push_back(firstAcceptedWeight(i, X.row(i).transpose(), D.row(i).transpose(), weights));
  return accepted;
}

std::vector<char> ValidityConstraint::pointsOfViolations(const ControlPoints& X)
{
  return std::vector<char>(static_cast<size_t>(X.rows()), accepts(X) ? 0 : 1);
}

// ----------------------------------------------------------------------------------------
// ConeValidity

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

// ----------------------------------------------------------------------------------------
// CertifiedValidity

namespace
{
// Per element e and local function j of one direction (index e (p+1) + j): the largest |entry|
// and |difference of consecutive entries| of column j of the element's extraction operator.
void extractionWeightMaxima(const KnotExtraction& ops, std::vector<double>& value,
  std::vector<double>& slope)
{
  for (const Eigen::MatrixXd& C : ops.C)
    for (Eigen::Index j = 0; j < C.cols(); ++j)
    {
      value.push_back(C.col(j).cwiseAbs().maxCoeff());
      const Eigen::Index m = C.rows() - 1;
      slope.push_back(m > 0 ? (C.col(j).tail(m) - C.col(j).head(m)).cwiseAbs().maxCoeff() : 0.0);
    }
}
} // namespace

CertifiedValidity::CertifiedValidity(const std::vector<BSplineSolid>& solids,
  const std::vector<ControlGrid>& grids, int numPoints, int maxDepth, int threads)
  : solids_(solids)
  , trial_(solids)
  , grids_(grids)
  , pool_(std::make_unique<WorkerPool>(threads))
  , scratch_(pool_->size())
  , pointRefs_(numPoints)
  , maxDepth_(maxDepth)
{
  if (solids.size() != grids.size())
    throw std::invalid_argument("CertifiedValidity: one grid per solid needed");
  for (size_t s = 0; s < solids_.size(); ++s)
  {
    ops_.push_back(bezierExtractionOperators(solids_[s]));
    for (Scratch& w : scratch_)
      w.kernels.emplace_back(solids_[s].degrees());
    elementStart_.push_back(static_cast<int>(elements_.size()));
    for (int c = 0; c < ops_[s][2].numElements(); ++c)
      for (int b = 0; b < ops_[s][1].numElements(); ++b)
        for (int a = 0; a < ops_[s][0].numElements(); ++a)
          elements_.push_back({ static_cast<int>(s), { a, b, c } });
    const auto n = solids_[s].sizes();
    if (grids_[s].numPoints() != n[0] * n[1] * n[2])
      throw std::invalid_argument("CertifiedValidity: grid and solid sizes differ");
    for (int l = 0; l < grids_[s].numPoints(); ++l)
    {
      const int i = l % n[0], j = (l / n[0]) % n[1], k = l / (n[0] * n[1]);
      const int row = grids_[s].point(i, j, k);
      if (row < 0 || row >= numPoints)
        throw std::invalid_argument("CertifiedValidity: grid outside the control-point array");
      pointRefs_[row].emplace_back(static_cast<int>(s), l);
    }
  }
  elementStart_.push_back(static_cast<int>(elements_.size()));
  enforced_.assign(elements_.size(), 1);
  positive_.assign(elements_.size(), 0);
  for (const JacobianKernel& k : scratch_[0].kernels)
    stride_ = std::max(stride_, k.numCoefs());
  det_.assign(elements_.size() * stride_, 0.0);
  fresh_.assign(elements_.size(), 0);
  cross_.assign(elements_.size(), {});
  minDet_.assign(elements_.size(), 0.0);
  bounds_.assign(elements_.size(), Eigen::Vector3d::Zero());
  for (const SolidExtraction& ops : ops_)
  {
    weightMax_.emplace_back();
    weightDiffMax_.emplace_back();
    for (int d = 0; d < 3; ++d)
      extractionWeightMaxima(ops[d], weightMax_.back()[d], weightDiffMax_.back()[d]);
  }
}

int CertifiedValidity::numConditions() const { return static_cast<int>(elements_.size()); }

void CertifiedValidity::load(const ControlPoints& X, std::vector<BSplineSolid>& solids) const
{
  if (X.rows() != static_cast<Eigen::Index>(pointRefs_.size()))
    throw std::invalid_argument("CertifiedValidity: control-point array of the wrong size");
  for (size_t r = 0; r < pointRefs_.size(); ++r)
    for (const auto& [s, l] : pointRefs_[r])
      solids[s].coefs.row(l) = X.row(r);
}

void CertifiedValidity::elementDeterminant(int worker, const BSplineSolid& h, int id, double* out)
{
  const Element& e = elements_[id];
  const BezierElement el = extractElement(h, ops_[e.solid], e.index);
  scratch_[worker].kernels[e.solid].determinant(el.coefs, el.hi - el.lo, out);
}

bool CertifiedValidity::pointInElement(int i, int id, std::array<int, 3>& j) const
{
  const Element& e = elements_[id];
  const auto p = solids_[e.solid].degrees();
  const auto n = solids_[e.solid].sizes();
  for (const auto& [s, l] : pointRefs_[i])
  {
    if (s != e.solid)
      continue;
    const int ijk[3] = { l % n[0], (l / n[0]) % n[1], l / (n[0] * n[1]) };
    bool inside = true;
    for (int dir = 0; dir < 3 && inside; ++dir)
    {
      j[dir] = ijk[dir] - (ops_[s][dir].span[e.index[dir]] - p[dir]);
      inside = j[dir] >= 0 && j[dir] <= p[dir];
    }
    return inside; // a point is at most once in a solid
  }
  return false;
}

Eigen::Vector3d CertifiedValidity::elementWidth(int id) const
{
  const Element& e = elements_[id];
  Eigen::Vector3d width;
  for (int dir = 0; dir < 3; ++dir)
  {
    const std::vector<double>& knots = solids_[e.solid].basis[dir].knots;
    const int span = ops_[e.solid][dir].span[e.index[dir]];
    width[dir] = knots[span + 1] - knots[span];
  }
  return width;
}

// With point i moved by τ d, H_u of element id changes by τ a d (a: the Bernstein coefficients
// of the u-derivative of point i's basis function), likewise H_v, H_w; the terms with d twice
// vanish, so det J changes by τ [a d·(H_v×H_w) + b d·(H_w×H_u) + c d·(H_u×H_v)], and by the
// convex-combination bound each coefficient by at most τ |d| (|a| n_v n_w + |b| n_w n_u +
// |c| n_u n_v). Below the returned τ every coefficient stays positive: the element is certified
// at depth 0 without its determinant. 0 when the reference's own coefficients are not all
// clear of rounding (1e-9 n_u n_v n_w, far above the determinant's rounding error).
double CertifiedValidity::safeWeight(int i, int id, const Eigen::Vector3d& d) const
{
  const Element& e = elements_[id];
  const auto p = solids_[e.solid].degrees();
  const Eigen::Vector3d& nb = bounds_[id];
  const double room = minDet_[id] - 1e-9 * nb.prod();
  if (!(room > 0))
    return 0;
  double growth = 0;
  std::array<int, 3> j;
  if (pointInElement(i, id, j))
  {
    const Eigen::Vector3d width = elementWidth(id);
    double value[3], slope[3];
    for (int dir = 0; dir < 3; ++dir)
    {
      const int k = e.index[dir] * (p[dir] + 1) + j[dir];
      value[dir] = weightMax_[e.solid][dir][k];
      slope[dir] = p[dir] / width[dir] * weightDiffMax_[e.solid][dir][k];
    }
    growth = slope[0] * value[1] * value[2] * nb[1] * nb[2] + value[0] * slope[1] * value[2] * nb[2] * nb[0] +
      value[0] * value[1] * slope[2] * nb[0] * nb[1];
  }
  const double rate = growth * d.norm();
  return rate > 0 ? room / rate : std::numeric_limits<double>::infinity();
}

const JacobianKernel& CertifiedValidity::kernelOf(int id) const
{
  return scratch_[0].kernels[elements_[id].solid];
}

bool CertifiedValidity::certified(int worker, int id, const double* det)
{
  Scratch& w = scratch_[worker];
  const JacobianKernel& kernel = w.kernels[elements_[id].solid];
  w.detJ.degree = kernel.degree();
  w.detJ.coefs = Eigen::Map<const Eigen::VectorXd>(det, kernel.numCoefs());
  return certifyJacobian(w.detJ, maxDepth_, true).sign == JacobianSign::Positive;
}

// Appends the ids of the elements whose shape depends on point `row` and are not yet marked.
void CertifiedValidity::elementsOfPoint(int row, std::vector<char>& mark, std::vector<int>& out) const
{
  for (const auto& [s, l] : pointRefs_[row])
  {
    const auto n = solids_[s].sizes();
    const auto range = elementsOfControlPoint(ops_[s], { l % n[0], (l / n[0]) % n[1], l / (n[0] * n[1]) });
    const int n0 = ops_[s][0].numElements(), n1 = ops_[s][1].numElements();
    for (int c = range[2][0]; c <= range[2][1]; ++c)
      for (int b = range[1][0]; b <= range[1][1]; ++b)
        for (int a = range[0][0]; a <= range[0][1]; ++a)
        {
          const int id = elementStart_[s] + a + n0 * (b + n1 * c);
          if (!mark[id])
          {
            mark[id] = 1;
            out.push_back(id);
          }
        }
  }
}

std::vector<int> CertifiedValidity::elementsMovedBy(const ControlPoints& X) const
{
  std::vector<int> ids;
  if (!loaded_)
  {
    ids.resize(elements_.size());
    for (size_t id = 0; id < ids.size(); ++id)
      ids[id] = static_cast<int>(id);
    return ids;
  }
  std::vector<char> mark(elements_.size(), 0);
  for (Eigen::Index i = 0; i < X.rows(); ++i)
    if (X.row(i) != reference_.row(i))
      elementsOfPoint(static_cast<int>(i), mark, ids);
  std::sort(ids.begin(), ids.end());
  return ids;
}

// Entry q of c (element id at the configuration in trial_). det J at X differs from the
// reference's by det(ΔH_u, H_v+ΔH_v, H_w+ΔH_w) + det(H_u, ΔH_v, H_w+ΔH_w) + det(H_u, H_v, ΔH_w),
// whose coefficients the products of the derivative bounds bound: when the reference's minimum
// coefficient exceeds that (by far more than rounding) every coefficient at X is positive and
// the element is certified without its determinant, which is then left for later.
void CertifiedValidity::certifyChanged(int worker, int id, Check& c, int q)
{
  const Element& e = elements_[id];
  const BezierElement el = extractElement(trial_[e.solid], ops_[e.solid], e.index);
  c.bounds[q] = derivativeBounds(el);
  if (loaded_ && minDet_[id] > 0)
  {
    BezierElement change = el;
    change.coefs -= extractElement(solids_[e.solid], ops_[e.solid], e.index).coefs;
    const Eigen::Vector3d n = bounds_[id], dn = derivativeBounds(change);
    const double low = minDet_[id] - (dn[0] * (n[1] + dn[1]) * (n[2] + dn[2]) +
      n[0] * dn[1] * (n[2] + dn[2]) + n[0] * n[1] * dn[2]);
    if (low > 1e-9 * c.bounds[q].prod())
    {
      c.positive[q] = 1;
      c.minDet[q] = low;
      return;
    }
  }
  double* det = c.det.data() + static_cast<size_t>(q) * stride_;
  scratch_[worker].kernels[e.solid].determinant(el.coefs, el.hi - el.lo, det);
  c.positive[q] = certified(worker, id, det);
  c.minDet[q] = *std::min_element(det, det + kernelOf(id).numCoefs());
  c.fresh[q] = 1;
}

// Certifies the elements that differ between X and the reference; with stopAtFailure it ends
// at the first enforced element that fails (the check is then invalid and incomplete).
CertifiedValidity::Check CertifiedValidity::check(const ControlPoints& X, bool stopAtFailure)
{
  Check c;
  c.elements = elementsMovedBy(X);
  load(X, trial_);
  const int n = static_cast<int>(c.elements.size());
  c.positive.assign(n, 0);
  c.fresh.assign(n, 0);
  c.minDet.assign(n, 0.0);
  c.det.resize(static_cast<size_t>(n) * stride_);
  c.bounds.resize(n);
  std::atomic<bool> failed{ false };
  pool_->run(n, [&](int worker, int q) {
    if (stopAtFailure && failed.load(std::memory_order_relaxed))
      return;
    certifyChanged(worker, c.elements[q], c, q);
    if (!c.positive[q] && enforced_[c.elements[q]])
      failed = true;
  });
  c.valid = !failed;
  c.X = X;
  return c;
}

// Computes the stale det J coefficients of the reference among ids.
void CertifiedValidity::refreshDeterminants(const std::vector<int>& ids)
{
  std::vector<int> stale;
  for (int id : ids)
    if (!fresh_[id])
      stale.push_back(id);
  pool_->run(static_cast<int>(stale.size()), [&](int worker, int q) {
    const int id = stale[q];
    double* det = det_.data() + static_cast<size_t>(id) * stride_;
    elementDeterminant(worker, solids_[elements_[id].solid], id, det);
    minDet_[id] = *std::min_element(det, det + kernelOf(id).numCoefs());
    fresh_[id] = 1;
  });
}

void CertifiedValidity::commit(Check& c)
{
  for (size_t q = 0; q < c.positive.size(); ++q)
  {
    const int id = c.elements[q];
    positive_[id] = c.positive[q];
    fresh_[id] = c.fresh[q];
    if (c.fresh[q])
      std::copy_n(c.det.begin() + q * stride_, stride_, det_.begin() + static_cast<size_t>(id) * stride_);
    minDet_[id] = c.minDet[q];
    bounds_[id] = c.bounds[q];
    std::vector<double>().swap(cross_[id]);
  }
  reference_ = std::move(c.X);
  load(reference_, solids_);
  loaded_ = true;
  pending_ = Check();
}

std::vector<char> CertifiedValidity::holdsAt(const ControlPoints& X)
{
  const Check c = check(X, false);
  std::vector<char> holds = positive_;
  for (size_t q = 0; q < c.elements.size(); ++q)
    holds[c.elements[q]] = c.positive[q];
  return holds;
}

bool CertifiedValidity::accepts(const ControlPoints& X)
{
  Check c = check(X, true);
  const bool ok = c.valid;
  if (ok)
    pending_ = std::move(c);
  return ok;
}

bool CertifiedValidity::trySetReference(const ControlPoints& X)
{
  if (pending_.valid && pending_.X.rows() == X.rows() && pending_.X == X)
  {
    commit(pending_);
    return true;
  }
  Check c = check(X, true);
  if (!c.valid)
    return false;
  commit(c);
  return true;
}

int CertifiedValidity::relaxViolated(const ControlPoints& X)
{
  Check c = check(X, false);
  int relaxed = 0;
  for (size_t q = 0; q < c.elements.size(); ++q)
    if (enforced_[c.elements[q]] && !c.positive[q])
    {
      enforced_[c.elements[q]] = 0;
      ++relaxed;
    }
  commit(c);
  return relaxed;
}

std::vector<char> CertifiedValidity::pointsOfViolations(const ControlPoints& X)
{
  Check c = check(X, false);
  std::vector<char> points(static_cast<size_t>(X.rows()), 0);
  if (c.valid)
  {
    pending_ = std::move(c); // as accepts(X) leaves it
    return points;
  }
  for (size_t q = 0; q < c.elements.size(); ++q)
  {
    if (c.positive[q] || !enforced_[c.elements[q]])
      continue;
    const Element& e = elements_[c.elements[q]];
    const auto p = solids_[e.solid].degrees();
    int first[3];
    for (int d = 0; d < 3; ++d)
      first[d] = ops_[e.solid][d].span[e.index[d]] - p[d];
    for (int k = 0; k <= p[2]; ++k)
      for (int j = 0; j <= p[1]; ++j)
        for (int i = 0; i <= p[0]; ++i)
          points[grids_[e.solid].point(first[0] + i, first[1] + j, first[2] + k)] = 1;
  }
  return points;
}

int CertifiedValidity::countViolations(const ControlPoints& X)
{
  const auto h = holdsAt(X);
  return static_cast<int>(std::count(h.begin(), h.end(), 0));
}

// det J coefficients into out (stride_ per element of ids) with point i of the reference moved
// to p; with certify, whether all are certified positive (stopping at the first that is not).
bool CertifiedValidity::moveDeterminants(int i, const Eigen::Vector3d& p, const std::vector<int>& ids,
  bool certify, double* out)
{
  if (!loaded_)
    throw std::logic_error("CertifiedValidity: a move before a reference was set");
  for (const auto& [s, l] : pointRefs_[i])
    solids_[s].coefs.row(l) = p.transpose();
  std::atomic<bool> failed{ false };
  pool_->run(static_cast<int>(ids.size()), [&](int worker, int q) {
    if (certify && failed.load(std::memory_order_relaxed))
      return;
    double* det = out + static_cast<size_t>(q) * stride_;
    elementDeterminant(worker, solids_[elements_[ids[q]].solid], ids[q], det);
    if (certify && !certified(worker, ids[q], det))
      failed = true;
  });
  for (const auto& [s, l] : pointRefs_[i])
    solids_[s].coefs.row(l) = reference_.row(i);
  return !failed;
}

// The same as moveDeterminants(i, reference + d, ..) for element id, from the reference's
// coefficients (fresh) and the exact change of a one-point move (JacobianKernel::pointChange),
// with the cross products of the element's reference derivatives, kept until the element
// changes: made here if missing (where no other worker may need them: else crossReady first).
void CertifiedValidity::pointMoveDeterminant(int worker, int i, const Eigen::Vector3d& d, int id, double* out)
{
  const Element& e = elements_[id];
  JacobianKernel& kernel = scratch_[worker].kernels[e.solid];
  if (cross_[id].empty())
    crossProductsOf(worker, id);
  std::array<int, 3> j{};
  pointInElement(i, id, j); // id is an element around point i
  std::array<const double*, 3> w{};
  for (int dir = 0; dir < 3; ++dir)
    w[dir] = ops_[e.solid][dir].C[e.index[dir]].col(j[dir]).data();
  kernel.pointChange(cross_[id].data(), w, d, elementWidth(id), out);
  const double* ref = det_.data() + static_cast<size_t>(id) * stride_;
  for (int r = 0; r < kernel.numCoefs(); ++r)
    out[r] += ref[r];
}

void CertifiedValidity::crossProductsOf(int worker, int id)
{
  const Element& e = elements_[id];
  JacobianKernel& kernel = scratch_[worker].kernels[e.solid];
  const BezierElement el = extractElement(solids_[e.solid], ops_[e.solid], e.index);
  cross_[id].resize(kernel.crossSize());
  kernel.crossProducts(el.coefs, elementWidth(id), cross_[id].data());
}

// Makes the cross products of the elements ids (distinct) ready for pointMoveDeterminant.
void CertifiedValidity::crossReady(const std::vector<int>& ids)
{
  std::vector<int> missing;
  for (int id : ids)
    if (cross_[id].empty())
      missing.push_back(id);
  pool_->run(static_cast<int>(missing.size()), [&](int worker, int q) { crossProductsOf(worker, missing[q]); });
}

CertifiedValidity::PointMoveModel CertifiedValidity::pointMoveModel(int i, double step)
{
  std::vector<char> mark(elements_.size(), 0);
  std::vector<int> ids;
  elementsOfPoint(i, mark, ids);
  const size_t n = ids.size() * stride_;
  std::vector<double> base(n), moved(n);
  const Eigen::Vector3d p = reference_.row(i).transpose();
  moveDeterminants(i, p, ids, false, base.data());
  std::vector<size_t> used; // the slots of real coefficients (an element may have fewer than stride_)
  for (size_t q = 0; q < ids.size(); ++q)
    for (int k = 0; k < kernelOf(ids[q]).numCoefs(); ++k)
      used.push_back(q * stride_ + k);
  PointMoveModel model;
  model.value.resize(used.size());
  model.gradient.resize(used.size(), 3);
  for (size_t k = 0; k < used.size(); ++k)
    model.value(k) = base[used[k]];
  for (int d = 0; d < 3; ++d)
  {
    moveDeterminants(i, p + step * Eigen::Vector3d::Unit(d), ids, false, moved.data());
    for (size_t k = 0; k < used.size(); ++k)
      model.gradient(k, d) = (moved[used[k]] - base[used[k]]) / step;
  }
  return model;
}

std::vector<int> CertifiedValidity::enforcedElementsOfPoint(int row) const
{
  std::vector<char> mark(elements_.size(), 0);
  std::vector<int> ids;
  elementsOfPoint(row, mark, ids);
  ids.erase(std::remove_if(ids.begin(), ids.end(), [&](int id) { return !enforced_[id]; }), ids.end());
  return ids;
}

bool CertifiedValidity::acceptsMove(int i, const Eigen::Vector3d& p)
{
  const std::vector<int> ids = enforcedElementsOfPoint(i);
  lineDet_.resize(ids.size() * stride_);
  return moveDeterminants(i, p, ids, true, lineDet_.data());
}

// The enforced elements around point i that its move by the largest of the weights times d
// may break (the others are certified by their safe weight), each with its safe weight.
void CertifiedValidity::lineSearchOf(int i, const Eigen::Vector3d& d, const std::vector<double>& weights,
  LineSearch& line) const
{
  line.point = i;
  line.d = d;
  line.ids.clear();
  line.safe.clear();
  const double largest = *std::max_element(weights.begin(), weights.end());
  for (int id : enforcedElementsOfPoint(i))
  {
    const double s = safeWeight(i, id, d);
    if (!(largest < s))
    {
      line.ids.push_back(id);
      line.safe.push_back(s);
    }
  }
}

// det J is affine in the weight of a one-point move, so the element's coefficients at weight w
// are (1 - w) c_reference + w c_full, c_full those of the full move (line.full).
bool CertifiedValidity::certifiedOnLine(int worker, LineSearch& line, int q, double w)
{
  if (w < line.safe[q])
    return true;
  double* full = line.full + static_cast<size_t>(q) * stride_;
  if (!line.ready[q])
  {
    pointMoveDeterminant(worker, line.point, line.d, line.ids[q], full);
    line.ready[q] = 1;
  }
  const double* ref = det_.data() + static_cast<size_t>(line.ids[q]) * stride_;
  std::vector<double>& det = scratch_[worker].line;
  det.resize(stride_);
  for (int r = 0; r < stride_; ++r)
    det[r] = (1 - w) * ref[r] + w * full[r];
  return certified(worker, line.ids[q], det.data());
}

int CertifiedValidity::firstAcceptedWeight(int i, const Eigen::Vector3d& from,
  const Eigen::Vector3d& d, const std::vector<double>& weights)
{
  if (!loaded_ || from.transpose() != reference_.row(i) || weights.empty())
    return ValidityConstraint::firstAcceptedWeight(i, from, d, weights);
  LineSearch& line = line_;
  lineSearchOf(i, d, weights, line);
  refreshDeterminants(line.ids);
  return firstCertifiedWeight(0, line, weights, lineDet_);
}

// One line on one worker: the weights in order until every element certifies one. The element
// that rejected the previous weight goes first (it mostly rejects the next one too); which
// element rejects steers only the order, so the answer is that of any order and any worker.
int CertifiedValidity::firstCertifiedWeight(int worker, LineSearch& line, const std::vector<double>& weights,
  std::vector<double>& fullBuffer)
{
  const int n = static_cast<int>(line.ids.size());
  fullBuffer.resize(static_cast<size_t>(n) * stride_);
  line.full = fullBuffer.data();
  line.ready.assign(n, 0);
  int first = 0;
  for (size_t k = 0; k < weights.size(); ++k)
  {
    bool all = n == 0 || certifiedOnLine(worker, line, first, weights[k]);
    for (int q = 0; q < n && all; ++q)
      if (q != first && !certifiedOnLine(worker, line, q, weights[k]))
      {
        all = false;
        first = q;
      }
    if (all)
      return static_cast<int>(k);
  }
  return -1;
}

// The points side by side, each searched whole by one worker: first the determinants and cross
// products of every element any of them needs (each element once), then the lines, which only
// read those and write their own scratch. The safe weights are taken again once the
// determinants are fresh (their exact minima certify more elements than the bounds they
// replace, as the elements refreshed for earlier points do one by one).
std::vector<int> CertifiedValidity::firstAcceptedWeights(const std::vector<int>& points, const ControlPoints& X,
  const ControlPoints& D, const std::vector<double>& weights)
{
  bool atReference = loaded_ && !weights.empty();
  for (size_t q = 0; q < points.size() && atReference; ++q)
    atReference = X.row(points[q]) == reference_.row(points[q]);
  if (!atReference)
    return ValidityConstraint::firstAcceptedWeights(points, X, D, weights);
  std::vector<LineSearch> lines;
  auto searchLines = [&] {
    lines.clear();
    std::vector<char> mark(elements_.size(), 0);
    std::vector<int> needed;
    for (int i : points)
    {
      lines.emplace_back();
      lineSearchOf(i, D.row(i).transpose(), weights, lines.back());
      for (int id : lines.back().ids)
        if (!mark[id])
        {
          mark[id] = 1;
          needed.push_back(id);
        }
    }
    return needed;
  };
  refreshDeterminants(searchLines());
  crossReady(searchLines());
  std::vector<int> accepted(points.size(), -1);
  pool_->run(static_cast<int>(lines.size()), [&](int worker, int p) {
    accepted[p] = firstCertifiedWeight(worker, lines[p], weights, scratch_[worker].full);
  });
  return accepted;
}

// ----------------------------------------------------------------------------------------
// Whole objects

ControlGrid gridOf(const BSplineCurve& c)
{
  ControlGrid g;
  g.dim = 1;
  g.sizes = { c.basis.numBasis(), 1, 1 };
  g.degrees = { c.basis.degree, 0, 0 };
  return g;
}

ControlGrid gridOf(const BSplineSurface& s)
{
  ControlGrid g;
  g.dim = 2;
  g.sizes = { s.basis[0].numBasis(), s.basis[1].numBasis(), 1 };
  g.degrees = { s.basis[0].degree, s.basis[1].degree, 0 };
  return g;
}

ControlGrid gridOf(const BSplineSolid& h)
{
  ControlGrid g;
  g.dim = 3;
  g.sizes = h.sizes();
  g.degrees = h.degrees();
  return g;
}

namespace
{
int gridViolations(const ControlGrid& g, const ControlPoints& X, const ConeValidityOptions& o)
{
  ConeValidity v(static_cast<int>(X.rows()), o);
  v.addGridConditions(g);
  return v.countViolations(X);
}
} // namespace

bool curveSatisfiesProp1(const BSplineCurve& c, double maxAperture)
{
  ConeValidityOptions o;
  o.maxAperture = maxAperture;
  return gridViolations(gridOf(c), c.coefs, o) == 0;
}

bool surfaceSatisfiesProp2(const BSplineSurface& s, Prop2Test test)
{
  ConeValidityOptions o;
  o.prop2 = test;
  return gridViolations(gridOf(s), s.coefs, o) == 0;
}

int prop3Violations(const BSplineSolid& h, Prop3Test test)
{
  ConeValidityOptions o;
  o.prop3 = test;
  return gridViolations(gridOf(h), h.coefs, o);
}

} // namespace pillow
