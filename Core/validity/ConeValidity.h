// Propositions 1-3 of paper §3.1 (Propositions.h) as validity constraints of the GFD algorithm:
// conditions on sets of unit difference vectors of the point array, on whole grids or single
// sets, of which a move re-tests only those with a vector it changes.
#pragma once

#include "spline/ControlGrid.h"
#include "validity/EdgeList.h"
#include "validity/Propositions.h"
#include "validity/ValidityConstraint.h"

#include <array>
#include <unordered_map>
#include <utility>
#include <vector>

namespace pillow
{

/// Settings of the cone conditions.
struct ConeValidityOptions
{
  double maxAperture = kHalfPi;           // Prop. 1
  Prop2Test prop2 = Prop2Test::NormalSide;
  Prop3Test prop3 = Prop3Test::Fast;
};

/// Propositions 1-3 as conditions on sets of unit difference vectors. A condition of kind
/// 1, 2 or 3 has that many sets; each set holds edges of the point array and fixed unit
/// vectors (already fitted neighbours: the compatibility conditions of eqs. 16 and 20).
class ConeValidity final : public ValidityConstraint
{
public:
  ConeValidity(int numPoints, const ConeValidityOptions& options = {});

  void addCondition(int proposition, const std::array<EdgeList, 3>& edges,
    const std::array<Vectors, 3>& fixed = {});
  /// Prop. `dim` on every span / sub-control-polygon / sub-grid of the grid.
  void addGridConditions(const ControlGrid& grid);

  bool trySetReference(const ControlPoints& X) override;
  bool accepts(const ControlPoints& X) override;
  int relaxViolated(const ControlPoints& X) override;
  bool acceptsMove(int i, const Eigen::Vector3d& p) override;
  std::vector<char> pointsOfViolations(const ControlPoints& X) override;
  int countViolations(const ControlPoints& X) override;
  int numConditions() const override { return static_cast<int>(conds_.size()); }
  /// Per condition whether it holds at X.
  std::vector<char> holdsAt(const ControlPoints& X);

private:
  struct Condition
  {
    int kind = 3;
    bool enforced = true;
    std::array<int, 4> edge{};  // edge ids of set s: edgeIds_[edge[s] .. edge[s+1])
    std::array<int, 4> fixed{}; // fixed vectors of set s: fixedVecs_[fixed[s] .. fixed[s+1])
  };
  struct Cone // an enclosing circular cone of one set, for the Prop. 3 shortcut
  {
    Eigen::Vector3d axis;
    double cosine;
  };

  int edgeId(int from, int to);
  void finalize();
  void unitVectors(const ControlPoints& X, std::vector<Eigen::Vector3d>& T) const;
  void gatherSets(const Condition& c, const std::vector<Eigen::Vector3d>& T,
    std::array<Vectors, 3>& sets) const;
  bool evaluate(const Condition& c, const std::array<Vectors, 3>& sets, Cone* cones) const;
  bool evaluateMove(int ci, const std::vector<std::pair<int, Eigen::Vector3d>>& changed);
  bool fullCheck(const ControlPoints& X, std::vector<char>& holds, std::vector<Eigen::Vector3d>& T,
    std::vector<Cone>& cones) const;

  int numPoints_;
  ConeValidityOptions opt_;
  std::vector<int> edgeFrom_, edgeTo_;
  std::unordered_map<long long, int> edgeLookup_;
  std::vector<Condition> conds_;
  std::vector<int> edgeIds_;
  Vectors fixedVecs_;
  bool finalized_ = false;
  std::vector<int> pointEdgeStart_, pointEdges_, edgeCondStart_, edgeConds_;
  // Reference state.
  ControlPoints X_;
  std::vector<Eigen::Vector3d> T_;
  std::vector<Cone> cones_; // 3 per condition
  // Scratch for acceptsMove.
  std::vector<int> stamp_, changedSlot_;
  int stampValue_ = 0;
};

} // namespace pillow
