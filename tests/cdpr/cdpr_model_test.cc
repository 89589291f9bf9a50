#include "cdpr/model/cdpr_model.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include "tests/test_utilities/default_config.h"

namespace rcdpr::cdpr {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

class CdprModelTest : public ::testing::Test {
 protected:
  CdprModel model_{test::DefaultConfig().robot};
  std::mt19937_64 engine_{42};

  Eigen::Vector3d RandomPose() {
    std::uniform_real_distribution<double> position(0.15, 0.71), angle(-0.3, 0.3);
    return {position(engine_), position(engine_), angle(engine_)};
  }
  Eigen::Vector4d RandomSliders() {
    std::uniform_real_distribution<double> slider(0.0, 0.57);
    return {slider(engine_), slider(engine_), slider(engine_), slider(engine_)};
  }
};

TEST_F(CdprModelTest, AnchorsMoveAlongTheirRails) {
  EXPECT_TRUE(model_.Anchor(0, 0.0).isApprox(Eigen::Vector2d(0.145, 0.0)));
  EXPECT_TRUE(model_.Anchor(1, 0.57).isApprox(Eigen::Vector2d(0.86, 0.715)));
  EXPECT_TRUE(model_.Anchor(2, 0.57).isApprox(Eigen::Vector2d(0.145, 0.86)));
  EXPECT_NEAR((model_.Anchor(3, 0.57) - Eigen::Vector2d(0.0, 0.145)).norm(), 0.0, 1e-12);
}

TEST_F(CdprModelTest, PullingMapIsMinusTheTransposedJacobianOfCableLengths) {
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector3d pose = RandomPose();
    const Eigen::Vector4d sliders = RandomSliders();
    const PullingMap p = model_.CalcPullingMap(pose, sliders);
    constexpr double h = 1e-6;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d step = h * Eigen::Vector3d::Unit(k);
      const Eigen::Vector4d derivative =
          (model_.CalcCableLengths(pose + step, sliders) - model_.CalcCableLengths(pose - step, sliders)) / (2.0 * h);
      EXPECT_LT((p.row(k).transpose() + derivative).norm(), 1e-8) << "trial " << trial << ", coordinate " << k;
    }
  }
}

TEST_F(CdprModelTest, NullVectorIsTheSvdNullSpaceUpToSign) {
  for (int trial = 0; trial < 50; ++trial) {
    const PullingMap p = model_.CalcPullingMap(RandomPose(), RandomSliders());
    const Eigen::Vector4d z = CalcPoseQuality(p).null_vector;
    EXPECT_LT((p * z).norm(), 1e-12);
    EXPECT_NEAR(z.norm(), 1.0, 1e-12);
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(p, Eigen::ComputeFullV);
    const Eigen::Vector4d svd_z = svd.matrixV().col(3);
    EXPECT_NEAR(std::abs(z.dot(svd_z)), 1.0, 1e-9) << "trial " << trial;
  }
}

TEST_F(CdprModelTest, KappaAndLambdaIgnoreTheSignOfTheNullVector) {
  for (int trial = 0; trial < 50; ++trial) {
    const PullingMap p = model_.CalcPullingMap(RandomPose(), RandomSliders());
    const Eigen::Vector4d z = CalcNullVector(p);
    EXPECT_EQ(CalcWrenchQuality(z), CalcWrenchQuality(-z));
    EXPECT_EQ(CalcManipulability(p, CalcWrenchQuality(z)), CalcManipulability(p, CalcWrenchQuality(-z)));
  }
}

// Wrench closure without linear programming. By Stiemke's lemma a strictly positive null vector
// exists exactly when no direction d has P^T d <= 0 (d != 0; rank 3 makes P^T d != 0). The cone of
// such d is pointed, so if it is not {0} it has an extreme ray where two constraints are active:
// d = +-(p_i x p_j). Checking those 12 directions decides closure exactly.
bool HasWrenchClosure(const PullingMap& p) {
  for (int i = 0; i < 4; ++i) {
    for (int j = i + 1; j < 4; ++j) {
      const Eigen::Vector3d normal = p.col(i).cross(p.col(j)).normalized();
      for (double sign : {1.0, -1.0}) {
        if ((p.transpose() * (sign * normal)).maxCoeff() <= 1e-12) return false;
      }
    }
  }
  return true;
}

