#include "analysis/BoundaryDistance.h"

#include "layout/PillowLayout.h"
#include "mesh/BoundarySurface.h"
#include "mesh/SurfaceDistance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <tuple>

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
// result never exceeds the start's distance. st ends as the parameters of the point reached.
// It stops once a step would shorten the distance d by less than about tolerance·d (the
// linearization's |J step|^2 / 2d; 0: only when no step shortens it).
double projectedDistance(const BSplineSurface& s, const Eigen::Vector3d& p, Eigen::Vector2d& st,
  int steps, double tolerance)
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
    if ((J * step).squaredNorm() <= 2 * tolerance * best * best)
      break;
    bool improved = false;
    for (int halving = 0; halving < 20 && !improved; ++halving, step *= 0.5)
    {
      const Eigen::Vector2d trial = (st + step).cwiseMax(lo).cwiseMin(hi);
      if (trial == st) // clamped back to where it is (at the border, the step leading out)
        break;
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

// Gauss–Newton steps of the per-stage bound (CubeFaces::bound), from the vertex's own
// parameters, near the foot point, and the relative shortening not worth a step. The vertex's
// own parameters start close, so a few surface evaluations a vertex reach the maximum that many
// more steps would; without the tolerance, the last, failing steps keep halving for nothing
// (MEASUREMENTS.md, boundary-distance).
constexpr int kBoundSteps = 10;
constexpr double kBoundTolerance = 1e-9;

// The solids' outer boundary as the six faces of the parameter cube, face f = 2·axis + side
// (side 1: the face at 1): its surface and the cube axes its two parameters run along.
struct CubeFaces
{
  std::array<BSplineSurface, 6> surface;
  std::array<std::array<int, 2>, 6> axes;

  // An upper bound of the distance of x to the solids' boundary from the point of face f at the
  // cube point p (on f): the distance to the foot point projectedDistance reaches from there,
  // never farther than the start. Should the foot end on f's border, the faces through that
  // border point are searched from it too, as the closest point may lie across the edge (the
  // cube's corners, whose parameters sit on three faces' corners, would be stuck there).
  double bound(const Eigen::Vector3d& x, const Eigen::Vector3d& p, int f) const
  {
    Eigen::Vector2d st(p[axes[f][0]], p[axes[f][1]]);
    double d = projectedDistance(surface[f], x, st, kBoundSteps, kBoundTolerance);
    Eigen::Vector3d q = p;
    q[axes[f][0]] = st[0];
    q[axes[f][1]] = st[1];
    for (int g = 0; g < 6; ++g)
      if (g != f && q[g / 2] == g % 2)
      {
        Eigen::Vector2d sg(q[axes[g][0]], q[axes[g][1]]);
        d = std::min(d, projectedDistance(surface[g], x, sg, kBoundSteps, kBoundTolerance));
      }
    return d;
  }
};

// An input's boundary triangles with, per vertex, an upper bound of its distance to the solids'
// boundary (CubeFaces::bound): from the point at the vertex's own parameters, H(u_i), a few
// steps suffice where the fitted boundary has slid tangentially against the parameters, which
// is what makes ‖H(u_i) − V_i‖ loose. Only the faces u_i lies on are searched, not all of them
// from their nearest samples as distancesToBoundary does (seconds per stage on 10^5 vertices).
struct ParameterBoundedSurface
{
  std::vector<Eigen::Vector3d> vertices;
  std::vector<double> bounds;
  std::vector<std::array<int, 3>> triangles;
  std::vector<std::pair<int, int>> origin; // per vertex: (mesh index in add order, its vertex there)
  std::vector<Eigen::Index> meshSizes;     // per mesh added, its vertex count

  // The triangles (vertex ids of mesh) of a mesh; bound(v, x) is the upper bound of its vertex v
  // at position x.
  template <typename Bound>
  void add(const TetMesh& mesh, const std::vector<std::array<int, 3>>& meshTriangles, Bound&& bound)
  {
    const int m = static_cast<int>(meshSizes.size());
    meshSizes.push_back(mesh.vertices.rows());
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
          bounds.push_back(bound(v, vertices.back()));
          origin.push_back({ m, v });
        }
        tri[k] = id[v];
      }
      triangles.push_back(tri);
    }
  }

  // With vertexDistance, also the mesh side per vertex of each mesh added, NaN at vertices off
  // the triangles.
  TwoSidedDistance measure(const MultiPatch& mp, std::vector<Eigen::VectorXd>* vertexDistance = nullptr) const
  {
    TriMesh surface;
    surface.vertices.resize(static_cast<Eigen::Index>(vertices.size()), 3);
    for (size_t i = 0; i < vertices.size(); ++i)
      surface.vertices.row(static_cast<Eigen::Index>(i)) = vertices[i].transpose();
    surface.triangles.resize(static_cast<Eigen::Index>(triangles.size()), 3);
    for (size_t t = 0; t < triangles.size(); ++t)
      surface.triangles.row(static_cast<Eigen::Index>(t)) << triangles[t][0], triangles[t][1], triangles[t][2];
    const Eigen::VectorXd meshToSolid = leastOverCopies(tightenLargest(mp, surface.vertices));
    if (vertexDistance)
    {
      vertexDistance->clear();
      for (Eigen::Index n : meshSizes)
        vertexDistance->push_back(Eigen::VectorXd::Constant(n, std::numeric_limits<double>::quiet_NaN()));
      for (size_t i = 0; i < origin.size(); ++i)
        (*vertexDistance)[origin[i].first][origin[i].second] = meshToSolid[static_cast<Eigen::Index>(i)];
    }
    return twoSidedBoundaryDistance(mp, surface, meshToSolid);
  }

  // A point on a block edge is a vertex of two or three blocks' meshes, each copy bounded from
  // its own block's face: every copy gets the least of them (still an upper bound, and the
  // max unchanged, as tightenLargest leaves no bound above the largest distance).
  Eigen::VectorXd leastOverCopies(Eigen::VectorXd d) const
  {
    std::vector<Eigen::Index> order(vertices.size());
    std::iota(order.begin(), order.end(), Eigen::Index(0));
    auto key = [&](Eigen::Index i) {
      const Eigen::Vector3d& x = vertices[static_cast<size_t>(i)];
      return std::make_tuple(x[0], x[1], x[2]);
    };
    std::sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) { return key(a) < key(b); });
    for (size_t i = 0; i < order.size();)
    {
      size_t j = i;
      double least = d[order[i]];
      while (j < order.size() && key(order[j]) == key(order[i]))
        least = std::min(least, d[order[j++]]);
      for (; i < j; ++i)
        d[order[i]] = least;
    }
    return d;
  }

  // The bounds are loose where the fitted boundary slid far along the surface against the
  // parameters, as parameter correction makes it do. The largest are replaced by the distance
  // (distancesToBoundary), in doubling batches, until no bound left exceeds the largest
  // distance found: the max is then the distance's, at the cost of a few hundred vertices.
  Eigen::VectorXd tightenLargest(const MultiPatch& mp, const Eigen::MatrixX3d& points) const
  {
    Eigen::VectorXd out = Eigen::Map<const Eigen::VectorXd>(bounds.data(), static_cast<Eigen::Index>(bounds.size()));
    std::vector<Eigen::Index> order(static_cast<size_t>(out.size()));
    std::iota(order.begin(), order.end(), Eigen::Index(0));
    std::stable_sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) { return out[a] > out[b]; });
    double exactMax = 0;
    size_t done = 0;
    for (size_t batch = 64; done < order.size() && out[order[done]] > exactMax; batch *= 2)
    {
      const size_t n = std::min(batch, order.size() - done);
      Eigen::MatrixX3d p(static_cast<Eigen::Index>(n), 3);
      for (size_t k = 0; k < n; ++k)
        p.row(static_cast<Eigen::Index>(k)) = points.row(order[done + k]);
      const Eigen::VectorXd d = distancesToBoundary(mp, p);
      for (size_t k = 0; k < n; ++k)
      {
        double& o = out[order[done + k]];
        o = std::min(o, d[static_cast<Eigen::Index>(k)]);
        exactMax = std::max(exactMax, o);
      }
      done += n;
    }
    return out;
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
      {
        Eigen::Vector2d st = faces[f].params.row(nearest[f]).transpose();
        out[i] = std::min(out[i], projectedDistance(faces[f].surface, p.transpose(), st, options.newtonSteps, 0));
      }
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
  const Eigen::MatrixX3d samples = boundarySamples(mp);
  const Eigen::VectorXd solidToMesh = SurfaceDistance(surface).distances(samples);
  const FitError solidSide = relativeFitError(solidToMesh, surface.vertices);
  TwoSidedDistance d;
  d.meshToSolidMax = relativeFitError(meshToSolid, surface.vertices).maxRel;
  d.solidToMeshMax = solidSide.maxRel;
  d.solidToMeshRms = solidSide.rmsRel;
  Eigen::Index far = 0;
  if (meshToSolid.size() > 0 && meshToSolid.size() == surface.vertices.rows())
  {
    meshToSolid.maxCoeff(&far);
    d.meshToSolidAt = surface.vertices.row(far).transpose();
  }
  if (solidToMesh.size() > 0)
  {
    solidToMesh.maxCoeff(&far);
    d.solidToMeshAt = samples.row(far).transpose();
  }
  return d;
}

