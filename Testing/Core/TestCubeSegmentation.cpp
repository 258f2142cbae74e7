// Boundary segmentation into six cube-like patches (paper §2 input): exact labels, corners and
// edge chains on a box; valid segmentations (accepted by segmentationFromLabels) on procedural
// blobs, bent and dumbbell shapes and on every test model; the label checks' messages.
#include "mesh/BoundarySurface.h"
#include "segmentation/ChainStraightening.h"
#include "segmentation/CubeSegmentation.h"
#include "segmentation/PrincipalFrame.h"
#include "segmentation/SegmentationFromLabels.h"
#include "TestMeshes.h"
#include "TestSurfaces.h"
#include "TestVtuReader.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

using namespace pillow;

namespace
{

// The boundary of the n×n×n tet grid of the unit cube, scaled to a box of the given sizes.
TriMesh boxSurface(int n, const Eigen::Vector3d& size)
{
  TriMesh s = boundaryOfTetMesh(test::unitCubeTetMesh(n)).surface;
  s.vertices = s.vertices * size.asDiagonal();
  return s;
}

using testsurfaces::icosphere;

double enclosedVolume(const TriMesh& s)
{
  double vol = 0;
  for (Eigen::Index t = 0; t < s.triangles.rows(); ++t)
    vol += s.vertices.row(s.triangles(t, 0)).dot(
             s.vertices.row(s.triangles(t, 1)).cross(s.vertices.row(s.triangles(t, 2)))) / 6.0;
  return vol;
}

// Reverses every triangle when the surface is oriented inward.
void orientOutward(TriMesh& s)
{
  if (enclosedVolume(s) < 0)
    s.triangles.col(1).swap(s.triangles.col(2));
}

template <class Map>
TriMesh mapped(TriMesh s, Map map)
{
  for (Eigen::Index v = 0; v < s.vertices.rows(); ++v)
    s.vertices.row(v) = map(Eigen::Vector3d(s.vertices.row(v).transpose())).transpose();
  orientOutward(s);
  return s;
}

TriMesh ellipsoid() { return mapped(icosphere(4), [](Eigen::Vector3d p) { return Eigen::Vector3d(3 * p.x(), 2 * p.y(), 1.2 * p.z()); }); }

// A tube of length 8 and radius 0.7, bent into a half circle of radius 3 (a banana).
TriMesh banana()
{
  return mapped(icosphere(4), [](Eigen::Vector3d p) {
    const double x = 4 * p.x(), y = 0.7 * p.y(), z = 0.7 * p.z();
    const double angle = x / 3.0;
    return Eigen::Vector3d((3 + y) * std::sin(angle), (3 + y) * std::cos(angle), z);
  });
}

// Two bulbs of radius ~1 joined by a neck of radius 0.25.
TriMesh dumbbell()
{
  return mapped(icosphere(4), [](Eigen::Vector3d p) {
    const double f = 0.25 + 2.5 * p.x() * p.x();
    return Eigen::Vector3d(2 * p.x(), f * p.y(), f * p.z());
  });
}

// Unit sphere with 5% radial noise (deterministic linear congruential generator).
TriMesh noisySphere()
{
  std::uint64_t state = 12345;
  return mapped(icosphere(4), [&](Eigen::Vector3d p) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    const double u = static_cast<double>(state >> 11) / 9007199254740992.0;
    return Eigen::Vector3d((1 + 0.05 * (2 * u - 1)) * p);
  });
}

// A tube of length 12 and radius 0.6 bent through 270 degrees (a C close to a ring).
TriMesh cShape()
{
  return mapped(icosphere(4), [](Eigen::Vector3d p) {
    const double angle = 2.36 * p.x(), r = 2.6 + 0.6 * p.y();
    return Eigen::Vector3d(r * std::sin(angle), r * std::cos(angle), 0.6 * p.z());
  });
}

// A rod 15 times longer than wide.
TriMesh rod() { return mapped(icosphere(4), [](Eigen::Vector3d p) { return Eigen::Vector3d(7.5 * p.x(), 0.5 * p.y(), 0.5 * p.z()); }); }

// A star-shaped blob with six bumps (radius 1 + 0.35 x y z-ish harmonics).
TriMesh lumpy()
{
  return mapped(icosphere(4), [](Eigen::Vector3d p) {
    return Eigen::Vector3d((1 + 0.35 * std::sin(3 * p.x()) * std::cos(3 * p.y()) + 0.3 * p.z() * p.z() * p.x()) * p);
  });
}

