#include "segmentation/PolycubeDeformation.h"

#include "mesh/GradientFit.h"
#include "segmentation/PrincipalFrame.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <cmath>
#include <stdexcept>

namespace pillow
{

namespace
{
Eigen::Vector3d triangleArea2Normal(const Eigen::MatrixX3d& x, const TriMesh& s, Eigen::Index t)
{
  const Eigen::Vector3d a = x.row(s.triangles(t, 0)), b = x.row(s.triangles(t, 1)), c = x.row(s.triangles(t, 2));
  return (b - a).cross(c - a);
}

// The rotation vector (axis times angle) turning unit normal n onto its nearest axis.
Eigen::Vector3d rotationOntoAxis(const Eigen::Vector3d& n)
{
  Eigen::Index k = 0;
  n.cwiseAbs().maxCoeff(&k);
  const Eigen::Vector3d axis = Eigen::Vector3d::Unit(k) * (n[k] < 0 ? -1.0 : 1.0);
  const Eigen::Vector3d cross = n.cross(axis);
  const double sine = cross.norm();
  if (sine < 1e-12)
    return Eigen::Vector3d::Zero();
  return cross / sine * std::atan2(sine, n.dot(axis));
}

// The rotation of the whole shape that turns its normals closest to the axes (area-weighted
// orthogonal Procrustes onto each normal's nearest axis, iterated), from the principal frame and
// from it turned by 45 degrees about each of its axes (a symmetric L's principal axes are its
// diagonals): the deformation then turns only what the best rigid turn leaves.
Eigen::Matrix3d axisAlignedFrame(const TriMesh& s, const Eigen::Matrix3d& principalAxes)
{
  std::vector<Eigen::Vector3d> normal;
  std::vector<double> area;
  for (Eigen::Index t = 0; t < s.triangles.rows(); ++t)
  {
    const Eigen::Vector3d n = triangleArea2Normal(s.vertices, s, t);
    if (n.norm() > 0)
    {
      normal.push_back(n.normalized());
      area.push_back(n.norm());
    }
  }
  const auto deviation = [&](const Eigen::Matrix3d& r) {
    double d = 0.0;
    for (size_t t = 0; t < normal.size(); ++t)
      d += area[t] * (1.0 - (r.transpose() * normal[t]).cwiseAbs().maxCoeff());
    return d;
  };
  Eigen::Matrix3d best = principalAxes;
  double bestDeviation = deviation(best);
  for (int start = 0; start < 4; ++start)
  {
    Eigen::Matrix3d r = principalAxes;
    if (start > 0)
      r = principalAxes * Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::Unit(start - 1)).toRotationMatrix();
    for (int it = 0; it < 30; ++it)
    {
      Eigen::Matrix3d m = Eigen::Matrix3d::Zero(); // sum of area * axis (n in the frame)^T
      for (size_t t = 0; t < normal.size(); ++t)
      {
        const Eigen::Vector3d local = r.transpose() * normal[t];
        Eigen::Index k = 0;
        local.cwiseAbs().maxCoeff(&k);
        m += area[t] * Eigen::Vector3d::Unit(k) * (local[k] < 0 ? -1.0 : 1.0) * normal[t].transpose();
      }
      const Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
      Eigen::Matrix3d fix = Eigen::Matrix3d::Identity();
      fix(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
      const Eigen::Matrix3d next = (svd.matrixU() * fix * svd.matrixV().transpose()).transpose(); // frame axes
      if ((next - r).norm() < 1e-12)
        break;
      r = next;
    }
    if (const double d = deviation(r); d < bestDeviation - 1e-12)
    {
      best = r;
      bestDeviation = d;
    }
  }
  return best;
}

// Per tet the rotation vector of one full step: each boundary vertex takes the area mean of its
// triangles' rotations onto their axes (as rotation vectors), spread into the solid by the
// harmonic map of the input's positive tets, each tet the mean of its corners'.
std::vector<Eigen::Vector3d> axisRotations(const TetMesh& mesh, const TetBoundary& boundary,
  const TriMesh& deformedSurface, const std::vector<char>& onBoundary)
{
  const TriMesh& s = boundary.surface;
  const auto nv = mesh.vertices.rows();
  Eigen::MatrixX3d rotation = Eigen::MatrixX3d::Zero(nv, 3);
  Eigen::VectorXd weight = Eigen::VectorXd::Zero(nv);
  for (Eigen::Index t = 0; t < s.triangles.rows(); ++t)
  {
    const Eigen::Vector3d n = triangleArea2Normal(deformedSurface.vertices, s, t);
    const double a = n.norm();
    if (!(a > 0))
      continue;
    const Eigen::Vector3d w = rotationOntoAxis(n / a);
    for (int k = 0; k < 3; ++k)
    {
      const int v = boundary.tetVertex[s.triangles(t, k)];
      rotation.row(v) += a * w.transpose();
      weight[v] += a;
    }
  }
  for (Eigen::Index v = 0; v < nv; ++v)
    if (weight[v] > 0)
      rotation.row(v) /= weight[v];
  fitGradients(mesh, onBoundary, {}, rotation, 1e-8); // harmonic, on the input's positive tets
  std::vector<Eigen::Vector3d> turn(static_cast<size_t>(mesh.tets.rows()), Eigen::Vector3d::Zero());
  for (Eigen::Index t = 0; t < mesh.tets.rows(); ++t)
    for (int k = 0; k < 4; ++k)
      turn[t] += rotation.row(mesh.tets(t, k)).transpose() / 4.0;
  return turn;
}

int invertedTets(const TetMesh& mesh)
{
  int inverted = 0;
  for (Eigen::Index t = 0; t < mesh.tets.rows(); ++t)
    inverted += !(tetGradients(mesh, t).volume > 0);
  return inverted;
}
} // namespace

double axisNormalDeviation(const TriMesh& s)
{
  double deviation = 0.0, area = 0.0;
  for (Eigen::Index t = 0; t < s.triangles.rows(); ++t)
  {
    const Eigen::Vector3d n = triangleArea2Normal(s.vertices, s, t);
    const double a = n.norm();
    if (a > 0)
    {
      deviation += a - n.cwiseAbs().maxCoeff();
      area += a;
    }
  }
  return area > 0 ? deviation / area : 0.0;
}

PolycubeDeformation deformTowardsPolycube(const TetMesh& mesh, const TetBoundary& boundary,
  const PolycubeDeformationOptions& options)
{
  const PrincipalFrame frame = principalFrame(boundary.surface);
  TetMesh current = mesh;
  current.vertices = (mesh.vertices.rowwise() - frame.center.transpose()) * axisAlignedFrame(boundary.surface, frame.axes);
  const TriMesh& s = boundary.surface;
  const auto nv = mesh.vertices.rows();
  std::vector<char> onBoundary(static_cast<size_t>(nv), 0);
  for (Eigen::Index i = 0; i < boundary.tetVertex.size(); ++i)
    onBoundary[boundary.tetVertex[i]] = 1;
  std::vector<char> pinned(static_cast<size_t>(nv), 0);
  pinned[0] = 1; // the deformation is fixed up to a translation

  TriMesh deformedSurface = s;
  const auto measure = [&](const TetMesh& m) {
    for (Eigen::Index i = 0; i < boundary.tetVertex.size(); ++i)
      deformedSurface.vertices.row(i) = m.vertices.row(boundary.tetVertex[i]);
    return axisNormalDeviation(deformedSurface);
  };
  PolycubeDeformation best{ current.vertices, 0, measure(current), 0 };
  const int invertedLimit = static_cast<int>(options.invertedShareLimit * static_cast<double>(mesh.tets.rows()));
  int sinceBest = 0;
  double step = options.step;
  for (int it = 1; it <= options.maxIterations && sinceBest < options.patience; ++it)
  {
    const std::vector<Eigen::Vector3d> turn = axisRotations(mesh, boundary, deformedSurface, onBoundary);
    // The step, halved where it would invert too many tets or the solve fails.
    TetMesh next = current;
    bool taken = false;
    int inverted = 0;
    for (int halving = 0; halving < 4 && !taken; ++halving, step *= 0.5)
    {
      std::vector<Eigen::Matrix3d> target(turn.size());
      for (size_t t = 0; t < turn.size(); ++t)
      {
        const double angle = turn[t].norm();
        target[t] = angle > 0 ? Eigen::AngleAxisd(step * angle, turn[t] / angle).toRotationMatrix()
                              : Eigen::Matrix3d::Identity();
      }
      next = current;
      try
      {
        fitGradients(current, pinned, target, next.vertices, 1e-6); // it only guides the labels
      }
      catch (const std::runtime_error&)
      {
        continue; // the deformed tets too distorted for the solve
      }
      next.vertices.rowwise() += (current.vertices.colwise().mean() - next.vertices.colwise().mean());
      inverted = invertedTets(next);
      taken = inverted <= invertedLimit;
    }
    if (!taken)
      break;
    step = std::min(options.step, 2 * step); // undo the last halving
    current = std::move(next);
    const double deviation = measure(current);
    if (deviation < best.normalDeviation)
    {
      best = { current.vertices, it, deviation, inverted };
      sinceBest = 0;
    }
    else
      ++sinceBest;
  }
  return best;
}

} // namespace pillow
