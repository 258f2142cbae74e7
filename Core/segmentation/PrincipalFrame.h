// The principal-axis frame of a triangle surface: centroid and eigenvectors of the covariance
// of the uniform (area) measure on the surface, the polycube labelling's X, Y, Z (§2 input).
//
//   PrincipalFrame f = principalFrame(surface);
//   f.axes.col(i)   unit axis i, by decreasing variance f.variances(i); right-handed
//                   (axes.determinant() = +1); signs fixed so the results are deterministic
#pragma once

#include "mesh/TetMesh.h"

namespace pillow
{

struct PrincipalFrame
{
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  Eigen::Vector3d variances = Eigen::Vector3d::Zero();
};

/// Area-weighted principal axes. Sign of each axis: the surface's third moment along it is
/// positive (the longer tail on the '+' side); for symmetric shapes, where that moment
/// vanishes, the axis points to the positive side of the world axis it is closest to.
/// Equal variances (a sphere, a cube) leave the axes free within their eigenspace: there the
/// axes are taken as close to the world axes as possible. The third axis is e1 × e2.
PrincipalFrame principalFrame(const TriMesh& surface);

} // namespace pillow
