#include "fitting/FitEnergies.h"

#include "spline/BezierOperators.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pillow
{

namespace
{

// v minus its component along the unit vector t: the derivative of d/|d| applied to v, times |d|.
Eigen::Vector3d reject(const Eigen::Vector3d& t, const Eigen::Vector3d& v)
{
  return v - t * t.dot(v);
}

struct UnitEdge
{
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  double length = 0;
};

UnitEdge unitEdge(const ControlPoints& X, const std::pair<int, int>& e)
{
  UnitEdge u;
  const Eigen::Vector3d d = (X.row(e.second) - X.row(e.first)).transpose();
  u.length = d.norm();
  if (u.length > 0)
    u.t = d / u.length;
  return u;
}

// Adds g = ∂E/∂(X[to] - X[from]) to the gradient rows of the edge's points.
void addEdgeGradient(ControlPoints& grad, const std::pair<int, int>& e, const Eigen::Vector3d& g)
{
  grad.row(e.second) += g.transpose();
  grad.row(e.first) -= g.transpose();
}

// Normalized sum of an edge set and the unit edges.
struct EdgeSum
{
  std::vector<UnitEdge> unit;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double norm = 0;
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();
};

EdgeSum edgeSum(const ControlPoints& X, const EdgeList& edges)
{
  EdgeSum s;
  s.unit.reserve(edges.size());
  for (const auto& e : edges)
  {
    s.unit.push_back(unitEdge(X, e));
    s.sum += s.unit.back().t;
  }
  s.norm = s.sum.norm();
  if (s.norm > 0)
    s.axis = s.sum / s.norm;
  return s;
}

// Adds Σ_e ∂/∂e of (axis·v) scaled by `factor`, i.e. factor·(I − T_eT_eᵀ)(I − T̂T̂ᵀ)v/(|S||e|).
void addAxisGradient(ControlPoints& grad, const EdgeList& edges, const EdgeSum& s,
  const Eigen::Vector3d& v, double factor)
{
  if (s.norm == 0)
    return;
  const Eigen::Vector3d w = reject(s.axis, v) / s.norm;
  for (size_t q = 0; q < edges.size(); ++q)
    if (s.unit[q].length > 0)
      addEdgeGradient(grad, edges[q], factor * reject(s.unit[q].t, w) / s.unit[q].length);
}

} // namespace

namespace
{

// The grid of a tensor-product basis and, per parameter, the active functions' values.
struct TensorBasis
{
  int dim = 0;
  std::array<int, 3> n{ 1, 1, 1 }, p{ 0, 0, 0 };
  explicit TensorBasis(const std::vector<KnotVector>& bases, const Eigen::MatrixXd& params)
    : dim(static_cast<int>(bases.size()))
  {
    if (dim < 1 || dim > 3 || params.cols() != dim)
      throw std::invalid_argument("basis matrix: one parameter column per knot vector (1 to 3)");
    for (int d = 0; d < dim; ++d)
    {
      n[d] = bases[d].numBasis();
      p[d] = bases[d].degree;
    }
  }
  int numPoints() const { return n[0] * n[1] * n[2]; }
  int perRow() const { return (p[0] + 1) * (p[1] + 1) * (p[2] + 1); }
  // Column indices and values of the perRow() active functions at params.row(r), columns
  // increasing.
  void row(const std::vector<KnotVector>& bases, const Eigen::MatrixXd& params, Eigen::Index r,
    std::vector<int>& cols, std::vector<double>& vals) const
  {
    std::array<int, 3> s{ 0, 0, 0 };
    std::array<Eigen::RowVectorXd, 3> N;
    for (int d = 0; d < 3; ++d)
    {
      if (d >= dim)
      {
        N[d] = Eigen::RowVectorXd::Ones(1);
        continue;
      }
      const double t = params(r, d);
      if (!std::isfinite(t) || t < bases[d].front() || t > bases[d].back())
        throw std::invalid_argument("basis matrix: parameter outside the knot range");
      s[d] = bases[d].findSpan(t);
      N[d] = bases[d].basisDerivs(s[d], t, 0).row(0);
    }
    cols.clear();
    vals.clear();
    for (int c = 0; c <= p[2]; ++c)
      for (int b = 0; b <= p[1]; ++b)
        for (int a = 0; a <= p[0]; ++a)
        {
          cols.push_back((s[0] - p[0] + a) + n[0] * ((s[1] - p[1] + b) + n[1] * (s[2] - p[2] + c)));
          vals.push_back(N[0](a) * N[1](b) * N[2](c));
        }
  }
};

} // namespace

SparseRows basisMatrix(const std::vector<KnotVector>& bases, const Eigen::MatrixXd& params)
{
  const TensorBasis tb(bases, params);
  SparseRows A(params.rows(), tb.numPoints());
  A.reserve(static_cast<Eigen::Index>(params.rows()) * tb.perRow());
  std::vector<int> cols;
  std::vector<double> vals;
  for (Eigen::Index r = 0; r < params.rows(); ++r)
  {
    tb.row(bases, params, r, cols, vals);
    A.startVec(r);
    for (size_t q = 0; q < cols.size(); ++q)
      A.insertBack(r, cols[q]) = vals[q];
  }
  A.finalize();
  return A;
}

SparseMatrix basisGramMatrix(const std::vector<KnotVector>& bases, const Eigen::MatrixXd& params)
{
  const TensorBasis tb(bases, params);
  // Band storage: per column, the (2p+1)^3 offsets (di, dj, dk) of rows it can couple with.
  const int w0 = 2 * tb.p[0] + 1, w1 = 2 * tb.p[1] + 1, w2 = 2 * tb.p[2] + 1;
  const int band = w0 * w1 * w2, n0 = tb.n[0], n1 = tb.n[1];
  std::vector<double> acc(static_cast<size_t>(tb.numPoints()) * band, 0.0);
  auto offset = [&](int r, int c) {
    const int dr0 = r % n0 - c % n0, dr1 = (r / n0) % n1 - (c / n0) % n1, dr2 = r / (n0 * n1) - c / (n0 * n1);
    return (dr0 + tb.p[0]) + w0 * ((dr1 + tb.p[1]) + w1 * (dr2 + tb.p[2]));
  };
  // The active functions of a point form a (p+1)^3 block, so the band offset between two of
  // them depends only on their positions in the block.
  const int m = tb.perRow();
  std::vector<int> local(m * m);
  for (int b = 0; b < m; ++b)
    for (int a = 0; a < m; ++a)
    {
      const int q0 = tb.p[0] + 1, q1 = tb.p[1] + 1;
      const int d0 = a % q0 - b % q0, d1 = (a / q0) % q1 - (b / q0) % q1, d2 = a / (q0 * q1) - b / (q0 * q1);
      local[a + m * b] = (d0 + tb.p[0]) + w0 * ((d1 + tb.p[1]) + w1 * (d2 + tb.p[2]));
    }
  std::vector<int> cols;
  std::vector<double> vals;
  for (Eigen::Index r = 0; r < params.rows(); ++r)
  {
    tb.row(bases, params, r, cols, vals);
    for (int b = 0; b < m; ++b)
    {
      double* column = acc.data() + static_cast<size_t>(cols[b]) * band;
      const int* lo = local.data() + m * b;
      for (int a = 0; a < m; ++a)
        column[lo[a]] += vals[a] * vals[b];
    }
  }
  SparseMatrix G(tb.numPoints(), tb.numPoints());
  G.reserve(static_cast<Eigen::Index>(tb.numPoints()) * band);
  for (int c = 0; c < tb.numPoints(); ++c)
  {
    G.startVec(c);
    const int i = c % n0, j = (c / n0) % n1, k = c / (n0 * n1);
    for (int k2 = std::max(0, k - tb.p[2]); k2 <= std::min(tb.n[2] - 1, k + tb.p[2]); ++k2)
      for (int j2 = std::max(0, j - tb.p[1]); j2 <= std::min(n1 - 1, j + tb.p[1]); ++j2)
        for (int i2 = std::max(0, i - tb.p[0]); i2 <= std::min(n0 - 1, i + tb.p[0]); ++i2)
        {
          const int r = i2 + n0 * (j2 + n1 * k2);
          G.insertBack(r, c) = acc[static_cast<size_t>(c) * band + offset(r, c)];
        }
  }
  G.finalize();
  return G;
}

double boundingBoxDiagonal(const Eigen::MatrixX3d& P)
{
  if (P.rows() == 0)
    return 0;
  return (P.colwise().maxCoeff() - P.colwise().minCoeff()).norm();
}

double FitTerm::value(const ControlPoints& X, double weight, ControlPoints* grad) const
{
  if (A.rows() == 0)
    return 0;
  // Both products in one pass over A for the three coordinates (Eigen's make one per column;
  // A holds (p+1)^3 entries per data point and is the bulk of the memory traffic). The sums
  // run in Eigen's order, with its folding of the factor into A's values: the same bits as
  // r = A X − V and grad += (2 w s) Aᵀ r.
  const double *x0 = X.col(0).data(), *x1 = X.col(1).data(), *x2 = X.col(2).data();
  Eigen::MatrixX3d r(A.rows(), 3);
  for (Eigen::Index i = 0; i < A.rows(); ++i)
  {
    double s0 = 0, s1 = 0, s2 = 0;
    for (SparseRows::InnerIterator it(A, i); it; ++it)
    {
      s0 += it.value() * x0[it.index()];
      s1 += it.value() * x1[it.index()];
      s2 += it.value() * x2[it.index()];
    }
    r(i, 0) = s0 - V(i, 0);
    r(i, 1) = s1 - V(i, 1);
    r(i, 2) = s2 - V(i, 2);
  }
  if (grad)
  {
    const double factor = 2 * weight * scale;
    ControlPoints g = ControlPoints::Zero(X.rows(), 3);
    double *g0 = g.col(0).data(), *g1 = g.col(1).data(), *g2 = g.col(2).data();
    for (Eigen::Index i = 0; i < A.rows(); ++i)
      for (SparseRows::InnerIterator it(A, i); it; ++it)
      {
        const double fa = factor * it.value();
        g0[it.index()] += fa * r(i, 0);
        g1[it.index()] += fa * r(i, 1);
        g2[it.index()] += fa * r(i, 2);
      }
    *grad += g;
  }
  return weight * scale * r.squaredNorm();
}

FitTerm makeFitTerm(const std::vector<KnotVector>& bases, const Eigen::MatrixXd& params,
  const Eigen::MatrixX3d& points)
{
  if (params.rows() != points.rows())
    throw std::invalid_argument("makeFitTerm: one parameter row per data point");
  FitTerm f;
  f.A = basisMatrix(bases, params);
  f.AtA = basisGramMatrix(bases, params);
  f.V = points;
  const double L = boundingBoxDiagonal(points);
  f.scale = points.rows() > 0 ? 1.0 / (points.rows() * (L > 0 ? L * L : 1.0)) : 0.0;
  return f;
}

double coneSpreadEnergy(const ControlPoints& X, const EdgeList& edges, double weight,
  ControlPoints* grad)
{
  if (edges.empty())
    return 0;
  const EdgeSum s = edgeSum(X, edges);
  const double N = static_cast<double>(edges.size());
  // d‖S‖ = T̂·dS: the gradient of 1 − ‖S‖/N is −(1/N) ∂(T̂·S)/∂e with T̂ held fixed.
  if (grad && s.norm > 0)
    for (size_t q = 0; q < edges.size(); ++q)
      if (s.unit[q].length > 0)
        addEdgeGradient(*grad, edges[q], (-weight / N) * reject(s.unit[q].t, s.axis) / s.unit[q].length);
  return weight * (1 - s.norm / N);
}

double perpendicularityEnergy(const ControlPoints& X, const EdgeList& a, const EdgeList& b,
  double weight, ControlPoints* grad)
{
  if (a.empty() || b.empty())
    return 0;
  const EdgeSum sa = edgeSum(X, a), sb = edgeSum(X, b);
  const double c = sa.axis.dot(sb.axis);
  if (grad)
  {
    addAxisGradient(*grad, a, sa, sb.axis, 2 * weight * c);
    addAxisGradient(*grad, b, sb, sa.axis, 2 * weight * c);
  }
  return weight * c * c;
}

double smoothnessEnergy(const ControlPoints& X, const std::vector<EdgePair>& pairs, double weight,
  ControlPoints* grad)
{
  if (pairs.empty())
    return 0;
  const double P = static_cast<double>(pairs.size());
  double e = 0;
  for (const auto& pr : pairs)
  {
    const UnitEdge u = unitEdge(X, pr.first), v = unitEdge(X, pr.second);
    e += 1 - u.t.dot(v.t);
    if (!grad)
      continue;
    if (u.length > 0)
      addEdgeGradient(*grad, pr.first, (-weight / P) * reject(u.t, v.t) / u.length);
    if (v.length > 0)
      addEdgeGradient(*grad, pr.second, (-weight / P) * reject(v.t, u.t) / v.length);
  }
  return weight * e / P;
}

// ----------------------------------------------------------------------------------------

FairnessOperator::FairnessOperator(const std::vector<KnotVector>& bases, int samplesPerSpan)
  : dim_(static_cast<int>(bases.size()))
{
  if (dim_ < 1 || dim_ > 3 || samplesPerSpan < 1)
    throw std::invalid_argument("FairnessOperator: 1 to 3 knot vectors, >= 1 sample per span");
  for (int d = 0; d < dim_; ++d)
  {
    const KnotVector& kv = bases[d];
    n_[d] = kv.numBasis();
    p_[d] = kv.degree;
    for (auto& F : F_[d])
      F = Eigen::MatrixXd::Zero(n_[d], n_[d]);
    for (int s = kv.degree; s < n_[d]; ++s)
    {
      const double a = kv.knots[s], b = kv.knots[s + 1];
      if (!(b > a))
        continue;
      const double h = (b - a) / samplesPerSpan;
      for (int m = 0; m <= samplesPerSpan; ++m)
      {
        const double w = (m == 0 || m == samplesPerSpan) ? h / 2 : h;
        // Evaluated in span s even at its ends: the piece's own one-sided derivatives.
        const Eigen::MatrixXd N = kv.basisDerivs(s, a + m * h, 2);
        for (int r = 0; r < 3; ++r)
          F_[d][r].block(s - kv.degree, s - kv.degree, kv.degree + 1, kv.degree + 1) +=
            w * N.row(r).transpose() * N.row(r);
      }
    }
  }
  for (int d = dim_; d < 3; ++d)
    for (auto& F : F_[d])
      F = Eigen::MatrixXd::Ones(1, 1);
  for (int a = 0; a < dim_; ++a)
    for (int b = a; b < dim_; ++b)
    {
      std::array<int, 3> o{ 0, 0, 0 };
      ++o[a];
      ++o[b];
      terms_.push_back({ o, a == b ? 1.0 : 2.0 });
    }
}

Eigen::MatrixX3d FairnessOperator::apply(const Eigen::MatrixX3d& x) const
{
  if (x.rows() != numPoints())
    throw std::invalid_argument("FairnessOperator: wrong number of points");
  Eigen::MatrixXd y = Eigen::MatrixXd::Zero(x.rows(), 3);
  for (const auto& [o, w] : terms_)
  {
    Eigen::MatrixXd t = x;
    std::array<int, 3> sizes = n_;
    for (int d = 0; d < dim_; ++d)
      t = applyAlongDirection(t, sizes, d, F_[d][o[d]]);
    y += w * t;
  }
  return y;
}

double FairnessOperator::value(const Eigen::MatrixX3d& x, double weight, Eigen::MatrixX3d* grad) const
{
  const Eigen::MatrixX3d Kx = apply(x);
  if (grad)
    *grad += 2 * weight * Kx;
  return weight * (x.array() * Kx.array()).sum();
}

Eigen::VectorXd FairnessOperator::diagonal() const
{
  Eigen::VectorXd d = Eigen::VectorXd::Zero(numPoints());
  for (int k = 0; k < n_[2]; ++k)
    for (int j = 0; j < n_[1]; ++j)
      for (int i = 0; i < n_[0]; ++i)
        for (const auto& [o, w] : terms_)
          d(i + n_[0] * (j + n_[1] * k)) += w * F_[0][o[0]](i, i) * F_[1][o[1]](j, j) * F_[2][o[2]](k, k);
  return d;
}

SparseMatrix FairnessOperator::assemble() const
{
  const int n = numPoints();
  SparseMatrix K(n, n);
  K.reserve(static_cast<Eigen::Index>(n) * (2 * p_[0] + 1) * (2 * p_[1] + 1) * (2 * p_[2] + 1));
  for (int k = 0; k < n_[2]; ++k)
    for (int j = 0; j < n_[1]; ++j)
      for (int i = 0; i < n_[0]; ++i)
      {
        const int col = i + n_[0] * (j + n_[1] * k);
        K.startVec(col);
        // Rows in increasing index order: k' outer, i' inner, within the factors' band.
        for (int k2 = std::max(0, k - p_[2]); k2 <= std::min(n_[2] - 1, k + p_[2]); ++k2)
          for (int j2 = std::max(0, j - p_[1]); j2 <= std::min(n_[1] - 1, j + p_[1]); ++j2)
            for (int i2 = std::max(0, i - p_[0]); i2 <= std::min(n_[0] - 1, i + p_[0]); ++i2)
            {
              double v = 0;
              for (const auto& [o, w] : terms_)
                v += w * F_[0][o[0]](i2, i) * F_[1][o[1]](j2, j) * F_[2][o[2]](k2, k);
              K.insertBack(i2 + n_[0] * (j2 + n_[1] * k2), col) = v;
            }
      }
  K.finalize();
  return K;
}

} // namespace pillow