TwoSidedDistance pillowBoundaryDistance(const MultiPatch& mp, const PillowPartitionResult& partition,
  std::vector<Eigen::VectorXd>* vertexDistance)
{
  // Frustum b's outer face is the solid's side w = 0 (front, 5) on cube face b - 1, its (a, b)
  // the cube's coordinates along frustumFaceAxes (PillowLayout.h).
  CubeFaces faces;
  for (int b = 1; b < kPillowBlocks; ++b)
  {
    faces.surface[b - 1] = boundarySurface(mp.patches[b], 5);
    faces.axes[b - 1] = frustumFaceAxes(b);
  }
  ParameterBoundedSurface outer;
  for (int b = 1; b < kPillowBlocks; ++b)
  {
    // Block coordinates are exactly 0 on a block face (PillowPartition.h): a boundary face of
    // the block with c = 0 at its three corners lies in the frustum's outer face.
    const PillowSubVolume& block = partition.blocks[b];
    outer.add(block.mesh, boundaryFacesWhere(block.mesh, [&](int v) { return block.blockCoords(v, 2) == 0.0; }),
      [&](int v, const Eigen::Vector3d& x) {
        return faces.bound(x, blockToCube(b, block.blockCoords.row(v).transpose()), b - 1);
      });
  }
  const TwoSidedDistance d = outer.measure(mp, vertexDistance);
  if (vertexDistance) // the core block has no outer face
    vertexDistance->insert(vertexDistance->begin(),
      Eigen::VectorXd::Constant(partition.blocks[0].mesh.vertices.rows(), std::numeric_limits<double>::quiet_NaN()));
  return d;
}

