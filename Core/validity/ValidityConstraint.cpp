#include "validity/ValidityConstraint.h"

namespace pillow
{

int ValidityConstraint::firstAcceptedWeight(int i, const Eigen::Vector3d& from,
  const Eigen::Vector3d& d, const std::vector<double>& weights)
{
  for (size_t k = 0; k < weights.size(); ++k)
    if (acceptsMove(i, from + weights[k] * d))
      return static_cast<int>(k);
  return -1;
}

std::vector<int> ValidityConstraint::firstAcceptedWeights(const std::vector<int>& points, const ControlPoints& X,
  const ControlPoints& D, const std::vector<double>& weights)
{
  std::vector<int> accepted;
  for (int i : points)
    accepted.push_back(firstAcceptedWeight(i, X.row(i).transpose(), D.row(i).transpose(), weights));
  return accepted;
}

std::vector<char> ValidityConstraint::pointsOfViolations(const ControlPoints& X)
{
  return std::vector<char>(static_cast<size_t>(X.rows()), accepts(X) ? 0 : 1);
}

} // namespace pillow
