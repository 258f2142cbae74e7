// The solid deformed towards a polycube, so that the directions of its boundary say where the
// polycube's faces are (Gregson, Sheffer, Zhang 2011, "All-hex mesh generation via volumetric
// polycube deformation", its rotation phase). Each step turns every boundary triangle's normal
// onto its nearest axis: the rotations, spread into the solid harmonically, are the target
// gradients of the deformation (a Poisson solve on the current tets). A protrusion standing
// at an angle turns as a whole until its sides face the axes: a finger becomes a bar.
//
//   PolycubeDeformation d = deformTowardsPolycube(mesh, boundaryOfTetMesh(mesh), {});
//   d.vertices   per mesh vertex its deformed position, in the principal frame of the boundary
#pragma once

#include "mesh/BoundarySurface.h"

namespace pillow
{

struct PolycubeDeformationOptions
{
  int maxIterations = 40;
  double step = 1.5;               // share of each triangle's rotation onto its axis taken per step
  double invertedShareLimit = 0.0; // a step may invert at most this share of the tets (halved
                                   // until it does not): the map onto the polycube is computed
                                   // from the deformed tets
  int patience = 3;                // stop after this many steps without a lower normal deviation
};

struct PolycubeDeformation
{
  Eigen::MatrixX3d vertices;
  int iterations = 0;           // steps taken to the kept state
  double normalDeviation = 0.0; // area mean of 1 - max_k |n_k| over the boundary, kept state
  int invertedTets = 0;         // in the kept state
};

/// Area mean over the boundary triangles of 1 - max_k |n_k|: 0 where every normal is an axis.
double axisNormalDeviation(const TriMesh& surface);

/// mesh: positively oriented tets; boundary: boundaryOfTetMesh(mesh). Deterministic.
PolycubeDeformation deformTowardsPolycube(const TetMesh& mesh, const TetBoundary& boundary,
  const PolycubeDeformationOptions& options = {});

} // namespace pillow
