#include "BoundaryDistance.h"

#include "BoundarySurface.h"
#include "PillowLayout.h"
#include "SurfaceDistance.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pillow
{

namespace
{

struct FaceSamples
{
  BSplineSurface surface;
  Eigen::MatrixX3d points;
  Eigen::MatrixX2d params;
  double spacing = 0; // largest distance between neighbouring samples
};

// Parameters of an n-per-element sampling of one direction (element breaks included).
std::vector<double> sampleParameters(const KnotVector& kv, int n)
{
  const std::vector<double> br = kv.breaks();
  std::vector<double> out;
  for (size_t e = 0; e + 1 < br.size(); ++e)
    for (int i = 0; i < n; ++i)
      out.push_back(br[e] + (br[e + 1] - br[e]) * i / n);
  out.push_back(br.back());
  return out;
}

FaceSamples sampleFace(BSplineSurface surface, const BoundaryDistanceOptions& options)
{
  FaceSamples f;
  std::array<std::vector<double>, 2> t;
  for (int d = 0; d < 2; ++d)
  {
    // Coarser per element on fine grids, so a face costs at most maxSamplesPerDirection^2.
    const int elements = static_cast<int>(surface.basis[d].breaks().size()) - 1;
    const int n = std::clamp(options.maxSamplesPerDirection / std::max(1, elements), 2,
      options.samplesPerElement);
    t[d] = sampleParameters(surface.basis[d], n);
  }
  const Eigen::Index nu = static_cast<Eigen::Index>(t[0].size()), nv = static_cast<Eigen::Index>(t[1].size());
  f.points.resize(nu * nv, 3);
  f.params.resize(nu * nv, 2);
  for (Eigen::Index j = 0; j < nv; ++j)
    for (Eigen::Index i = 0; i < nu; ++i)
    {
      f.params.row(i + nu * j) << t[0][i], t[1][j];
      f.points.row(i + nu * j) = evaluateSurface(surface, t[0][i], t[1][j]).row(0);
    }
  for (Eigen::Index j = 0; j < nv; ++j)
    for (Eigen::Index i = 0; i < nu; ++i)
    {
      const Eigen::RowVector3d p = f.points.row(i + nu * j);
      if (i + 1 < nu)
        f.spacing = std::max(f.spacing, (f.points.row(i + 1 + nu * j) - p).norm());
      if (j + 1 < nv)
        f.spacing = std::max(f.spacing, (f.points.row(i + nu * (j + 1)) - p).norm());
    }
  f.surface = std::move(surface);
  return f;
}

// Distance from p to the face, from the start parameters st: Gauss–Newton on |S(st) - p|^2
// clamped to the parameter box; a step is kept only when it brings S closer to p, so the
// result never exceeds the start's distance.
double projectedDistance(const BSplineSurface& s, const Eigen::Vector3d& p, Eigen::Vector2d st,
  int steps)
{
  const Eigen::Vector2d lo(s.basis[0].front(), s.basis[1].front());
  const Eigen::Vector2d hi(s.basis[0].back(), s.basis[1].back());
  Eigen::Matrix3d e = evaluateSurface(s, st[0], st[1]);
  double best = (e.row(0).transpose() - p).norm();
  for (int it = 0; it < steps && best > 0; ++it)
  {
    Eigen::Matrix<double, 3, 2> J;
    J << e.row(1).transpose(), e.row(2).transpose();
    const Eigen::Vector3d r = e.row(0).transpose() - p;
    const Eigen::Matrix2d A = J.transpose() * J;
    if (!(std::abs(A.determinant()) > 0))
      break;
    Eigen::Vector2d step = A.inverse() * (-J.transpose() * r);
    bool improved = false;
    for (int halving = 0; halving < 20 && !improved; ++halving, step *= 0.5)
    {
      const Eigen::Vector2d trial = (st + step).cwiseMax(lo).cwiseMin(hi);
      const Eigen::Matrix3d et = evaluateSurface(s, trial[0], trial[1]);
      const double d = (et.row(0).transpose() - p).norm();
      if (d < best)
      {
        improved = true;
        best = d;
        st = trial;
        e = et;
      }
    }
    if (!improved)
      break;
  }
  return best;
}

// The boundary faces of `mesh` (faces of one tet only) whose three corners v all have
// onSurface(v). Only those faces are sorted to pair the shared ones, not all four of every tet
// as boundaryOfTetMesh does: this runs after every fitting stage, on 10^5 tets and more.
template <typename OnSurface>
std::vector<std::array<int, 3>> boundaryFacesWhere(const TetMesh& mesh, OnSurface&& onSurface)
{
  std::vector<std::array<int, 3>> faces;
  for (Eigen::Index t = 0; t < mesh.tets.rows(); ++t)
    for (const int* f : kTetFaces)
    {
      std::array<int, 3> face{ mesh.tets(t, f[0]), mesh.tets(t, f[1]), mesh.tets(t, f[2]) };
      if (onSurface(face[0]) && onSurface(face[1]) && onSurface(face[2]))
      {
        std::sort(face.begin(), face.end());
        faces.push_back(face);
      }
    }
  std::sort(faces.begin(), faces.end());
  std::vector<std::array<int, 3>> once;
  for (size_t i = 0; i < faces.size();)
  {
    size_t j = i + 1;
    while (j < faces.size() && faces[j] == faces[i])
      ++j;
    if (j == i + 1)
      once.push_back(faces[i]);
    i = j;
  }
  return once;
}

// An input's boundary triangles with, per vertex, ‖H(u_i) − V_i‖: the distance of the vertex to
// the point of the solids' boundary at its parameters, an upper bound of its distance to that
// boundary (no projection: every run measures it, a Newton projection per vertex costs seconds).
struct ParameterBoundedSurface
{
  std::vector<Eigen::Vector3d> vertices;
  std::vector<double> bounds;
  std::vector<std::array<int, 3>> triangles;

  // The triangles (vertex ids of mesh) of a mesh; image(v) is the solid point of its vertex v.
  template <typename Image>
  void add(const TetMesh& mesh, const std::vector<std::array<int, 3>>& meshTriangles, Image&& image)
  {
    std::vector<int> id(static_cast<size_t>(mesh.vertices.rows()), -1);
    for (const std::array<int, 3>& t : meshTriangles)
    {
      std::array<int, 3> tri;
      for (int k = 0; k < 3; ++k)
      {
        const int v = t[k];
        if (id[v] < 0)
        {
          id[v] = static_cast<int>(vertices.size());
          vertices.push_back(mesh.vertices.row(v).transpose());
          bounds.push_back((image(v) - vertices.back()).norm());
        }
        tri[k] = id[v];
      }
      triangles.push_back(tri);
    }
  }

  TwoSidedDistance measure(const MultiPatch& mp) const
  {
    TriMesh surface;
    surface.vertices.resize(static_cast<Eigen::Index>(vertices.size()), 3);
    for (size_t i = 0; i < vertices.size(); ++i)
      surface.vertices.row(static_cast<Eigen::Index>(i)) = vertices[i].transpose();
    surface.triangles.resize(static_cast<Eigen::Index>(triangles.size()), 3);
    for (size_t t = 0; t < triangles.size(); ++t)
      surface.triangles.row(static_cast<Eigen::Index>(t)) << triangles[t][0], triangles[t][1], triangles[t][2];
    return twoSidedBoundaryDistance(mp, surface,
      Eigen::Map<const Eigen::VectorXd>(bounds.data(), static_cast<Eigen::Index>(bounds.size())));
  }
};

} // namespace

Eigen::VectorXd distancesToBoundary(const MultiPatch& mp, const Eigen::MatrixX3d& points,
  const BoundaryDistanceOptions& options)
{
  std::vector<FaceSamples> faces;
  for (const PatchSide& side : mp.boundaries)
    faces.push_back(sampleFace(boundarySurface(mp.patches[side.patch], side.side), options));
  Eigen::VectorXd out = Eigen::VectorXd::Constant(points.rows(), std::numeric_limits<double>::infinity());
  std::vector<Eigen::Index> nearest(faces.size());
  std::vector<double> sampleDistance(faces.size());
  for (Eigen::Index i = 0; i < points.rows(); ++i)
  {
    const Eigen::RowVector3d p = points.row(i);
    double closest = std::numeric_limits<double>::infinity();
    for (size_t f = 0; f < faces.size(); ++f)
    {
      sampleDistance[f] = std::sqrt((faces[f].points.rowwise() - p).rowwise().squaredNorm().minCoeff(&nearest[f]));
      closest = std::min(closest, sampleDistance[f]);
    }
    // Every point of a face is within two sample spacings of one of its samples, so a face
    // whose nearest sample is farther than that beyond the closest one cannot hold the
    // closest point.
    for (size_t f = 0; f < faces.size(); ++f)
      if (sampleDistance[f] - 2 * faces[f].spacing <= closest)
        out[i] = std::min(out[i], projectedDistance(faces[f].surface, p.transpose(),
          faces[f].params.row(nearest[f]).transpose(), options.newtonSteps));
  }
  return out;
}

FitError boundaryFittingError(const MultiPatch& mp, const Eigen::MatrixX3d& points,
  const BoundaryDistanceOptions& options)
{
  return relativeFitError(distancesToBoundary(mp, points, options), points);
}

Eigen::MatrixX3d boundarySamples(const MultiPatch& mp, int samplesPerElement)
{
  BoundaryDistanceOptions sampling;
  sampling.samplesPerElement = samplesPerElement;
  sampling.maxSamplesPerDirection = std::numeric_limits<int>::max(); // every face at full density
  std::vector<Eigen::MatrixX3d> faces;
  Eigen::Index n = 0;
  for (const PatchSide& side : mp.boundaries)
  {
    faces.push_back(sampleFace(boundarySurface(mp.patches[side.patch], side.side), sampling).points);
    n += faces.back().rows();
  }
  Eigen::MatrixX3d out(n, 3);
  n = 0;
  for (const Eigen::MatrixX3d& f : faces)
  {
    out.middleRows(n, f.rows()) = f;
    n += f.rows();
  }
  return out;
}

TwoSidedDistance twoSidedBoundaryDistance(const MultiPatch& mp, const TriMesh& surface,
  const Eigen::VectorXd& meshToSolid)
{
  // Both sides over the input's diagonal: relativeFitError divides by the diagonal of the
  // points it is given, here always the surface's vertices.
  const FitError solidSide =
    relativeFitError(SurfaceDistance(surface).distances(boundarySamples(mp)), surface.vertices);
  TwoSidedDistance d;
  d.meshToSolidMax = relativeFitError(meshToSolid, surface.vertices).maxRel;
  d.solidToMeshMax = solidSide.maxRel;
  d.solidToMeshRms = solidSide.rmsRel;
  return d;
}

TwoSidedDistance pillowBoundaryDistance(const MultiPatch& mp, const PillowPartitionResult& partition)
{
  ParameterBoundedSurface outer;
  for (int b = 1; b < kPillowBlocks; ++b)
  {
    // Block coordinates are exactly 0 on a block face (PillowPartition.h): a boundary face of
    // the block with c = 0 at its three corners lies in the frustum's outer face.
    const PillowSubVolume& block = partition.blocks[b];
    outer.add(block.mesh, boundaryFacesWhere(block.mesh, [&](int v) { return block.blockCoords(v, 2) == 0.0; }),
      [&](int v) { return evaluateSolid(mp.patches[b], block.blockCoords.row(v).transpose(), 0).x; });
  }
  return outer.measure(mp);
}

TwoSidedDistance singleBoundaryDistance(const MultiPatch& mp, const TetMesh& mesh,
  const Eigen::MatrixX3d& cubeCoords)
{
  ParameterBoundedSurface outer;
  outer.add(mesh, boundaryFacesWhere(mesh, [](int) { return true; }), [&](int v) {
    const Eigen::Vector3d u = cubeCoords.row(v).transpose();
    return evaluateSolid(mp.patches[0], u.cwiseMax(0.0).cwiseMin(1.0), 0).x;
  });
  return outer.measure(mp);
}

} // namespace pillow
