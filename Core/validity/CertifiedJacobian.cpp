#include "validity/CertifiedJacobian.h"

#include "spline/Bernstein.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace pillow
{

namespace
{
std::vector<double> binomialRow(int n)
{
  std::vector<double> r(n + 1, 1.0);
  for (int k = 1; k < n; ++k)
    r[k] = r[k - 1] * (n - k + 1) / k;
  return r;
}

int count(const std::array<int, 3>& deg) { return (deg[0] + 1) * (deg[1] + 1) * (deg[2] + 1); }

// Offset of each coefficient index of degree deg inside the row layout of degree N >= deg:
// index sums map to offset sums, so the convolution target of (i, j) is off_f[i] + off_g[j].
std::vector<int> offsetsIn(const std::array<int, 3>& deg, const std::array<int, 3>& N)
{
  std::vector<int> off;
  off.reserve(count(deg));
  for (int c = 0; c <= deg[2]; ++c)
    for (int b = 0; b <= deg[1]; ++b)
      for (int a = 0; a <= deg[0]; ++a)
        off.push_back(a + (N[0] + 1) * (b + (N[1] + 1) * c));
  return off;
}

// Offsets of the rows (fixed second and third index) of degree deg inside the layout of degree N.
std::vector<int> rowOffsetsIn(const std::array<int, 3>& deg, const std::array<int, 3>& N)
{
  return offsetsIn({ 0, deg[1], deg[2] }, N);
}

std::array<int, 3> sum(const std::array<int, 3>& a, const std::array<int, 3>& b)
{
  return { a[0] + b[0], a[1] + b[1], a[2] + b[2] };
}

int flat(const std::array<int, 3>& N, int a, int b, int c)
{
  return a + (N[0] + 1) * (b + (N[1] + 1) * c);
}

// Split direction of a piece: the largest second difference of the coefficients (the
// coefficient-to-value gap shrinks fastest there), else the largest first difference.
int splitDirection(const double* x, const std::array<int, 3>& N)
{
  std::array<double, 3> score = largestBernsteinDifferences(x, N, 2);
  if (!(*std::max_element(score.begin(), score.end()) > 0))
    score = largestBernsteinDifferences(x, N, 1);
  return static_cast<int>(std::max_element(score.begin(), score.end()) - score.begin());
}

// out = f ⊛ in along axis t of a tensor of sizes n (first index fastest); n[t] grows by
// len − 1. The innermost loop runs along the contiguous axis (it vectorizes), and k runs
// downwards so that every output still sums its terms in increasing input index, the order
// of a plain loop over the input: the same bits, whichever loop is used.
void convolveAlong(const double* in, std::array<int, 3>& n, int t, const double* f, int len,
  std::vector<double>& out)
{
  std::array<int, 3> m = n;
  m[t] += len - 1;
  out.assign(static_cast<size_t>(m[0]) * m[1] * m[2], 0.0);
  const int shift = t == 0 ? 1 : (t == 1 ? m[0] : m[0] * m[1]);
  for (int k = len - 1; k >= 0; --k)
  {
    const double fk = f[k];
    for (int c = 0; c < n[2]; ++c)
      for (int b = 0; b < n[1]; ++b)
      {
        const double* __restrict x = in + n[0] * (b + n[1] * c);
        double* __restrict o = out.data() + m[0] * (b + m[1] * c) + k * shift;
        for (int a = 0; a < n[0]; ++a)
          o[a] += x[a] * fk;
      }
  }
  n = m;
}

// X = F × G for vector polynomials of degrees a and b in the scaled basis (plain convolution).
void crossConvolve(const std::array<std::vector<double>, 3>& F, const std::array<int, 3>& a,
  const std::array<std::vector<double>, 3>& G, const std::array<int, 3>& b, double* X)
{
  const std::array<int, 3> m = sum(a, b);
  const int n = count(m);
  std::fill(X, X + 3 * n, 0.0);
  for (int fc = 0, i = 0; fc <= a[2]; ++fc)
    for (int fb = 0; fb <= a[1]; ++fb)
      for (int fa = 0; fa <= a[0]; ++fa, ++i)
        for (int gc = 0, j = 0; gc <= b[2]; ++gc)
          for (int gb = 0; gb <= b[1]; ++gb)
            for (int ga = 0; ga <= b[0]; ++ga, ++j)
            {
              const int r = flat(m, fa + ga, fb + gb, fc + gc);
              X[r] += F[1][i] * G[2][j] - F[2][i] * G[1][j];
              X[n + r] += F[2][i] * G[0][j] - F[0][i] * G[2][j];
              X[2 * n + r] += F[0][i] * G[1][j] - F[1][i] * G[0][j];
            }
}
} // namespace

std::array<ControlPoints, 3> derivativeBernstein(const BezierElement& e)
{
  const auto& p = e.degree;
  std::array<ControlPoints, 3> D;
  for (int d = 0; d < 3; ++d)
  {
    const auto q = derivativeDegree(p, d);
    const double scale = p[d] / (e.hi[d] - e.lo[d]);
    const int step = d == 0 ? 1 : (d == 1 ? p[0] + 1 : (p[0] + 1) * (p[1] + 1));
    D[d].resize(count(q), 3);
    for (int c = 0, r = 0; c <= q[2]; ++c)
      for (int b = 0; b <= q[1]; ++b)
        for (int a = 0; a <= q[0]; ++a, ++r)
        {
          const int i = flat(p, a, b, c);
          D[d].row(r) = scale * (e.coefs.row(i + step) - e.coefs.row(i));
        }
  }
  return D;
}

Eigen::Vector3d derivativeBounds(const BezierElement& e)
{
  const auto& p = e.degree;
  Eigen::Vector3d bound = Eigen::Vector3d::Zero();
  for (int c = 0; c <= p[2]; ++c)
    for (int b = 0; b <= p[1]; ++b)
      for (int a = 0; a <= p[0]; ++a)
      {
        const int i = flat(p, a, b, c);
        const int ijk[3] = { a, b, c };
        const int step[3] = { 1, p[0] + 1, (p[0] + 1) * (p[1] + 1) };
        for (int d = 0; d < 3; ++d)
          if (ijk[d] < p[d])
            bound[d] = std::max(bound[d], (e.coefs.row(i + step[d]) - e.coefs.row(i)).norm());
      }
  for (int d = 0; d < 3; ++d)
    bound[d] *= p[d] / (e.hi[d] - e.lo[d]);
  return bound;
}

JacobianKernel::JacobianKernel(const std::array<int, 3>& p)
  : p_(p)
{
  for (int d = 0; d < 3; ++d)
    q_[d] = derivativeDegree(p, d);
  const auto m = sum(q_[1], q_[2]); // degree of H_v × H_w
  N_ = sum(q_[0], m);               // degree of det J = 3p - 1
  for (int d = 0; d < 3; ++d)
  {
    const auto& q = q_[d];
    step_[d] = d == 0 ? 1 : (d == 1 ? p[0] + 1 : (p[0] + 1) * (p[1] + 1));
    const auto b0 = binomialRow(q[0]), b1 = binomialRow(q[1]), b2 = binomialRow(q[2]);
    for (int c = 0; c <= q[2]; ++c)
      for (int b = 0; b <= q[1]; ++b)
        for (int a = 0; a <= q[0]; ++a)
        {
          source_[d].push_back(flat(p, a, b, c));
          binomials_[d].push_back({ b0[a], b1[b], b2[c] });
        }
    for (auto& comp : H_[d])
      comp.resize(count(q));
  }
  offV_ = offsetsIn(q_[1], m);
  rowsW_ = rowOffsetsIn(q_[2], m);
  offU_ = offsetsIn(q_[0], N_);
  rowsX_ = rowOffsetsIn(m, N_);
  for (auto& x : X_)
    x.resize(count(m));
  const auto b0 = binomialRow(N_[0]), b1 = binomialRow(N_[1]), b2 = binomialRow(N_[2]);
  for (int c = 0; c <= N_[2]; ++c)
    for (int b = 0; b <= N_[1]; ++b)
      for (int a = 0; a <= N_[0]; ++a)
        divisor_.push_back(b0[a] * b1[b] * b2[c]);
  derivative_.resize(count(p));
  const int maxDegree = *std::max_element(p.begin(), p.end());
  for (int q = 0; q <= maxDegree; ++q)
    lineBinomials_.push_back(binomialRow(q));
  filter_.resize(maxDegree + 1);
  for (int d = 0; d < 3; ++d)
  {
    crossDegree_[d] = sum(q_[(d + 1) % 3], q_[(d + 2) % 3]);
    crossCount_[d] = count(crossDegree_[d]);
  }
}

// Component comp of H_d times C(q,a) C(q,b) C(q,c): in this scaled basis t^a (1-t)^(q-a) a
// product of polynomials is the plain convolution of their coefficients.
void JacobianKernel::scaleDerivative(int d, int comp, const double* derivative)
{
  double* out = H_[d][comp].data();
  for (size_t r = 0; r < source_[d].size(); ++r)
    out[r] = derivative[r] * binomials_[d][r][0] * binomials_[d][r][1] * binomials_[d][r][2];
}

void JacobianKernel::loadDerivatives(const ControlPoints& P, const Eigen::Vector3d& width)
{
  for (int d = 0; d < 3; ++d)
  {
    const double scale = p_[d] / width[d];
    for (int comp = 0; comp < 3; ++comp)
    {
      const double* x = P.col(comp).data();
      for (size_t r = 0; r < source_[d].size(); ++r)
        derivative_[r] = scale * (x[source_[d][r] + step_[d]] - x[source_[d][r]]);
      scaleDerivative(d, comp, derivative_.data());
    }
  }
}

void JacobianKernel::determinant(const ControlPoints& P, const Eigen::Vector3d& width, double* out)
{
  loadDerivatives(P, width);
  convolve(out);
}

void JacobianKernel::crossProducts(const ControlPoints& P, const Eigen::Vector3d& width, double* cross)
{
  loadDerivatives(P, width);
  for (int d = 0; d < 3; ++d)
  {
    const int e = (d + 1) % 3, f = (d + 2) % 3;
    crossConvolve(H_[e], q_[e], H_[f], q_[f], cross);
    cross += 3 * crossCount_[d];
  }
}

void JacobianKernel::pointChange(const double* cross, const std::array<const double*, 3>& w,
  const Eigen::Vector3d& d, const Eigen::Vector3d& width, double* out)
{
  std::fill(out, out + numCoefs(), 0.0);
  std::vector<double>& y = line_[0];
  std::vector<double>& z = line_[1];
  for (int dir = 0; dir < 3; ++dir)
  {
    // d · (the cross product of the two other derivatives), a scalar polynomial...
    const int n = crossCount_[dir];
    y.resize(n);
    for (int r = 0; r < n; ++r)
      y[r] = d[0] * cross[r] + d[1] * cross[n + r] + d[2] * cross[2 * n + r];
    cross += 3 * n;
    // ...times ΔH_dir / d, the product of one factor per axis (scaled basis of degree q_[dir]).
    std::array<int, 3> size = { crossDegree_[dir][0] + 1, crossDegree_[dir][1] + 1, crossDegree_[dir][2] + 1 };
    for (int t = 0; t < 3; ++t)
    {
      const int q = q_[dir][t];
      const std::vector<double>& binom = lineBinomials_[q];
      double* f = filter_.data();
      for (int a = 0; a <= q; ++a)
        f[a] = binom[a] * (t == dir ? p_[t] / width[t] * (w[t][a + 1] - w[t][a]) : w[t][a]);
      convolveAlong(y.data(), size, t, f, q + 1, z);
      std::swap(y, z);
    }
    for (int r = 0; r < numCoefs(); ++r)
      out[r] += y[r];
  }
  for (int r = 0; r < numCoefs(); ++r)
    out[r] /= divisor_[r];
}

void JacobianKernel::determinant(const std::array<ControlPoints, 3>& D, double* out)
{
  for (int d = 0; d < 3; ++d)
    for (int comp = 0; comp < 3; ++comp)
      scaleDerivative(d, comp, D[d].col(comp).data());
  convolve(out);
}

void JacobianKernel::convolve(double* R)
{
  const auto &U = H_[0], &V = H_[1], &W = H_[2];
  // X = H_v × H_w by convolution (scaled basis of degree m). Inner loops run along the
  // contiguous first index so that they vectorize: this is the hot spot of the validity checks.
  const int lenW = q_[2][0] + 1;
  for (auto& x : X_)
    std::fill(x.begin(), x.end(), 0.0);
  for (size_t i = 0; i < offV_.size(); ++i)
  {
    const double vx = V[0][i], vy = V[1][i], vz = V[2][i];
    for (size_t row = 0; row < rowsW_.size(); ++row)
    {
      double* X0 = X_[0].data() + offV_[i] + rowsW_[row];
      double* X1 = X_[1].data() + offV_[i] + rowsW_[row];
      double* X2 = X_[2].data() + offV_[i] + rowsW_[row];
      const double* wx = W[0].data() + row * lenW;
      const double* wy = W[1].data() + row * lenW;
      const double* wz = W[2].data() + row * lenW;
      for (int j = 0; j < lenW; ++j)
      {
        X0[j] += vy * wz[j] - vz * wy[j];
        X1[j] += vz * wx[j] - vx * wz[j];
        X2[j] += vx * wy[j] - vy * wx[j];
      }
    }
  }
  // det J = H_u · X, then back from the scaled basis to Bernstein coefficients.
  const int lenX = q_[1][0] + q_[2][0] + 1;
  std::fill(R, R + numCoefs(), 0.0);
  for (size_t i = 0; i < offU_.size(); ++i)
  {
    const double ux = U[0][i], uy = U[1][i], uz = U[2][i];
    for (size_t row = 0; row < rowsX_.size(); ++row)
    {
      double* Ri = R + offU_[i] + rowsX_[row];
      const double* x0 = X_[0].data() + row * lenX;
      const double* x1 = X_[1].data() + row * lenX;
      const double* x2 = X_[2].data() + row * lenX;
      for (int j = 0; j < lenX; ++j)
        Ri[j] += ux * x0[j] + uy * x1[j] + uz * x2[j];
    }
  }
  for (int r = 0; r < numCoefs(); ++r)
    R[r] /= divisor_[r];
}

JacobianPolynomial jacobianDeterminantBernstein(const std::array<ControlPoints, 3>& D,
  const std::array<int, 3>& p)
{
  JacobianKernel kernel(p);
  JacobianPolynomial out;
  out.degree = kernel.degree();
  out.coefs.resize(kernel.numCoefs());
  kernel.determinant(D, out.coefs.data());
  return out;
}

JacobianPolynomial jacobianDeterminantBernstein(const BezierElement& e)
{
  JacobianKernel kernel(e.degree);
  JacobianPolynomial out;
  out.degree = kernel.degree();
  out.coefs.resize(kernel.numCoefs());
  kernel.determinant(e.coefs, e.hi - e.lo, out.coefs.data());
  return out;
}

ElementCertificate certifyJacobian(const JacobianPolynomial& detJ, int maxDepth, bool positiveOnly)
{
  // Depth first, the pending pieces' coefficients in slots of one buffer: the stack's k-th
  // piece in slot k. A split writes its halves to the two slots above the piece's and moves
  // the right one down, so at most maxDepth + 3 slots are in use and nothing is allocated
  // per piece (the certificates run in the validity checks' inner loops).
  struct Piece
  {
    Eigen::Vector3d lo, size;
    int depth;
  };
  const auto& N = detJ.degree;
  const int n = count(N);
  if (detJ.coefs.size() != n)
    throw std::invalid_argument("certifyJacobian: coefficient count does not match the degree");
  thread_local std::vector<double> slots, scratch;
  thread_local std::vector<Piece> stack;
  slots.resize(static_cast<size_t>(maxDepth + 3) * n);
  auto slot = [&](size_t k) { return slots.data() + k * n; };
  auto minimum = [&](size_t k) { return Eigen::Map<const Eigen::VectorXd>(slot(k), n).minCoeff(); };
  ElementCertificate cert;
  cert.sign = JacobianSign::Positive;
  cert.lowerBound = std::numeric_limits<double>::infinity();
  cert.minValue = std::numeric_limits<double>::infinity();
  stack.clear();
  std::copy_n(detJ.coefs.data(), n, slot(0));
  stack.push_back({ Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones(), 0 });
  while (!stack.empty())
  {
    const Piece piece = stack.back();
    stack.pop_back();
    const size_t k = stack.size();
    const double* c = slot(k);
    ++cert.pieces;
    const double low = minimum(k);
    // The 8 corner coefficients are exact values of det J.
    for (int corner = 0; corner < 8; ++corner)
    {
      const int s[3] = { corner & 1, (corner >> 1) & 1, (corner >> 2) & 1 };
      const double v = c[flat(N, s[0] * N[0], s[1] * N[1], s[2] * N[2])];
      if (v < cert.minValue)
      {
        cert.minValue = v;
        cert.minPoint = piece.lo + piece.size.cwiseProduct(Eigen::Vector3d(s[0], s[1], s[2]));
      }
    }
    if (cert.minValue <= 0)
    {
      cert.sign = JacobianSign::NonPositive;
      // The current piece and the pending ones cover the element: their minima bound it.
      cert.lowerBound = std::min(cert.lowerBound, low);
      for (size_t rest = 0; rest < k; ++rest)
        cert.lowerBound = std::min(cert.lowerBound, minimum(rest));
      return cert;
    }
    if (low > 0 || piece.depth >= maxDepth)
    {
      // A leaf; an inner piece's minimum is no bound of interest, as its halves' coefficients
      // are convex combinations of its own and only tighter.
      cert.lowerBound = std::min(cert.lowerBound, low);
      if (low <= 0)
      {
        cert.sign = JacobianSign::Undecided;
        if (positiveOnly)
          return cert;
      }
      continue;
    }
    const int dir = splitDirection(c, N);
    subdivideBernstein3(c, N, dir, 0.5, slot(k + 1), slot(k + 2), scratch);
    std::copy_n(slot(k + 2), n, slot(k));
    Eigen::Vector3d half = piece.size;
    half[dir] *= 0.5;
    Eigen::Vector3d mid = piece.lo;
    mid[dir] += half[dir];
    cert.depth = std::max(cert.depth, piece.depth + 1);
    stack.push_back({ mid, half, piece.depth + 1 });      // the right half, slot k
    stack.push_back({ piece.lo, half, piece.depth + 1 }); // the left half, slot k + 1
  }
  return cert;
}

ElementCertificate certifyElement(const BezierElement& e, int maxDepth)
{
  return certifyJacobian(jacobianDeterminantBernstein(e), maxDepth);
}

std::vector<ElementCertificate> certifySolid(const BSplineSolid& h, int maxDepth)
{
  const SolidExtraction ops = bezierExtractionOperators(h);
  std::vector<ElementCertificate> out;
  for (int c = 0; c < ops[2].numElements(); ++c)
    for (int b = 0; b < ops[1].numElements(); ++b)
      for (int a = 0; a < ops[0].numElements(); ++a)
        out.push_back(certifyElement(extractElement(h, ops, { a, b, c }), maxDepth));
  return out;
}

std::array<int, 3> derivativeDegree(const std::array<int, 3>& p, int d)
{
  std::array<int, 3> q = p;
  --q[d];
  return q;
}

} // namespace pillow