TriMesh fromLists(const std::vector<double>& xyz, const std::vector<int>& tri)
{
  TriMesh s;
  s.vertices = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>(
    xyz.data(), static_cast<Eigen::Index>(xyz.size() / 3), 3);
  s.triangles = Eigen::Map<const Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>>(
    tri.data(), static_cast<Eigen::Index>(tri.size() / 3), 3);
  orientOutward(s);
  return s;
}

// The models' binary little-endian PLY: float x y z, faces as uchar count + int indices.
TriMesh readPly(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::string line;
  long nv = 0, nf = 0;
  while (std::getline(in, line) && line != "end_header")
  {
    std::istringstream ls(line);
    std::string word, element;
    ls >> word >> element;
    if (word == "element")
      (element == "vertex" ? nv : nf) = std::stol(line.substr(line.rfind(' ') + 1));
  }
  std::vector<double> xyz(3 * nv);
  for (long i = 0; i < 3 * nv; ++i)
  {
    float x;
    in.read(reinterpret_cast<char*>(&x), 4);
    xyz[i] = x;
  }
  std::vector<int> tri(3 * nf);
  for (long f = 0; f < nf; ++f)
  {
    unsigned char n;
    in.read(reinterpret_cast<char*>(&n), 1);
    in.read(reinterpret_cast<char*>(&tri[3 * f]), 12);
  }
  return fromLists(xyz, tri);
}

// Wavefront OBJ: "v x y z" and triangular "f a[/..] b[/..] c[/..]" (1-based).
TriMesh readObj(const std::string& path)
{
  std::ifstream in(path);
  std::string line;
  std::vector<double> xyz;
  std::vector<int> tri;
  while (std::getline(in, line))
  {
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "v")
      for (int c = 0; c < 3; ++c)
      {
        double x;
        ls >> x;
        xyz.push_back(x);
      }
    else if (tag == "f")
      for (int c = 0; c < 3; ++c)
      {
        std::string corner;
        ls >> corner;
        tri.push_back(std::stoi(corner) - 1);
      }
  }
  return fromLists(xyz, tri);
}

// A segmentation is valid when the label check accepts its labels and reproduces it.
void expectValid(const TriMesh& s, const CubeSegmentation& seg)
{
  CubeSegmentation again;
  ASSERT_NO_THROW(again = segmentationFromLabels(s, seg.patchOfTriangle));
  EXPECT_EQ(again.cornerVertex, seg.cornerVertex);
  EXPECT_EQ(again.edgeChain, seg.edgeChain);
  const auto edges = cubeEdgeCorners();
  for (int e = 0; e < 12; ++e)
  {
    EXPECT_EQ(seg.edgeChain[e].front(), seg.cornerVertex[edges[e][0]]);
    EXPECT_EQ(seg.edgeChain[e].back(), seg.cornerVertex[edges[e][1]]);
  }
}

