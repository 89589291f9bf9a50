#include "learning/common/action_bounds.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rcdpr::learning {

ActionBounds::ActionBounds(const Eigen::VectorXf& low, const Eigen::VectorXf& high) : low_(low), high_(high) {
  if (low.size() == 0 || low.size() != high.size()) {
    throw std::invalid_argument("ActionBounds::ActionBounds: low and high must be non-empty and of equal size (got " +
                                std::to_string(low.size()) + " and " + std::to_string(high.size()) + ")");
  }
  for (Eigen::Index i = 0; i < low.size(); ++i) {
    if (!std::isfinite(low[i]) || !std::isfinite(high[i]) || !(low[i] < high[i])) {
      throw std::invalid_argument("ActionBounds::ActionBounds: dimension " + std::to_string(i) +
                                  " needs finite low < high (got low " + std::to_string(low[i]) + ", high " +
                                  std::to_string(high[i]) + ")");
    }
  }
  center_ = 0.5f * (low_ + high_);
  half_range_ = 0.5f * (high_ - low_);
}

void ActionBounds::ScaleFromUnit(const Eigen::Ref<const Eigen::MatrixXf>& unit,
                                 Eigen::Ref<Eigen::MatrixXf> action) const {
  if (unit.rows() != size() || action.rows() != size() || unit.cols() != action.cols()) {
    throw std::invalid_argument("ActionBounds::ScaleFromUnit: expected two " + std::to_string(size()) +
                                "-row matrices of equal width (got " + std::to_string(unit.rows()) + "x" +
                                std::to_string(unit.cols()) + " and " + std::to_string(action.rows()) + "x" +
                                std::to_string(action.cols()) + ")");
  }
  action = (unit.array().colwise() * half_range_.array()).colwise() + center_.array();
}

void ActionBounds::Clip(Eigen::Ref<Eigen::MatrixXf> action) const {
  if (action.rows() != size()) {
    throw std::invalid_argument("ActionBounds::Clip: action has " + std::to_string(action.rows()) + " rows (expected " +
                                std::to_string(size()) + ")");
  }
  for (Eigen::Index j = 0; j < action.cols(); ++j) action.col(j) = action.col(j).cwiseMax(low_).cwiseMin(high_);
}

}  // namespace rcdpr::learning
