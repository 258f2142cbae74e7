// The polycube found from the shape alone (AutomaticPolycube.h): the deformation towards a
// polycube turns a bent bar straight and a turned arm onto an axis, and the labels of the
// deformed normals give the polycube the shape was bent from, in the shape's proportions. The
// cells are compared up to the cube's symmetries and a translation: the deformation works in
// the shape's principal frame, not the reference's.
#include "mesh/BoundarySurface.h"
#include "segmentation/AutomaticPolycube.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

using namespace pillow;

namespace
{
using Cells = std::vector<std::array<int, 3>>;

AutomaticPolycube findPolycube(const TetMesh& solid)
{
  const AutomaticPolycube a = automaticPolycube(solid, boundaryOfTetMesh(solid));
  std::cout << a.polycube.cells.size() << " cells, " << a.polycube.boundary.squareLabel.size() << " charts; "
            << a.deformation.iterations << " steps, normal deviation " << a.deformation.normalDeviation << "\n";
  return a;
}
} // namespace

// A bar of 3 cells bent along an arc of 50 degrees: straightened, its sides facing the axes, and
// found as 3 cells in a row, the six charts of a box.
TEST(AutomaticPolycube, StraightensABentBar)
{
  const TetMesh bar = test::polycubeTetMesh({ { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 } }, 4);
  const TetMesh bent = test::placedMesh(bar, [](const Eigen::Vector3d& x) {
    const double bend = 50 * M_PI / 180, angle = x[0] / 3.0 * bend, centre = 3.0 / bend, radius = centre - x[1];
    return Eigen::Vector3d(radius * std::sin(angle), centre - radius * std::cos(angle), x[2]);
  });
  const TetBoundary b = boundaryOfTetMesh(bent);
  TriMesh placed = b.surface;
  const double before = axisNormalDeviation(placed);
  const AutomaticPolycube a = findPolycube(bent);
  EXPECT_GT(before, 0.05);
  EXPECT_LT(a.deformation.normalDeviation, 0.1 * before);
  EXPECT_EQ(a.polycube.boundary.squareLabel.size(), 6u);
  EXPECT_EQ(test::canonicalCells(a.polycube.cells), test::canonicalCells({ { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 } }));
}

// An L whose arm is turned by 30 degrees about the corner: the arm turned back onto its axis,
// the L found.
TEST(AutomaticPolycube, FindsTheLOfATurnedArm)
{
  const Cells l{ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } };
  const TetMesh turned = test::placedMesh(test::polycubeTetMesh(l, 4), [](const Eigen::Vector3d& x) {
    const double t = std::clamp(x[1] - 0.5, 0.0, 1.0) * M_PI / 6; // the arm (y > 1) turned about z
    const Eigen::Vector2d q(x[0] - 0.5, x[1] - 0.5);
    return Eigen::Vector3d(0.5 + std::cos(t) * q[0] - std::sin(t) * q[1], 0.5 + std::sin(t) * q[0] + std::cos(t) * q[1], x[2]);
  });
  const AutomaticPolycube a = findPolycube(turned);
  EXPECT_EQ(a.polycube.boundary.squareLabel.size(), 8u);
  EXPECT_EQ(test::canonicalCells(a.polycube.cells), test::canonicalCells(l));
}

// The labels of a box's own normals with stray labels put in — the opposite direction inside a
// face, a third direction at an edge — come back as the box's six faces.
TEST(AutomaticPolycube, UndoesStrayLabels)
{
  const TetBoundary b = boundaryOfTetMesh(test::polycubeTetMesh({ { 0, 0, 0 }, { 1, 0, 0 } }, 4));
  const TriMesh& s = b.surface;
  const std::vector<int> truth = nearestDirectionLabels(s);
  const LabelledPolycube clean = polycubeFromLabels(s, truth);
  ASSERT_EQ(clean.cells.size(), 2u);
  int island = -1, stray = -1;
  for (Eigen::Index t = 0; t < s.triangles.rows() && (island < 0 || stray < 0); ++t)
  {
    const Eigen::Vector3d c = (s.vertices.row(s.triangles(t, 0)) + s.vertices.row(s.triangles(t, 1)) +
                                s.vertices.row(s.triangles(t, 2))).transpose() / 3.0;
    if (island < 0 && truth[t] == 3 && std::abs(c[0] - 1.0) < 0.3 && std::abs(c[2] - 0.5) < 0.2)
      island = static_cast<int>(t);
    if (stray < 0 && truth[t] == 5 && c[1] < 0.2 && c[0] > 1.2)
      stray = static_cast<int>(t);
  }
  ASSERT_GE(island, 0);
  ASSERT_GE(stray, 0);
  std::vector<int> perturbed = truth;
  perturbed[island] = 2; // -Y inside the +Y face
  perturbed[stray] = 0;  // -X on the +Z face's edge with -Y
  EXPECT_THROW(polycubeFromLabels(s, perturbed), std::runtime_error);
  const std::vector<int> repaired = repairPolycubeLabels(s, perturbed, {});
  EXPECT_EQ(repaired, truth);
}
