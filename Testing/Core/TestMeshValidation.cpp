// Tet-mesh validation on hand-built meshes with known answers: boxes of Freudenthal cubes
// (6 tets per cube, conforming), a ring of cubes (genus 1), a box with a hollow cube (two
// boundary shells), cubes touching at a vertex or an edge, flipped/flat/NaN tets.
#include "mesh/MeshValidation.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <vector>

using namespace pillow;

namespace
{
using Cell = std::array<int, 3>;

// Tet mesh of the unit cubes at the given integer positions; shared corners are shared
// vertices. Every cube is split along its (0,0,0)-(1,1,1) diagonal into 6 tets, so
// neighbouring cubes conform; all tets positively oriented.
TetMesh cubes(const std::vector<Cell>& cells)
{
  std::map<Cell, int> id;
  std::vector<Cell> pts;
  std::vector<std::array<int, 4>> tets;
  auto vertex = [&](const Cell& p) {
    auto it = id.find(p);
    if (it != id.end())
      return it->second;
    pts.push_back(p);
    return id[p] = static_cast<int>(pts.size()) - 1;
  };
  const int perms[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 }, { 2, 0, 1 }, { 2, 1, 0 } };
  for (const Cell& c : cells)
    for (const auto& p : perms)
    {
      Cell q = c;
      std::array<int, 4> t;
      t[0] = vertex(q);
      for (int s = 0; s < 3; ++s)
      {
        q[p[s]]++;
        t[s + 1] = vertex(q);
      }
      tets.push_back(t);
    }
  TetMesh m;
  m.vertices.resize(static_cast<Eigen::Index>(pts.size()), 3);
  for (size_t i = 0; i < pts.size(); ++i)
    for (int d = 0; d < 3; ++d)
      m.vertices(static_cast<Eigen::Index>(i), d) = pts[i][d];
  m.tets.resize(static_cast<Eigen::Index>(tets.size()), 4);
  for (size_t t = 0; t < tets.size(); ++t)
  {
    for (int k = 0; k < 4; ++k)
      m.tets(static_cast<Eigen::Index>(t), k) = tets[t][k];
    if (tetVolume(m, static_cast<int>(t)) < 0)
      std::swap(m.tets(static_cast<Eigen::Index>(t), 1), m.tets(static_cast<Eigen::Index>(t), 2));
  }
  return m;
}

std::vector<Cell> box(int n)
{
  std::vector<Cell> c;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k)
        c.push_back({ i, j, k });
  return c;
}

bool contains(const std::string& s, const std::string& part)
{
  return s.find(part) != std::string::npos;
}
} // namespace

TEST(BoundarySurface, BoxBoundaryIsOutwardWithVertexMap)
{
  const TetMesh m = cubes(box(2));
  ASSERT_EQ(m.tets.rows(), 48);
  const TetBoundary b = boundaryOfTetMesh(m);
  // 6 sides x 4 squares x 2 triangles; 27 grid points minus the centre.
  EXPECT_EQ(b.surface.triangles.rows(), 48);
  EXPECT_EQ(b.surface.vertices.rows(), 26);
  int interior = 0;
  for (Eigen::Index v = 0; v < m.vertices.rows(); ++v)
    if (b.surfaceVertex(v) < 0)
    {
      interior++;
      EXPECT_EQ(m.vertices.row(v), Eigen::RowVector3d(1, 1, 1));
    }
    else
      EXPECT_EQ(b.tetVertex(b.surfaceVertex(v)), v);
  EXPECT_EQ(interior, 1);
  // Divergence theorem: the outward boundary encloses the box volume 8.
  double volume = 0;
  for (Eigen::Index t = 0; t < b.surface.triangles.rows(); ++t)
  {
    const Eigen::Vector3d p = b.surface.vertices.row(b.surface.triangles(t, 0));
    const Eigen::Vector3d q = b.surface.vertices.row(b.surface.triangles(t, 1));
    const Eigen::Vector3d r = b.surface.vertices.row(b.surface.triangles(t, 2));
    volume += p.dot(q.cross(r)) / 6.0;
    // Each boundary triangle is a face of the tet faceTet(t).
    int shared = 0;
    for (int k = 0; k < 4; ++k)
      for (int c = 0; c < 3; ++c)
        shared += m.tets(b.faceTet(t), k) == b.tetVertex(b.surface.triangles(t, c));
    EXPECT_EQ(shared, 3);
  }
  EXPECT_NEAR(volume, 8.0, 1e-12);
}

TEST(MeshValidation, ValidBoxAndSingleTet)
{
  EXPECT_TRUE(validateTetMesh(cubes(box(3))).ok);
  TetMesh t;
  t.vertices.resize(4, 3);
  t.vertices << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  t.tets.resize(1, 4);
  t.tets << 0, 1, 2, 3;
  const ValidationResult r = validateTetMesh(t);
  EXPECT_TRUE(r.ok) << r.message;
  EXPECT_NEAR(tetVolume(t, 0), 1.0 / 6.0, 1e-15);
}

TEST(MeshValidation, Empty)
{
  const ValidationResult r = validateTetMesh(TetMesh());
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.message, "input has no tetrahedra");
}

TEST(MeshValidation, IndexOutOfRange)
{
  TetMesh m = cubes(box(1));
  m.tets(3, 2) = 99;
  const ValidationResult r = validateTetMesh(m);
  EXPECT_EQ(r.message, "tet 3 references vertex 99, but the mesh has 8 vertices");
}

