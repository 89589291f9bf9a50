#include "learning/imitation/imitation_loss.h"

namespace rcdpr::learning {

void MeanSquaredLoss::CalcMetric(const Eigen::Ref<const Eigen::VectorXd>& /*observation*/,
                                 Eigen::Ref<Eigen::MatrixXd> metric) const {
  metric.setIdentity();
  metric /= static_cast<double>(metric.rows());
}

}  // namespace rcdpr::learning