TwoSidedDistance singleBoundaryDistance(const MultiPatch& mp, const TetMesh& mesh,
  const Eigen::MatrixX3d& cubeCoords)
{
  // Cube face f is the solid's side f + 1, parameterized by the two other axes in order.
  CubeFaces faces;
  for (int f = 0; f < 6; ++f)
  {
    faces.surface[f] = boundarySurface(mp.patches[0], f + 1);
    faces.axes[f] = f / 2 == 0 ? std::array<int, 2>{ 1, 2 } : f / 2 == 1 ? std::array<int, 2>{ 0, 2 } : std::array<int, 2>{ 0, 1 };
  }
  ParameterBoundedSurface outer;
  outer.add(mesh, boundaryFacesWhere(mesh, [](int) { return true; }), [&](int v, const Eigen::Vector3d& x) {
    // The cube face the vertex's parameters lie on (the nearest, should they miss the boundary).
    Eigen::Vector3d p = cubeCoords.row(v).transpose().cwiseMax(0.0).cwiseMin(1.0);
    Eigen::Index axis;
    (p.array() - 0.5).abs().maxCoeff(&axis);
    const int side = p[axis] > 0.5 ? 1 : 0;
    p[axis] = side;
    return faces.bound(x, p, 2 * static_cast<int>(axis) + side);
  });
  return outer.measure(mp);
}

} // namespace pillow
