#include "mesh/GradientFit.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/Sparse>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pillow
{

TetGradients tetGradients(const TetMesh& mesh, Eigen::Index t)
{
  Eigen::Matrix3d e;
  for (int k = 0; k < 3; ++k)
    e.col(k) = (mesh.vertices.row(mesh.tets(t, k + 1)) - mesh.vertices.row(mesh.tets(t, 0))).transpose();
  TetGradients g;
  g.volume = e.determinant() / 6.0;
  g.grad.bottomRows<3>() = e.inverse();
  g.grad.row(0) = -g.grad.bottomRows<3>().colwise().sum();
  return g;
}

void fitGradients(const TetMesh& mesh, const std::vector<char>& fixed,
  const std::vector<Eigen::Matrix3d>& targets, Eigen::MatrixX3d& u, double tolerance)
{
  const int nv = static_cast<int>(mesh.vertices.rows());
  std::vector<int> unknown(nv, -1);
  int n = 0;
  for (int v = 0; v < nv; ++v)
    if (!fixed[v])
      unknown[v] = n++;
  if (n == 0)
    return;
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::MatrixX3d rhs = Eigen::MatrixX3d::Zero(n, 3);
  for (Eigen::Index t = 0; t < mesh.tets.rows(); ++t)
  {
    const TetGradients g = tetGradients(mesh, t);
    const double weight = std::abs(g.volume);
    if (!(weight > 0))
      continue; // a flat tet of a deformed mesh
    const Eigen::Matrix4d k = weight * g.grad * g.grad.transpose();
    for (int i = 0; i < 4; ++i)
    {
      const int vi = mesh.tets(t, i);
      if (unknown[vi] < 0)
        continue;
      if (!targets.empty()) // d/du_i of |vol| ||sum_j u_j grad_j^T - target||^2
        rhs.row(unknown[vi]) += weight * (targets[t] * g.grad.row(i).transpose()).transpose();
      for (int j = 0; j < 4; ++j)
      {
        const int vj = mesh.tets(t, j);
        if (unknown[vj] >= 0)
          entries.emplace_back(unknown[vi], unknown[vj], k(i, j));
        else
          rhs.row(unknown[vi]) -= k(i, j) * u.row(vj);
      }
    }
  }
  Eigen::SparseMatrix<double> a(n, n);
  a.setFromTriplets(entries.begin(), entries.end());
  // Conjugate gradients with an incomplete Cholesky preconditioner: a direct 3D factorization
  // fills in far more (seconds at 10^5 tets).
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper,
    Eigen::IncompleteCholesky<double>> cg;
  cg.setTolerance(tolerance);
  cg.setMaxIterations(std::max(1000, n));
  cg.compute(a);
  if (cg.info() != Eigen::Success)
    throw std::runtime_error("gradient fit on the tet mesh: the system is not positive definite");
  Eigen::MatrixX3d sol(n, 3);
  for (int c = 0; c < 3; ++c)
  {
    sol.col(c) = cg.solve(rhs.col(c));
    if (cg.info() != Eigen::Success)
      throw std::runtime_error("gradient fit on the tet mesh: the solve did not converge");
  }
  for (int v = 0; v < nv; ++v)
    if (unknown[v] >= 0)
      u.row(v) = sol.row(unknown[v]);
}

} // namespace pillow