TEST_F(CdprModelTest, KappaIsPositiveExactlyWhereTheCablesPositivelySpanTheWrenchSpace) {
  int feasible = 0, infeasible = 0;
  std::uniform_real_distribution<double> position(0.05, 0.81);
  for (int trial = 0; trial < 300; ++trial) {
    const Eigen::Vector3d pose(position(engine_), position(engine_), 0.0);
    const Eigen::Vector4d sliders = RandomSliders();
    const PullingMap p = model_.CalcPullingMap(pose, sliders);
    const double kappa = CalcPoseQuality(p).kappa;
    if (std::abs(kappa) < 1e-9) continue;  // on the boundary itself
    EXPECT_EQ(kappa > 0.0, HasWrenchClosure(p)) << "kappa " << kappa;
    (kappa > 0.0 ? feasible : infeasible)++;
  }
  EXPECT_GT(feasible, 30);
  EXPECT_GT(infeasible, 30);
}

TEST_F(CdprModelTest, LambdaIsTheRatioOfTranslationalSingularValues) {
  for (int trial = 0; trial < 30; ++trial) {
    const PullingMap p = model_.CalcPullingMap(RandomPose(), RandomSliders());
    const PoseQuality quality = CalcPoseQuality(p);
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(p.topRows<2>());
    const double ratio = svd.singularValues()[1] / svd.singularValues()[0];
    EXPECT_NEAR(quality.lambda, quality.kappa < 0.0 ? -ratio : ratio, 1e-12);
  }
}

TEST_F(CdprModelTest, PeaksAtTheCentreOfTheDefaultRobot) {
  const PoseQuality centre = model_.CalcPoseQuality({0.43, 0.43, 0.0}, Eigen::Vector4d::Zero());
  EXPECT_NEAR(centre.kappa, 0.834, 0.001);  // kappa peaks at the centre (0.83, docs/robot_model.md)
  const PoseQuality edge = model_.CalcPoseQuality({0.2, 0.43, 0.0}, Eigen::Vector4d::Zero());
  EXPECT_LT(edge.kappa, centre.kappa);
}

TEST_F(CdprModelTest, DegeneratePosesGiveAClearResultNeverNaN) {
  // The platform's first attachment sitting on its anchor.
  const Eigen::Vector2d anchor = model_.Anchor(0, 0.2);
  const Eigen::Vector2d offset = model_.parameters().cables[0].attachment_m;
  const PoseQuality on_anchor = model_.CalcPoseQuality({anchor.x() - offset.x(), anchor.y() - offset.y(), 0.0},
                                                       Eigen::Vector4d(0.2, 0.0, 0.0, 0.0));
  EXPECT_TRUE(on_anchor.degenerate);
  EXPECT_EQ(on_anchor.kappa, -1.0);
  EXPECT_FALSE(std::isnan(on_anchor.lambda));
  // A rank-deficient pulling map: two identical columns and a zero moment row.
  PullingMap rank_two = PullingMap::Zero();
  rank_two.col(0) << 1.0, 0.0, 0.0;
  rank_two.col(1) << 1.0, 0.0, 0.0;
  rank_two.col(2) << 0.0, 1.0, 0.0;
  rank_two.col(3) << -1.0, -1.0, 0.0;
  const PoseQuality flat = CalcPoseQuality(rank_two);
  EXPECT_TRUE(flat.degenerate);
  EXPECT_EQ(flat.kappa, -1.0);
  EXPECT_EQ(flat.null_vector, Eigen::Vector4d::Zero());
  EXPECT_TRUE(model_.CalcTensionInterval(rank_two, Eigen::Vector3d::Zero()).degenerate);
}

TEST_F(CdprModelTest, TensionIntervalContainsExactlyTheAdmissibleTensions) {
  const double low = model_.parameters().tension_min_n, high = model_.parameters().tension_max_n;
  std::normal_distribution<double> force(0.0, 0.2);
  for (int trial = 0; trial < 40; ++trial) {
    const PullingMap p = model_.CalcPullingMap(RandomPose(), RandomSliders());
    const Eigen::Vector3d wrench(force(engine_), force(engine_), 0.02 * force(engine_));
    const TensionInterval interval = model_.CalcTensionInterval(p, wrench);
    ASSERT_FALSE(interval.degenerate);
    EXPECT_LT((p * interval.particular - wrench).norm(), 1e-12);
    for (double alpha = -10.0; alpha <= 10.0; alpha += 0.01) {
      const Eigen::Vector4d tau = interval.particular + alpha * interval.null_vector;
      const bool admissible = (tau.array() >= low - 1e-12).all() && (tau.array() <= high + 1e-12).all();
      const bool inside = !interval.empty && alpha >= interval.alpha_min - 1e-9 && alpha <= interval.alpha_max + 1e-9;
      const bool near_edge = std::abs(alpha - interval.alpha_min) < 1e-6 || std::abs(alpha - interval.alpha_max) < 1e-6;
      if (!near_edge) {
        ASSERT_EQ(admissible, inside) << "trial " << trial << ", alpha " << alpha;
      }
    }
  }
}

