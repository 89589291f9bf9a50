#include "cdpr/learning/wrench_space_loss.h"

#include <cmath>
#include <stdexcept>

namespace rcdpr::cdpr {

WrenchSpaceLoss::WrenchSpaceLoss(const CdprModel& model, const ObservationScaling& scaling,
                                 const ComputedTorqueGains& gains, double null_weight_m_per_n)
    : model_(model), scaling_(scaling), null_weight_m_per_n_(null_weight_m_per_n) {
  if (!(null_weight_m_per_n >= 0.0) || !std::isfinite(null_weight_m_per_n)) {
    throw std::invalid_argument("WrenchSpaceLoss: the null-space weight must be finite and >= 0 m/N");
  }
  if (!(gains.position_gain_per_s2.array() > 0.0).all()) {
    throw std::invalid_argument("WrenchSpaceLoss: the teacher's position gains must be > 0");
  }
  compliance_ = (model.mass_matrix().diagonal().cwiseProduct(gains.position_gain_per_s2)).cwiseInverse();
}

void WrenchSpaceLoss::CalcMetric(const Eigen::Ref<const Eigen::VectorXd>& observation,
                                 Eigen::Ref<Eigen::MatrixXd> metric) const {
  if (observation.size() != scaling_.offset.size() || metric.rows() != 4 || metric.cols() != 4) {
    throw std::invalid_argument("WrenchSpaceLoss::CalcMetric: expected an observation of size " +
                                std::to_string(scaling_.offset.size()) + " and a 4 x 4 metric");
  }
  const Eigen::Vector3d pose =
      observation.segment<3>(0).cwiseProduct(scaling_.scale.segment<3>(0)) + scaling_.offset.segment<3>(0);
  const Eigen::Vector4d sliders =
      observation.segment<4>(18).cwiseProduct(scaling_.scale.segment<4>(18)) + scaling_.offset.segment<4>(18);
  const Eigen::Matrix<double, 3, 4> effect = compliance_.asDiagonal() * model_.CalcPullingMap(pose, sliders);
  metric = effect.transpose() * effect;
  metric.diagonal().array() += null_weight_m_per_n_ * null_weight_m_per_n_;
}

}  // namespace rcdpr::cdpr
