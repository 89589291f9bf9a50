#pragma once

#include <string>

#include <Eigen/Core>

namespace rcdpr::learning {

// How far a student's action a is from the teacher's a* on one sample: the quadratic form
//   l(a) = (a - a*)^T W (a - a*),   dl/da = 2 W (a - a*),
// with a symmetric positive semi-definite metric W of the sample's observation, in the actions'
// own units. The identity is the mean-squared error; a metric that weighs errors by their effect
// on the plant (cdpr::WrenchSpaceLoss) lets the student err where it does no harm.
class ImitationLoss {
 public:
  virtual ~ImitationLoss() = default;

  // "mse", "wrench", ...: recorded in the student's policy file.
  virtual std::string name() const = 0;
  // Writes W (action_size x action_size) for `observation`.
  virtual void CalcMetric(const Eigen::Ref<const Eigen::VectorXd>& observation,
                          Eigen::Ref<Eigen::MatrixXd> metric) const = 0;
};

// The mean-squared error over the action's entries: W = I / action_size.
class MeanSquaredLoss final : public ImitationLoss {
 public:
  std::string name() const override { return "mse"; }
  void CalcMetric(const Eigen::Ref<const Eigen::VectorXd>& observation,
                  Eigen::Ref<Eigen::MatrixXd> metric) const override;
};

}  // namespace rcdpr::learning
