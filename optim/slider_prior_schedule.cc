#include "optim/slider_prior_schedule.h"

#include "systems/analysis/thread_cpu_time.h"
#include "systems/framework/periodic_event.h"

namespace rcdpr::optim {

SliderPriorSchedule ComputeSliderPriorSchedule(const cdpr::CdprModel& model, const PriorConfig& config,
                                               const cdpr::BezierTrajectory& reference, double control_period_s,
                                               double duration_s, const Eigen::Vector4d& initial_sliders_m) {
  SliderPriorSchedule schedule;
  schedule.initial_sliders_m = initial_sliders_m;
  SliderPriorSolver solver(model, config);
  SliderPriorBlock::SliderHold hold{initial_sliders_m, true};
  const double start_s = systems::ThreadCpuTime();
  for (long k = 0;; ++k) {
    const double time_s = systems::PeriodicEventTime(0.0, control_period_s, k);
    if (time_s > duration_s || systems::SameInstant(time_s, duration_s)) break;
    SliderPriorBlock::Step(&solver, reference.Evaluate(time_s).pose, &hold, &schedule.statistics);
    schedule.sliders_m.push_back(hold.sliders_m);
  }
  schedule.solve_cpu_s = systems::ThreadCpuTime() - start_s;
  return schedule;
}

}  // namespace rcdpr::optim