CubeSegmentation segmentAndReport(const std::string& name, const TriMesh& s,
  const SegmentationOptions& options = {})
{
  const auto start = std::chrono::steady_clock::now();
  CubeSegmentation seg = segmentBoundary(s, options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "[segment] " << name << ": " << s.triangles.rows() << " triangles, " << seg.method << ", "
            << seconds << " s, widest corner angles";
  for (const CornerSectors& c : cornerSectors(s, surfaceTopology(s), seg))
    std::cout << " " << std::lround(c.widest());
  std::cout << "\n";
  return seg;
}

Eigen::Vector3d centroid(const TriMesh& s, int t)
{
  return (s.vertices.row(s.triangles(t, 0)) + s.vertices.row(s.triangles(t, 1)) +
           s.vertices.row(s.triangles(t, 2))).transpose() / 3.0;
}

// Expected patch of a box triangle: the face its centroid lies on.
int boxFace(const TriMesh& s, int t, const Eigen::Vector3d& size)
{
  const Eigen::Vector3d c = centroid(s, t);
  for (int d = 0; d < 3; ++d)
  {
    if (std::abs(c(d)) < 1e-12)
      return 2 * d;
    if (std::abs(c(d) - size(d)) < 1e-12)
      return 2 * d + 1;
  }
  return -1;
}

void expectBoxSegmentation(const Eigen::Vector3d& size)
{
  const int n = 4;
  const TriMesh s = boxSurface(n, size);
  const CubeSegmentation seg = segmentBoundary(s);
  EXPECT_EQ(seg.method, "normals");
  for (int t = 0; t < s.triangles.rows(); ++t)
    ASSERT_EQ(seg.patchOfTriangle[t], boxFace(s, t, size)) << "triangle " << t;
  for (int c = 0; c < 8; ++c)
  {
    const Eigen::Vector3d corner((c & 1) * size(0), ((c >> 1) & 1) * size(1), ((c >> 2) & 1) * size(2));
    EXPECT_NEAR((s.vertices.row(seg.cornerVertex[c]).transpose() - corner).norm(), 0.0, 1e-12) << "corner " << c;
  }
  const auto edges = cubeEdgeCorners();
  for (int e = 0; e < 12; ++e)
  {
    // n + 1 vertices along the box edge, in order, each on the segment between the corners.
    ASSERT_EQ(seg.edgeChain[e].size(), static_cast<size_t>(n + 1)) << "edge " << e;
    const Eigen::Vector3d a = s.vertices.row(seg.cornerVertex[edges[e][0]]);
    const Eigen::Vector3d b = s.vertices.row(seg.cornerVertex[edges[e][1]]);
    for (int i = 0; i <= n; ++i)
      EXPECT_NEAR((s.vertices.row(seg.edgeChain[e][i]).transpose() - (a + (b - a) * i / n)).norm(), 0.0, 1e-12);
  }
  expectValid(s, seg);
}

} // namespace

TEST(CubeSegmentation, CubeEdgesJoinCornersDifferingInOneCoordinate)
{
  const auto edges = cubeEdgeCorners();
  std::set<std::array<int, 2>> distinct(edges.begin(), edges.end());
  EXPECT_EQ(distinct.size(), 12u);
  for (const auto& e : edges)
  {
    EXPECT_LT(e[0], e[1]);
    EXPECT_EQ(__builtin_popcount(e[0] ^ e[1]), 1);
  }
}

