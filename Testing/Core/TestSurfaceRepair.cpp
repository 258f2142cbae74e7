// Surface repair and validation: closed polyhedra with known counts (icosphere, triangle
// soups, flipped triangles, holes, pinches, a torus), self-intersections created by moving a
// vertex across its ring, and the crossing pairs of the bundled scanned models
// (moai 2, venus 26, igea 1, mannequin 0; README of the models).
#include "mesh/SurfaceRepair.h"
#include "mesh/TriangleIntersection.h"
#include "TestSurfaces.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>

using namespace pillow;
using pillow::testsurfaces::fromLists;
using pillow::testsurfaces::icosphere;

namespace
{
bool contains(const std::string& s, const std::string& part)
{
  return s.find(part) != std::string::npos;
}

TriMesh concatenate(const TriMesh& a, const TriMesh& b)
{
  TriMesh m;
  m.vertices.resize(a.vertices.rows() + b.vertices.rows(), 3);
  m.vertices << a.vertices, b.vertices;
  m.triangles.resize(a.triangles.rows() + b.triangles.rows(), 3);
  m.triangles << a.triangles, (b.triangles.array() + static_cast<int>(a.vertices.rows())).matrix();
  return m;
}

// Closed torus: an n x m grid of quads on the torus (R = 2, r = 1), two triangles each.
TriMesh torus(int n, int m)
{
  std::vector<Eigen::RowVector3d> v;
  std::vector<std::array<int, 3>> f;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j)
    {
      const double u = 2 * M_PI * i / n, w = 2 * M_PI * j / m;
      v.push_back({ (2 + std::cos(w)) * std::cos(u), (2 + std::cos(w)) * std::sin(u), std::sin(w) });
      const int a = i * m + j, b = ((i + 1) % n) * m + j, c = ((i + 1) % n) * m + (j + 1) % m,
                d = i * m + (j + 1) % m;
      f.push_back({ a, b, c });
      f.push_back({ a, c, d });
    }
  return fromLists(v, f);
}

// Binary little-endian PLY as VTK writes it (float x y z; uchar count + int indices).
TriMesh readPly(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::string line;
  int nv = 0, nf = 0;
  while (std::getline(in, line) && line != "end_header")
  {
    if (line.rfind("element vertex", 0) == 0)
      nv = std::stoi(line.substr(15));
    if (line.rfind("element face", 0) == 0)
      nf = std::stoi(line.substr(13));
  }
  TriMesh m;
  m.vertices.resize(nv, 3);
  for (int i = 0; i < nv; ++i)
    for (int d = 0; d < 3; ++d)
    {
      float x;
      in.read(reinterpret_cast<char*>(&x), 4);
      m.vertices(i, d) = x;
    }
  m.triangles.resize(nf, 3);
  for (int t = 0; t < nf; ++t)
  {
    unsigned char n;
    in.read(reinterpret_cast<char*>(&n), 1);
    EXPECT_EQ(n, 3);
    for (int c = 0; c < 3; ++c)
    {
      std::int32_t idx;
      in.read(reinterpret_cast<char*>(&idx), 4);
      m.triangles(t, c) = idx;
    }
  }
  EXPECT_TRUE(in.good()) << path;
  return m;
}
} // namespace

TEST(TriangleIntersection, CrossingTouchingAndApart)
{
  using V = Eigen::Vector3d;
  const V a(0, 0, 0), b(2, 0, 0), c(0, 2, 0);
  // A vertical triangle piercing the horizontal one.
  EXPECT_TRUE(trianglesIntersect(a, b, c, V(0.5, 0.5, -1), V(0.5, 0.5, 1), V(1.5, 0.5, 1)));
  // The same lifted above: apart.
  EXPECT_FALSE(trianglesIntersect(a, b, c, V(0.5, 0.5, 0.1), V(0.5, 0.5, 1), V(1.5, 0.5, 1)));
  // Touching at one point (closed triangles).
  EXPECT_TRUE(trianglesIntersect(a, b, c, V(0.5, 0.5, 0), V(0.5, 0.5, 1), V(1.5, 0.5, 1)));
  // Coplanar overlap and coplanar apart.
  EXPECT_TRUE(trianglesIntersect(a, b, c, V(0.5, 0.5, 0), V(3, 0.5, 0), V(0.5, 3, 0)));
  EXPECT_FALSE(trianglesIntersect(a, b, c, V(3, 3, 0), V(5, 3, 0), V(3, 5, 0)));
  EXPECT_TRUE(segmentCrossesTriangle(V(0.2, 0.2, -1), V(0.2, 0.2, 1), a, b, c));
  EXPECT_FALSE(segmentCrossesTriangle(V(1.2, 1.2, -1), V(1.2, 1.2, 1), a, b, c));
}

