// The machinery the stages of the fitting chain (PillowFitting.h) share: one GFD problem on the
// global point array (free rows, energy terms, the preconditioner's quadratic part), its terms
// of eqs. 16, 20, 24 (E_fit, the cone spreads, the perpendicularities), and the validity
// constraint of the mode. Every stage works on one array of the distinct control points of the
// 7 solids (rows = global ids of PillowTopology), so a curve or face shared by several solids is
// one set of rows and the solids stay conforming by construction.
#pragma once

#include "fitting/FitEnergies.h"
#include "fitting/GFD.h"
#include "fitting/PillowFit.h"
#include "fitting/PillowFitData.h"
#include "fitting/PillowFitOptions.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace pillow
{

/// Subdivision depth of the det J certificates of the chain (certified validity and the §5.2
/// repair's failing elements).
constexpr int kCertifyDepth = 4;

/// One fitting problem on the global array: free rows, energy terms, the validity constraint.
struct StageProblem
{
  std::vector<char> fixed;
  std::vector<std::function<double(const ControlPoints&, ControlPoints*)>> terms;
  SparseMatrix hessian; // quadratic part, for the preconditioner
  double length = 1;
};

/// The control grids of the 7 solids on the global array.
std::vector<ControlGrid> solidGrids(const PillowTopology& topo);

/// The control grid of a curve or face on the global array.
ControlGrid entityGrid(const PillowTopology& topo, const PillowEntity& e);

/// Columns of A (local points of a grid) renumbered to rows of the global point array.
SparseRows toGlobalColumns(const SparseRows& A, const std::vector<int>& ids, int numGlobal);

/// K (local points of a grid, both ways) renumbered to rows and columns of the global array.
SparseMatrix toGlobalSquare(const SparseMatrix& K, const std::vector<int>& ids, int numGlobal);

/// Mean length of the edges in X (1 without edges): the GFD's characteristic length.
double meanEdgeLength(const ControlPoints& X, const EdgeList& edges);

/// The GFD options of a stage: its convergence ε, the options' iterations and weight search.
GFDOptions gfdOptions(const PillowFitOptions& options, double epsilon);

/// Minimizes the problem's energy from X under the validity constraint (the Hessian's solve on
/// the free rows as preconditioner); X becomes the result.
GFDResult solveStage(StageProblem& sp, ControlPoints& X, ValidityConstraint* validity,
  const GFDOptions& o);

/// The validity constraint of the mode for moves of the global array: of every solid (its
/// elements checked by `threads` workers, 0: all cores), or of solid `only` alone (checked by
/// the calling thread only).
std::unique_ptr<ValidityConstraint> solidsConstraint(const PillowFit& fit,
  const PillowFitOptions& options, int only = -1, int threads = 0);

/// weight · E_fit of the data on the grid of `bases` whose local points are global rows `ids`,
/// and its Hessian (plus a little fairness) for the preconditioner.
void addFitTerm(StageProblem& sp, const PillowFit& fit, const std::vector<KnotVector>& bases,
  const FitData& data, const std::vector<int>& ids, double weight);

/// weight · the cone spread of the edges (E^c_val, E^s_u, ..., E^h_w).
void addCone(StageProblem& sp, const EdgeList& edges, double weight);

/// weight · the perpendicularity of two edge sets (E^s_uv, E^h_uv, ...).
void addPerpendicular(StageProblem& sp, const EdgeList& a, const EdgeList& b, double weight);

/// The rows of the grid's inner points (off its boundary): what a fit of its entity moves.
std::vector<int> innerRows(const ControlGrid& grid);

/// A problem whose free rows are the grid's inner points.
StageProblem freeRows(const PillowFit& fit, const ControlGrid& grid);

/// Whether the problem has a free row.
bool anyFree(const StageProblem& sp);

/// Appends a line to the fit's log.
void logLine(PillowFit& fit, const std::string& line);

/// Calls the progress observer, if any, with fraction f.
void reportProgress(const std::function<void(double)>& progress, double f);

/// The 8 cube corners: the solids' corner vertices, interpolated points of the surface that no
/// repair moves.
std::vector<char> cubeCornerMask(const PillowTopology& topo);

} // namespace pillow