TEST(CubeSegmentation, PrincipalFrameOfABoxIsItsAxes)
{
  const TriMesh s = boxSurface(3, { 2.0, 3.0, 1.0 });
  const PrincipalFrame f = principalFrame(s);
  EXPECT_NEAR((f.center - Eigen::Vector3d(1.0, 1.5, 0.5)).norm(), 0.0, 1e-12);
  // Longest side (y) first; a symmetric shape, so the signs follow the world axes, and the
  // third axis makes the frame right-handed: (y, x, -z).
  EXPECT_NEAR((f.axes.col(0) - Eigen::Vector3d(0, 1, 0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((f.axes.col(1) - Eigen::Vector3d(1, 0, 0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((f.axes.col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(f.axes.determinant(), 1.0, 1e-12);
}

TEST(CubeSegmentation, BoxGivesItsFacesCornersAndEdges)
{
  expectBoxSegmentation({ 3.0, 2.0, 1.0 }); // principal frame = world axes
  expectBoxSegmentation({ 1.0, 1.0, 1.0 }); // isotropic: the frame snaps to the world axes
}

TEST(CubeSegmentation, BlobsBentAndDumbbellShapesSegmentValidly)
{
  const std::vector<std::pair<std::string, TriMesh>> shapes = { { "ellipsoid", ellipsoid() },
    { "banana", banana() }, { "dumbbell", dumbbell() }, { "noisy sphere", noisySphere() },
    { "C shape", cShape() }, { "rod", rod() }, { "lumpy blob", lumpy() } };
  for (const auto& [name, s] : shapes)
  {
    SCOPED_TRACE(name);
    expectValid(s, segmentAndReport(name, s));
  }
  // Deterministic: the same labels again.
  const TriMesh c = cShape();
  EXPECT_EQ(segmentBoundary(c).patchOfTriangle, segmentBoundary(c).patchOfTriangle);
}

TEST(CubeSegmentation, CutGraphConstructionIsValidOnEveryShape)
{
  const SegmentationOptions cut{ SegmentationMethod::CutGraph };
  const std::vector<std::pair<std::string, TriMesh>> shapes = { { "box", boxSurface(6, { 3.0, 2.0, 1.0 }) },
    { "ellipsoid", ellipsoid() }, { "banana", banana() }, { "dumbbell", dumbbell() },
    { "noisy sphere", noisySphere() }, { "C shape", cShape() }, { "rod", rod() }, { "lumpy blob", lumpy() } };
  for (const auto& [name, s] : shapes)
  {
    SCOPED_TRACE(name);
    const CubeSegmentation seg = segmentAndReport(name + " (cut graph)", s, cut);
    EXPECT_EQ(seg.method, "cut-graph");
    expectValid(s, seg);
  }
}

TEST(CubeSegmentation, CandidatesStartWithSegmentBoundarysAndAreDistinct)
{
  const std::vector<std::pair<std::string, TriMesh>> shapes = { { "box", boxSurface(6, { 3.0, 2.0, 1.0 }) },
    { "dumbbell", dumbbell() }, { "C shape", cShape() } };
  for (const auto& [name, s] : shapes)
  {
    SCOPED_TRACE(name);
    const std::vector<CubeSegmentation> all = segmentationCandidates(s);
    ASSERT_FALSE(all.empty());
    const CubeSegmentation first = segmentBoundary(s);
    EXPECT_EQ(all[0].patchOfTriangle, first.patchOfTriangle);
    EXPECT_EQ(all[0].cornerVertex, first.cornerVertex);
    EXPECT_EQ(all[0].method, first.method);
    for (size_t a = 0; a < all.size(); ++a)
    {
      expectValid(s, all[a]);
      for (size_t b = 0; b < a; ++b)
        EXPECT_NE(all[a].patchOfTriangle, all[b].patchOfTriangle) << a << " repeats " << b;
    }
    // The cut-graph constructions come after the normal labellings: three axes, three cap sizes.
    EXPECT_GE(all.size(), 2u);
    EXPECT_LE(all.size(), 12u);
    EXPECT_EQ(all.back().method, "cut-graph");
  }
  // Cut graph only: every candidate is one.
  for (const CubeSegmentation& c : segmentationCandidates(dumbbell(), { SegmentationMethod::CutGraph }))
    EXPECT_EQ(c.method, "cut-graph");
}

TEST(CubeSegmentation, EveryModelSegmentsValidly)
{
  const std::string dir = std::string(PILLOW_SHARED_DIR) + "/data/models/";
  for (const std::string name : { "mannequin.ply", "moai.ply", "venus.ply", "igea.ply", "spot.obj", "blub.obj", "penguin.obj" })
  {
    SCOPED_TRACE(name);
    const TriMesh s = name.substr(name.size() - 3) == "ply" ? readPly(dir + name) : readObj(dir + name);
    ASSERT_GT(s.triangles.rows(), 1000);
    expectValid(s, segmentAndReport(name, s));
  }
  // The tet meshes: their boundary surfaces (7234 and 452 vertices in all, per the README).
  for (const auto& [name, vertices] : { std::make_pair("hand.vtu", 7234), std::make_pair("octopus.vtu", 452) })
  {
    SCOPED_TRACE(name);
    const TetMesh mesh = test::readModelVtu(dir + name);
    ASSERT_EQ(mesh.vertices.rows(), vertices);
    const TriMesh s = boundaryOfTetMesh(mesh).surface;
    EXPECT_GT(enclosedVolume(s), 0.0);
    expectValid(s, segmentAndReport(name, s));
  }
}

TEST(CubeSegmentation, RejectsSurfacesThatAreNotSpheres)
{
  // A torus (genus 1): a 12×8 grid of quads on the torus, two triangles each.
  TriMesh torus;
  const int nu = 12, nv = 8;
  torus.vertices.resize(nu * nv, 3);
  torus.triangles.resize(2 * nu * nv, 3);
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j)
    {
      const double u = 2 * M_PI * i / nu, v = 2 * M_PI * j / nv;
      torus.vertices.row(i * nv + j) << (2 + std::cos(v)) * std::cos(u), (2 + std::cos(v)) * std::sin(u), std::sin(v);
      const int a = i * nv + j, b = ((i + 1) % nu) * nv + j, c = ((i + 1) % nu) * nv + (j + 1) % nv,
                d = i * nv + (j + 1) % nv;
      torus.triangles.row(2 * a) << a, b, c;
      torus.triangles.row(2 * a + 1) << a, c, d;
    }
  try
  {
    segmentBoundary(torus);
    ADD_FAILURE() << "a torus was segmented";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_EQ(std::string(e.what()), "the surface is not a sphere (V - E + F = 0, expected 2)");
  }
  TriMesh inward = boxSurface(2, { 1.0, 1.0, 1.0 });
  inward.triangles.col(1).swap(inward.triangles.col(2));
  try
  {
    segmentBoundary(inward);
    ADD_FAILURE() << "an inward surface was segmented";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_EQ(std::string(e.what()), "the surface is oriented inward (its enclosed volume is not positive)");
  }
  // An open surface: the box without one triangle.
  TriMesh open = boxSurface(2, { 1.0, 1.0, 1.0 });
  open.triangles.conservativeResize(open.triangles.rows() - 1, 3);
  EXPECT_THROW(segmentBoundary(open), std::runtime_error);
}

TEST(CubeSegmentation, LabelChecksNameTheProblem)
{
  const Eigen::Vector3d size(3.0, 2.0, 1.0);
  const TriMesh s = boxSurface(4, size);
  std::vector<int> labels(s.triangles.rows());
  for (int t = 0; t < s.triangles.rows(); ++t)
    labels[t] = boxFace(s, t, size);
  EXPECT_EQ(segmentationFromLabels(s, labels).method, "labels");

  const auto message = [&](const std::vector<int>& l) {
    try
    {
      segmentationFromLabels(s, l);
    }
    catch (const std::runtime_error& e)
    {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  // Mirror: swap -X and +X.
  std::vector<int> mirrored = labels;
  for (int& l : mirrored)
    l = l < 2 ? 1 - l : l;
  EXPECT_EQ(message(mirrored), "labels are mirrored (left-handed)");
  // An island: one +Z triangle away from the border of +Z (no vertex on it) labelled -Y.
  int inner = -1;
  for (int t = 0; t < s.triangles.rows() && inner < 0; ++t)
  {
    const Eigen::Vector3d c = centroid(s, t);
    if (labels[t] == 5 && std::abs(c.x() - 1.5) < 0.5 && std::abs(c.y() - 1.0) < 0.4)
      inner = t;
  }
  ASSERT_GE(inner, 0);
  std::vector<int> island = labels;
  island[inner] = 2;
  EXPECT_EQ(message(island), "patch 2 has 2 components");
  std::vector<int> wrongCount(labels);
  wrongCount.pop_back();
  EXPECT_EQ(message(wrongCount), "PatchId has 191 values, expected one per boundary triangle (192)");
  std::vector<int> outOfRange(labels);
  outOfRange[7] = 6;
  EXPECT_EQ(message(outOfRange), "PatchId 6 at triangle 7 is not a patch id 0..5");
  const auto relabelled = [&](int from, int to, auto where) {
    std::vector<int> l(labels);
    for (int t = 0; t < s.triangles.rows(); ++t)
      if (labels[t] == from && where(centroid(s, t)))
        l[t] = to;
    return l;
  };
  // +X grown along the whole -Y/-Z edge (the row of -Z cells at y < 0.5) reaches -X.
  EXPECT_EQ(message(relabelled(4, 1, [](const Eigen::Vector3d& c) { return c.y() < 0.5; })),
    "patches 0 and 1 (-X, +X) touch");
  // -Z moved to one triangle inside +Z (its own cells given to -X): +Z becomes an annulus.
  std::vector<int> annulus = relabelled(4, 0, [](const Eigen::Vector3d&) { return true; });
  annulus[inner] = 4;
  EXPECT_EQ(message(annulus), "patch 5 is not a disk");
  EXPECT_EQ(message(std::vector<int>(labels.size(), 3)), "patch 0 (-X) is empty");
}

TEST(CubeSegmentation, StraighteningShortensTheChainsAndKeepsTheLayout)
{
  // The cut graph runs its cap boundaries along smooth loops (cap corners of 180°) and its side
  // curves wherever the cut fell: straightened, every chain is a shortest path inside its two
  // patches, no longer than before, and the labels still make six cube-like disks.
  const TriMesh s = ellipsoid();
  const SurfaceTopology topo = surfaceTopology(s);
  SegmentationOptions raw{ SegmentationMethod::CutGraph };
  raw.straighten = false;
  const CubeSegmentation before = segmentBoundary(s, raw);
  const CubeSegmentation after = straightenChains(s, topo, before);
  auto length = [&](const std::vector<int>& chain) {
    double l = 0;
    for (size_t i = 1; i < chain.size(); ++i)
      l += (s.vertices.row(chain[i]) - s.vertices.row(chain[i - 1])).norm();
    return l;
  };
  double total0 = 0, total1 = 0;
  for (int e = 0; e < 12; ++e)
  {
    total0 += length(before.edgeChain[e]);
    total1 += length(after.edgeChain[e]);
  }
  EXPECT_LT(total1, 0.95 * total0);
  expectValid(s, after);
  EXPECT_EQ(after.cornerVertex, before.cornerVertex); // corners stay where they were
  // A second straightening finds nothing shorter.
  const CubeSegmentation again = straightenChains(s, topo, after, 1);
  for (int e = 0; e < 12; ++e)
    EXPECT_NEAR(length(again.edgeChain[e]), length(after.edgeChain[e]), 1e-9 * length(after.edgeChain[e]));
}

namespace
{
// Labels of the sphere's triangles by the cube face their centroid, mapped by A, points to
// (largest |coordinate|): A = identity gives the cube's own layout, 120° at every corner.
std::vector<int> cubeProjectionLabels(const TriMesh& s, const Eigen::Matrix3d& A)
{
  std::vector<int> labels(s.triangles.rows());
  for (int t = 0; t < s.triangles.rows(); ++t)
  {
    const Eigen::Vector3d c = A * centroid(s, t);
    int axis = 0;
    c.cwiseAbs().maxCoeff(&axis);
    labels[t] = 2 * axis + (c(axis) > 0);
  }
  return labels;
}
} // namespace

TEST(CubeSegmentation, CornerSectorsOfTheCubeLayoutAreEven)
{
  // A box's corner: the three edges, seen along the corner's mean normal, 120° apart.
  const TriMesh box = boxSurface(6, Eigen::Vector3d(1, 1, 1));
  for (const CornerSectors& c : cornerSectors(box, surfaceTopology(box), segmentBoundary(box)))
    for (const double d : c.degrees)
      EXPECT_NEAR(d, 120.0, 1.0);
  // The sphere labelled by the cube's faces, curves straightened (great-circle arcs): the
  // same up to the mesh's resolution, and each corner's three patches counter-clockwise about
  // the outward normal sum to 360°.
  const TriMesh sphere = icosphere(5);
  const SurfaceTopology topo = surfaceTopology(sphere);
  const CubeSegmentation seg = straightenChains(sphere, topo,
    segmentationFromLabels(sphere, cubeProjectionLabels(sphere, Eigen::Matrix3d::Identity())));
  for (const CornerSectors& c : cornerSectors(sphere, topo, seg))
  {
    EXPECT_NEAR(c.degrees[0] + c.degrees[1] + c.degrees[2], 360.0, 1e-9);
    for (const double d : c.degrees)
      EXPECT_NEAR(d, 120.0, 8.0);
  }
}

TEST(CubeSegmentation, CornerRelocationEvensOutSkewedCorners)
{
  // Labels by a sheared cube projection: corners whose curves leave into one half-plane (a
  // patch angle over 150°). Relocation brings every corner to at most 150° and keeps six
  // cube-like disks; a cube layout already even is left as it is.
  const TriMesh sphere = icosphere(5);
  const SurfaceTopology topo = surfaceTopology(sphere);
  Eigen::Matrix3d shear;
  shear << 1, 0.9, 0, 0, 1, 0.6, 0, 0, 1;
  const CubeSegmentation skewed =
    straightenChains(sphere, topo, segmentationFromLabels(sphere, cubeProjectionLabels(sphere, shear)));
  double before = 0;
  for (const CornerSectors& c : cornerSectors(sphere, topo, skewed))
    before = std::max(before, c.widest());
  EXPECT_GT(before, 160.0);
  const CubeSegmentation relocated = relocateCorners(sphere, topo, skewed);
  expectValid(sphere, relocated);
  double after = 0;
  for (const CornerSectors& c : cornerSectors(sphere, topo, relocated))
    after = std::max(after, c.widest());
  std::cout << "[relocate] widest corner angle " << before << " -> " << after << "\n";
  EXPECT_LE(after, 150.0);
  const CubeSegmentation even =
    straightenChains(sphere, topo, segmentationFromLabels(sphere, cubeProjectionLabels(sphere, Eigen::Matrix3d::Identity())));
  EXPECT_EQ(relocateCorners(sphere, topo, even).patchOfTriangle, even.patchOfTriangle);
}