// A cable whose null-space component is exactly zero takes the same tension in every solution:
// P = [e1, e2, e3, e1 + e2] gives z = (1, 1, 0, -1) / sqrt(3) (its cofactors, exactly), so cable 3
// carries m_z alone. Inside the limits [0.5, 2] N it leaves the interval to the others; outside
// them on either side no tensions are admissible.
TEST_F(CdprModelTest, ACableFixedByTheWrenchEmptiesTheIntervalWhenOutsideItsLimits) {
  PullingMap map;
  map << 1, 0, 0, 1,  //
      0, 1, 0, 1,     //
      0, 0, 1, 0;
  ASSERT_EQ(CalcPoseQuality(map).null_vector[2], 0.0);
  const TensionInterval inside = model_.CalcTensionInterval(map, Eigen::Vector3d(1.5, 1.5, 1.0));
  EXPECT_FALSE(inside.empty);
  EXPECT_DOUBLE_EQ(inside.particular[2], 1.0);
  for (const double m_z : {3.0, 0.2}) {
    SCOPED_TRACE(m_z);
    const TensionInterval fixed_outside = model_.CalcTensionInterval(map, Eigen::Vector3d(1.5, 1.5, m_z));
    EXPECT_FALSE(fixed_outside.degenerate);
    EXPECT_TRUE(fixed_outside.empty);
  }
}

// The frame check is of the platform's rotated rectangle, not of its centre or of the rectangle at
// phi = 0: the 0.16 m x 0.04 m platform reaches furthest along x, sqrt(0.08^2 + 0.02^2) = 0.0825 m
// from its centre, at phi = atan(0.02 / 0.08) = 0.245 rad. At x = 0.081 m it is inside at phi = 0
// and at 90 deg, and outside when turned by 0.245 rad either way; likewise at the top wall.
TEST_F(CdprModelTest, ThePlatformLeavesTheFrameWhenItsTurnedCornersDo) {
  const double side = model_.parameters().frame_side_m;
  const double reach = std::atan2(0.02, 0.08);
  EXPECT_TRUE(model_.PlatformInsideFrame(Eigen::Vector3d(0.081, 0.43, 0.0)));
  EXPECT_TRUE(model_.PlatformInsideFrame(Eigen::Vector3d(0.081, 0.43, M_PI / 2)));
  EXPECT_FALSE(model_.PlatformInsideFrame(Eigen::Vector3d(0.081, 0.43, reach)));
  EXPECT_FALSE(model_.PlatformInsideFrame(Eigen::Vector3d(0.081, 0.43, -reach)));
  EXPECT_TRUE(model_.PlatformInsideFrame(Eigen::Vector3d(0.43, side - 0.081, M_PI / 2)));
  EXPECT_FALSE(model_.PlatformInsideFrame(Eigen::Vector3d(0.43, side - 0.081, M_PI / 2 - reach)));
}

TEST(CdprModel, RejectsInvalidParametersListingEveryProblem) {
  CdprParameters parameters = test::DefaultConfig().robot;
  parameters.mass_kg = 0.0;
  parameters.tension_max_n = parameters.tension_min_n;
  parameters.cables[1].rail_origin_m = parameters.cables[0].rail_origin_m;
  parameters.cables[1].rail_angle_rad = parameters.cables[0].rail_angle_rad;
  EXPECT_THAT([&] { CdprModel model(parameters); },
              ThrowsMessage<std::invalid_argument>(
                  AllOf(HasSubstr("mass_kg: expected a mass > 0 kg"),
                        HasSubstr("tension_max_n: expected a maximum tension above tension_min_n"),
                        HasSubstr("the rails of cables 0 and 1 meet"))));
}

}  // namespace
}  // namespace rcdpr::cdpr