TEST(SurfaceRepair, IcosphereIsValidAsIs)
{
  const TriMesh s = icosphere(2);
  ASSERT_EQ(s.triangles.rows(), 320);
  const ValidationResult r = validateSurface(s);
  EXPECT_TRUE(r.ok) << r.message;
  EXPECT_TRUE(selfIntersections(s).empty());
  TriMesh out;
  const ValidationResult rep = repairSurface(s, out);
  EXPECT_TRUE(rep.ok && rep.notes.empty());
  EXPECT_EQ(out.vertices, s.vertices);
  EXPECT_EQ(out.triangles, s.triangles);
  // Inscribed polyhedron: volume below the ball's 4/3 pi, above 95 % of it.
  EXPECT_LT(enclosedVolume(s), 4.0 / 3.0 * M_PI);
  EXPECT_GT(enclosedVolume(s), 0.95 * 4.0 / 3.0 * M_PI);
}

TEST(SurfaceRepair, TriangleSoupIsWeldedAndOrientedOutward)
{
  const TriMesh s = icosphere(1); // 42 vertices, 80 triangles
  TriMesh soup;
  soup.vertices.resize(3 * s.triangles.rows(), 3);
  soup.triangles.resize(s.triangles.rows(), 3);
  for (Eigen::Index t = 0; t < s.triangles.rows(); ++t)
    for (int c = 0; c < 3; ++c)
    {
      // Inward, and every tenth triangle the other way round.
      const int cc = t % 10 == 0 ? c : 2 - c;
      soup.vertices.row(3 * t + c) = s.vertices.row(s.triangles(t, cc)) * (1 + 1e-12 * c);
      soup.triangles(t, c) = static_cast<int>(3 * t + c);
    }
  EXPECT_TRUE(contains(validateSurface(soup).message, "are at the same position"));
  TriMesh out;
  const ValidationResult r = repairSurface(soup, out);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(out.vertices.rows(), 42);
  EXPECT_EQ(out.triangles.rows(), 80);
  ASSERT_EQ(r.notes.size(), 2u);
  EXPECT_EQ(r.notes[0], "merged 198 duplicated vertices"); // 240 - 42
  // Triangle 0 (one of the 8 outward ones) sets the orientation: the 72 inward ones flip.
  EXPECT_EQ(r.notes[1], "reoriented 72 triangles consistently");
  EXPECT_NEAR(enclosedVolume(out), enclosedVolume(s), 1e-9);
  EXPECT_TRUE(validateSurface(out).ok);
}

TEST(SurfaceRepair, DegenerateAndDuplicatedTrianglesAreDropped)
{
  TriMesh s = icosphere(1);
  s.triangles.conservativeResize(82, 3);
  s.triangles.row(80) = s.triangles.row(5);
  s.triangles.row(81) << 3, 3, 7;
  EXPECT_EQ(validateSurface(s).message, "triangle 81 is degenerate (a vertex appears twice)");
  TriMesh out;
  const ValidationResult r = repairSurface(s, out);
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_EQ(r.notes.size(), 2u);
  EXPECT_EQ(r.notes[0], "removed 1 triangles with a repeated vertex");
  EXPECT_EQ(r.notes[1], "removed 1 duplicated triangles");
  EXPECT_EQ(out.triangles.rows(), 80);
}

TEST(SurfaceRepair, InwardSurfaceIsFlipped)
{
  TriMesh s = icosphere(1);
  s.triangles.col(1).swap(s.triangles.col(2));
  EXPECT_EQ(validateSurface(s).message, "surface is oriented inward (enclosed volume < 0)");
  TriMesh out;
  const ValidationResult r = repairSurface(s, out);
  ASSERT_TRUE(r.ok);
  ASSERT_EQ(r.notes.size(), 1u);
  EXPECT_EQ(r.notes[0], "flipped all triangles to face outward");
  EXPECT_GT(enclosedVolume(out), 0);
}

TEST(SurfaceRepair, BadSurfacesNameTheProblem)
{
  TriMesh out;
  EXPECT_EQ(repairSurface(TriMesh(), out).message, "surface has no triangles");

  TriMesh open = icosphere(1);
  open.triangles.conservativeResize(79, 3);
  EXPECT_TRUE(contains(repairSurface(open, out).message, "surface is not closed"));

  TriMesh two = icosphere(1), shifted = icosphere(1);
  shifted.vertices.col(0).array() += 3;
  EXPECT_EQ(repairSurface(concatenate(two, shifted), out).message,
    "surface has 2 connected components (need 1)");

  // Two spheres touching at one vertex (the second's vertex 3 glued onto the first's 0).
  TriMesh pinched = concatenate(two, shifted);
  pinched.vertices.bottomRows(42).rowwise() +=
    pinched.vertices.row(0) - pinched.vertices.row(42 + 3);
  const std::string pinch = repairSurface(pinched, out).message;
  EXPECT_TRUE(contains(pinch, "non-manifold at vertex 0")) << pinch;

  const std::string genus = repairSurface(torus(24, 12), out).message;
  EXPECT_TRUE(contains(genus, "surface has genus 1")) << genus;

  TriMesh nan = icosphere(1);
  nan.vertices(7, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(repairSurface(nan, out).message, "vertex 7 has a NaN coordinate");

  TriMesh range = icosphere(1);
  range.triangles(4, 1) = 500;
  EXPECT_EQ(repairSurface(range, out).message,
    "triangle 4 references vertex 500, but the surface has 42 vertices");

  TriMesh sheet = fromLists({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0.2, 0.2, 0 } },
    { { 1, 2, 3 }, { 0, 3, 2 }, { 0, 1, 3 }, { 0, 2, 1 } });
  EXPECT_EQ(repairSurface(sheet, out).message, "surface encloses no volume (it is flat)");

  TriMesh flat = icosphere(1);
  flat.vertices.row(flat.triangles(0, 2)) =
    (flat.vertices.row(flat.triangles(0, 0)) + flat.vertices.row(flat.triangles(0, 1))) / 2;
  EXPECT_TRUE(contains(repairSurface(flat, out).message, "is degenerate (zero area)"));
}

