// The P1 finite-element fit of a map's gradients on a tet mesh: the free vertices' values u
// minimizing  sum over tets |vol_t| * || grad u_t - target_t ||^2  with the other vertices
// fixed. No targets: the discrete harmonic map (cotangent weights), SPD on the free vertices
// for any mesh of non-degenerate tets.
//
//   harmonicInterior(mesh, fixed, u);                 // u: per vertex; fixed rows kept
//   fitGradients(mesh, fixed, targets, u);            // targets: per tet du/dx, 3 x 3
#pragma once

#include "mesh/TetMesh.h"

#include <vector>

namespace pillow
{

/// Rows of the gradients of tet t's barycentric coordinates (as mesh.vertices places it) and
/// its signed volume.
struct TetGradients
{
  Eigen::Matrix<double, 4, 3> grad;
  double volume = 0.0;
};
TetGradients tetGradients(const TetMesh& mesh, Eigen::Index t);

/// fixed[v]: vertex v keeps u.row(v). targets: per tet the wanted Jacobian of u (row i the
/// gradient of u's coordinate i), or empty for the harmonic map. Throws std::runtime_error
/// where the system is not positive definite or the solve does not converge. tolerance: the
/// conjugate gradients' relative residual (the default keeps linear maps to 1e-9).
void fitGradients(const TetMesh& mesh, const std::vector<char>& fixed,
  const std::vector<Eigen::Matrix3d>& targets, Eigen::MatrixX3d& u, double tolerance = 1e-13);

inline void harmonicInterior(const TetMesh& mesh, const std::vector<char>& fixed, Eigen::MatrixX3d& u)
{
  fitGradients(mesh, fixed, {}, u);
}

} // namespace pillow
