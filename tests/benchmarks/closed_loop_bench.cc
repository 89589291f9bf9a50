// The rCDPR closed loop (computed torque every 50 ms, sliders fixed, no noise) simulated for 10 s,
// through the ClosedLoop diagram and as a hand-written loop of the same math, with CVODE (BDF) and
// with RK4 at 1 ms. Reported as simulated seconds per wall second (items/s: 1 item = 1 simulated s).
#include <benchmark/benchmark.h>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "cdpr/closed_loop/closed_loop.h"
#include "cdpr/controllers/computed_torque_controller.h"
#include "systems/analysis/simulator.h"
#include "systems/primitives/constant_vector_source.h"

namespace rcdpr {
namespace {

constexpr double kDurationS = 10.0;
constexpr std::uint64_t kSeed = 1;

const cdpr::CdprConfig& Config() {
  static const cdpr::CdprConfig config =
      cdpr::LoadCdprConfig(std::string(RCDPR_SOURCE_DIR) + "/examples/config/default.yaml");
  return config;
}

void SimulateDiagram(benchmark::State& state, systems::IntegratorType type) {
  const cdpr::CdprConfig& config = Config();
  cdpr::ControllerBlocks blocks;
  blocks.slider = std::make_unique<systems::ConstantVectorSource>(Eigen::Vector4d::Zero());
  blocks.tension = std::make_unique<cdpr::ComputedTorqueController>(cdpr::CdprModel(config.robot), config.controller,
                                                                    config.simulation.control_period_s);
  cdpr::ClosedLoopOptions options;
  options.measurement_noise = false;
  options.log = false;
  const cdpr::ClosedLoop loop(config, std::move(blocks), options);
  systems::IntegratorConfig integrator = config.simulation.integrator;
  integrator.type = type;
  for (auto _ : state) {
    systems::Simulator simulator(loop.diagram(), nullptr, integrator);
    loop.PrepareEpisode(&simulator.get_mutable_context(), kSeed, Eigen::Vector4d::Zero());
    simulator.AdvanceTo(kDurationS);
    benchmark::DoNotOptimize(simulator.get_context().get_continuous_state().data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * kDurationS));
}

// The same closed loop without the framework: state [x, x'], tensions recomputed every control
// period from the reference and the state, the plant of eq. (2) in between.
class HandLoop {
 public:
  HandLoop()
      : config_(Config()),
        model_(config_.robot),
        distribution_(model_),
        trajectory_(cdpr::BezierTrajectorySource(model_, config_.trajectory).DrawTrajectory(kSeed)) {}

  Eigen::Matrix<double, 6, 1> Start() const {
    Eigen::Matrix<double, 6, 1> x = Eigen::Matrix<double, 6, 1>::Zero();
    x.head<3>() = trajectory_.Evaluate(0.0).pose;
    return x;
  }

  Eigen::Vector4d Control(double t, const Eigen::Matrix<double, 6, 1>& x) const {
    const cdpr::TrajectorySample reference = trajectory_.Evaluate(t);
    const auto& gains = config_.controller;
    const Eigen::Vector3d acceleration = reference.acceleration +
                                         gains.position_gain_per_s2.cwiseProduct(reference.pose - x.head<3>()) +
                                         gains.velocity_gain_per_s.cwiseProduct(reference.velocity - x.tail<3>());
    const Eigen::Vector3d wrench = model_.mass_matrix() * acceleration + model_.damping_matrix() * x.tail<3>();
    return distribution_.Solve(model_.CalcPullingMap(x.head<3>(), Eigen::Vector4d::Zero()), wrench).tensions_n;
  }

  Eigen::Matrix<double, 6, 1> Derivative(const Eigen::Matrix<double, 6, 1>& x, const Eigen::Vector4d& tensions) const {
    const Eigen::Vector3d wrench = model_.CalcPullingMap(x.head<3>(), Eigen::Vector4d::Zero()) * tensions;
    Eigen::Matrix<double, 6, 1> derivative;
    derivative.head<3>() = x.tail<3>();
    derivative.tail<3>() = model_.mass_matrix().diagonal().cwiseInverse().cwiseProduct(
        wrench - model_.damping_matrix().diagonal().cwiseProduct(x.tail<3>()));
    return derivative;
  }

  double control_period_s() const { return config_.simulation.control_period_s; }
  double step_s() const { return config_.simulation.dynamics_period_s; }
  const cdpr::CdprConfig& config() const { return config_; }

