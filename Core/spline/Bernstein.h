// Trivariate tensor-product Bernstein polynomials: evaluation and de Casteljau subdivision.
// Coefficients are rows (any number of components), index a + (p0+1)*(b + (p1+1)*c).
#pragma once

#include <Eigen/Dense>
#include <array>
#include <utility>
#include <vector>

namespace pillow
{

/// Value (one row) of the tensor Bernstein polynomial at local coordinates s in [0,1]^3.
Eigen::RowVectorXd evaluateBernstein3(const Eigen::MatrixXd& coefs, const std::array<int, 3>& degree,
  const Eigen::Vector3d& s);

/// Split the polynomial at parameter t of direction dir (de Casteljau): the coefficients of the
/// pieces on [0,t] and [t,1] of that direction, each reparameterized to [0,1].
std::pair<Eigen::MatrixXd, Eigen::MatrixXd> subdivideBernstein3(const Eigen::MatrixXd& coefs,
  const std::array<int, 3>& degree, int dir, double t = 0.5);

/// The same for one component, into caller buffers of the coefficients' size (the inner loop
/// of the certificates: no allocation); scratch is resized as needed.
void subdivideBernstein3(const double* coefs, const std::array<int, 3>& degree, int dir, double t,
  double* left, double* right, std::vector<double>& scratch);

/// The product of two scalar tensor Bernstein polynomials (one column each) of degrees p and q,
/// exactly, as one of degree p + q.
Eigen::VectorXd multiplyBernstein3(const Eigen::VectorXd& a, const std::array<int, 3>& p,
  const Eigen::VectorXd& b, const std::array<int, 3>& q);

/// The largest |difference| of the given order (1 or 2) of one component's coefficients along
/// each direction: how far the polynomial is from constant (order 1) or from linear (order 2)
/// there, to choose where to subdivide.
std::array<double, 3> largestBernsteinDifferences(const double* coefs, const std::array<int, 3>& degree,
  int order);

} // namespace pillow