TEST(SurfaceRepair, VertexPushedAcrossItsRingIsSmoothedBack)
{
  TriMesh s = icosphere(3); // 642 vertices, 1280 triangles
  // Push vertex 100 tangentially by two ring radii: its fan folds over its neighbours.
  const Eigen::RowVector3d p = s.vertices.row(100);
  const Eigen::RowVector3d t = p.cross(Eigen::RowVector3d(0.3, 0.5, 0.8)).normalized();
  s.vertices.row(100) = (p + 0.25 * t).normalized();
  const auto pairs = selfIntersections(s);
  ASSERT_GT(pairs.size(), 0u);
  const std::string v = validateSurface(s).message;
  EXPECT_TRUE(contains(v, "surface intersects itself: ")) << v;

  SurfaceRepairOptions none;
  none.maxSmoothingRounds = 0;
  TriMesh out;
  const std::string refused = repairSurface(s, out, none).message;
  EXPECT_TRUE(contains(refused, "after local smoothing")) << refused;

  const ValidationResult r = repairSurface(s, out);
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_EQ(r.notes.size(), 1u);
  EXPECT_TRUE(contains(r.notes[0], "repaired ")) << r.notes[0];
  EXPECT_TRUE(contains(r.notes[0], "crossing triangle pairs")) << r.notes[0];
  EXPECT_TRUE(selfIntersections(out).empty());
  // Only a neighbourhood moved: vertices far from vertex 100 are unchanged.
  int movedFar = 0;
  for (Eigen::Index i = 0; i < out.vertices.rows(); ++i)
    if ((s.vertices.row(i) - p).norm() > 0.5 && out.vertices.row(i) != s.vertices.row(i))
      movedFar++;
  EXPECT_EQ(movedFar, 0);
  EXPECT_TRUE(validateSurface(out).ok);
}

TEST(SurfaceRepair, ScannedModelsCrossingPairsAreRepaired)
{
  // Crossing pairs (no common vertex) as the models' README counts them, and the pairs that
  // fold over a common vertex next to them.
  const std::map<std::string, std::array<int, 2>> expected = { { "moai", { 2, 6 } },
    { "venus", { 26, 18 } }, { "igea", { 1, 4 } }, { "mannequin", { 0, 0 } } };
  for (const auto& [name, count] : expected)
  {
    const TriMesh s = readPly(std::string(PILLOW_SHARED_DIR) + "/data/models/" + name + ".ply");
    ASSERT_GT(s.triangles.rows(), 0) << name;
    EXPECT_EQ(selfIntersections(s).size(), static_cast<size_t>(count[0] + count[1])) << name;
    TriMesh out;
    const ValidationResult r = repairSurface(s, out);
    ASSERT_TRUE(r.ok) << name << ": " << r.message;
    EXPECT_EQ(out.triangles, s.triangles) << name;
    EXPECT_TRUE(selfIntersections(out).empty()) << name;
    EXPECT_TRUE(validateSurface(out).ok) << name;
    if (count[0] > 0)
    {
      ASSERT_EQ(r.notes.size(), 1u) << name;
      const std::string note = "repaired " + std::to_string(count[0]) +
        " crossing triangle pairs (and " + std::to_string(count[1]) +
        " pairs folded at a common vertex) by smoothing ";
      EXPECT_EQ(r.notes[0].substr(0, note.size()), note) << name;
      // Smoothing stays local: well under 1 % of the vertices move, by less than 1 % of the
      // bounding-box diagonal.
      const double diag = (s.vertices.colwise().maxCoeff() - s.vertices.colwise().minCoeff()).norm();
      int moved = 0;
      for (Eigen::Index v = 0; v < s.vertices.rows(); ++v)
        if (out.vertices.row(v) != s.vertices.row(v))
        {
          moved++;
          EXPECT_LT((out.vertices.row(v) - s.vertices.row(v)).norm(), 0.01 * diag) << name;
        }
      EXPECT_LT(moved, s.vertices.rows() / 100) << name;
    }
    else
      EXPECT_TRUE(r.notes.empty()) << name;
  }
}