 private:
  cdpr::CdprConfig config_;
  cdpr::CdprModel model_;
  cdpr::TensionDistribution distribution_;
  cdpr::BezierTrajectory trajectory_;
};

void BM_ClosedLoopDiagramRk4(benchmark::State& state) { SimulateDiagram(state, systems::IntegratorType::kRungeKutta4); }
BENCHMARK(BM_ClosedLoopDiagramRk4)->Unit(benchmark::kMillisecond);

void BM_ClosedLoopHandRk4(benchmark::State& state) {
  const HandLoop loop;
  const long steps_per_control = std::lround(loop.control_period_s() / loop.step_s());
  const long controls = std::lround(kDurationS / loop.control_period_s());
  const double h = loop.step_s();
  for (auto _ : state) {
    Eigen::Matrix<double, 6, 1> x = loop.Start();
    for (long k = 0; k < controls; ++k) {
      const Eigen::Vector4d tensions = loop.Control(k * loop.control_period_s(), x);
      for (long j = 0; j < steps_per_control; ++j) {
        const auto k1 = loop.Derivative(x, tensions);
        const auto k2 = loop.Derivative(x + 0.5 * h * k1, tensions);
        const auto k3 = loop.Derivative(x + 0.5 * h * k2, tensions);
        const auto k4 = loop.Derivative(x + h * k3, tensions);
        x += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      }
    }
    benchmark::DoNotOptimize(x.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * kDurationS));
}
BENCHMARK(BM_ClosedLoopHandRk4)->Unit(benchmark::kMillisecond);

void BM_ClosedLoopDiagramCvode(benchmark::State& state) { SimulateDiagram(state, systems::IntegratorType::kCvodeBdf); }
BENCHMARK(BM_ClosedLoopDiagramCvode)->Unit(benchmark::kMillisecond);

// CVODE used directly, with the same settings, reinitialised at each control update.
struct CvodeData {
  const HandLoop* loop;
  Eigen::Vector4d tensions;
};

int HandRightHandSide(sunrealtype, N_Vector y, N_Vector ydot, void* user_data) {
  const auto* data = static_cast<const CvodeData*>(user_data);
  const Eigen::Map<const Eigen::Matrix<double, 6, 1>> x(N_VGetArrayPointer(y));
  Eigen::Map<Eigen::Matrix<double, 6, 1>>(N_VGetArrayPointer(ydot)) = data->loop->Derivative(x, data->tensions);
  return 0;
}

void BM_ClosedLoopHandCvode(benchmark::State& state) {
  const HandLoop loop;
  const auto& settings = loop.config().simulation.integrator;
  const long controls = std::lround(kDurationS / loop.control_period_s());
  SUNContext context;
  SUNContext_Create(nullptr, &context);
  N_Vector y = N_VNew_Serial(6, context);
  SUNMatrix jacobian = SUNDenseMatrix(6, 6, context);
  SUNLinearSolver solver = SUNLinSol_Dense(y, jacobian, context);
  void* memory = CVodeCreate(CV_BDF, context);
  CvodeData data{&loop, Eigen::Vector4d::Zero()};
  Eigen::Map<Eigen::Matrix<double, 6, 1>> x(N_VGetArrayPointer(y));
  x = loop.Start();
  CVodeInit(memory, HandRightHandSide, 0.0, y);
  CVodeSetUserData(memory, &data);
  CVodeSStolerances(memory, settings.relative_tolerance, settings.absolute_tolerance);
  CVodeSetLinearSolver(memory, solver, jacobian);
  for (auto _ : state) {
    x = loop.Start();
    for (long k = 0; k < controls; ++k) {
      const double t0 = k * loop.control_period_s(), t1 = (k + 1) * loop.control_period_s();
      data.tensions = loop.Control(t0, x);
      CVodeReInit(memory, t0, y);
      CVodeSetStopTime(memory, t1);
      sunrealtype reached;
      CVode(memory, t1, y, &reached, CV_NORMAL);
    }
    benchmark::DoNotOptimize(x.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * kDurationS));
  CVodeFree(&memory);
  SUNLinSolFree(solver);
  SUNMatDestroy(jacobian);
  N_VDestroy(y);
  SUNContext_Free(&context);
}
BENCHMARK(BM_ClosedLoopHandCvode)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace rcdpr

BENCHMARK_MAIN();