TEST(MeshValidation, NaNAndInfiniteCoordinates)
{
  TetMesh m = cubes(box(2));
  m.vertices(5, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(validateTetMesh(m).message, "vertex 5 has a NaN coordinate");
  m.vertices(5, 1) = std::numeric_limits<double>::infinity();
  EXPECT_EQ(validateTetMesh(m).message, "vertex 5 has an infinite coordinate");
}

TEST(MeshValidation, InvertedTetNamedWithCount)
{
  TetMesh m = cubes(box(2));
  std::swap(m.tets(17, 0), m.tets(17, 1));
  const ValidationResult r = validateTetMesh(m);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.message, "tet 17 is inverted (volume -0.167); 1 of 48 tets are inverted");
}

TEST(MeshValidation, FlatTet)
{
  // A cube plus a tet whose four vertices lie in the plane z = 0.
  TetMesh m = cubes(box(1));
  m.vertices.conservativeResize(10, 3);
  m.vertices.row(8) = Eigen::RowVector3d(0.2, 0.1, 0.0);
  m.vertices.row(9) = Eigen::RowVector3d(0.1, 0.2, 0.0);
  m.tets.conservativeResize(7, 4);
  m.tets.row(6) << 0, 8, 9, 0;
  for (Eigen::Index v = 1; v < 8; ++v)
    if (m.vertices(v, 2) == 0 && m.vertices(v, 0) + m.vertices(v, 1) == 1)
      m.tets(6, 3) = static_cast<int>(v);
  const ValidationResult r = validateTetMesh(m);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(contains(r.message, "tet 6 is degenerate (flat")) << r.message;
  EXPECT_TRUE(contains(r.message, "1 of 7 tets are degenerate")) << r.message;
}

TEST(MeshValidation, RepeatedVertexIsDegenerate)
{
  TetMesh m = cubes(box(1));
  m.tets(2, 3) = m.tets(2, 0);
  EXPECT_TRUE(contains(validateTetMesh(m).message, "tet 2 is degenerate")) << validateTetMesh(m).message;
}

TEST(MeshValidation, AllNegativeIsFlippedAndUnusedVerticesDropped)
{
  TetMesh m = cubes(box(2));
  m.tets.col(1).swap(m.tets.col(2));
  m.vertices.conservativeResize(m.vertices.rows() + 1, 3);
  m.vertices.row(m.vertices.rows() - 1).setConstant(std::numeric_limits<double>::quiet_NaN());
  TetMesh out;
  std::vector<int> map;
  const ValidationResult r = prepareTetMesh(m, out, map);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_TRUE(r.allNegative);
  ASSERT_EQ(r.notes.size(), 2u);
  EXPECT_EQ(r.notes[0], "removed 1 vertices not used by any tet");
  EXPECT_EQ(r.notes[1], "all 48 tets were negatively oriented; flipped them");
  EXPECT_EQ(out.vertices.rows(), 27);
  ASSERT_EQ(map.size(), 27u);
  double total = 0;
  for (int t = 0; t < out.tets.rows(); ++t)
  {
    EXPECT_GT(tetVolume(out, t), 0);
    total += tetVolume(out, t);
  }
  EXPECT_NEAR(total, 8.0, 1e-12);
  const ValidationResult again = validateTetMesh(out);
  EXPECT_TRUE(again.ok && !again.allNegative);
}

TEST(MeshValidation, TwoComponents)
{
  const ValidationResult r = validateTetMesh(cubes({ { 0, 0, 0 }, { 3, 0, 0 } }));
  EXPECT_EQ(r.message, "input has 2 connected components (need 1)");
}

TEST(MeshValidation, TouchingAtOneVertexOrEdgeIsNonManifold)
{
  ValidationResult r = validateTetMesh(cubes({ { 0, 0, 0 }, { 1, 1, 1 } }));
  EXPECT_TRUE(contains(r.message, "input has 2 connected components (need 1)")) << r.message;
  EXPECT_TRUE(contains(r.message, "touch only at vertex")) << r.message;
  EXPECT_TRUE(contains(r.message, "non-manifold")) << r.message;
  r = validateTetMesh(cubes({ { 0, 0, 0 }, { 1, 1, 0 } }));
  EXPECT_TRUE(contains(r.message, "non-manifold")) << r.message;
}

TEST(MeshValidation, ConnectedButPinchedAlongAnEdge)
{
  // Cubes (0,0,0) and (1,1,0) share only the edge x = y = 1, z in [0,1]; the path of cubes
  // over the top connects them through faces.
  const ValidationResult r =
    validateTetMesh(cubes({ { 0, 0, 0 }, { 0, 0, 1 }, { 0, 1, 1 }, { 1, 1, 1 }, { 1, 1, 0 } }));
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(contains(r.message, "boundary is non-manifold")) << r.message;
  EXPECT_TRUE(contains(r.message, "shared by 4 triangles")) << r.message;
}

TEST(MeshValidation, TorusHasGenusOne)
{
  std::vector<Cell> ring;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (i != 1 || j != 1)
        ring.push_back({ i, j, 0 });
  const ValidationResult r = validateTetMesh(cubes(ring));
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(contains(r.message, "boundary has genus 1")) << r.message;
}

TEST(MeshValidation, CavityGivesTwoShells)
{
  std::vector<Cell> hollow;
  for (const Cell& c : box(3))
    if (c != Cell{ 1, 1, 1 })
      hollow.push_back(c);
  const ValidationResult r = validateTetMesh(cubes(hollow));
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(contains(r.message, "boundary has 2 connected components")) << r.message;
  EXPECT_TRUE(contains(r.message, "cavity")) << r.message;
}

TEST(MeshValidation, DuplicatedTet)
{
  TetMesh m = cubes(box(1));
  m.tets.conservativeResize(7, 4);
  m.tets.row(6) = m.tets.row(0);
  const ValidationResult r = validateTetMesh(m);
  EXPECT_TRUE(contains(r.message, "is shared by 3 tets")) << r.message;
}
