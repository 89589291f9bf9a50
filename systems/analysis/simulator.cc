#include "systems/analysis/simulator.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "systems/analysis/cvode_integrator.h"
#include "systems/analysis/runge_kutta4_integrator.h"
#include "systems/analysis/thread_cpu_time.h"

namespace rcdpr::systems {
namespace {

// The first index whose time is not before `time_s` (within the tolerance).
long FirstIndexAtOrAfter(double offset_s, double period_s, double time_s) {
  long index = std::max(0L, static_cast<long>(std::floor((time_s - offset_s) / period_s)) - 1);
  auto before = [&](long i) {
    const double event_s = PeriodicEventTime(offset_s, period_s, i);
    return event_s < time_s && !SameInstant(event_s, time_s);
  };
  while (before(index)) ++index;
  return index;
}

// Writes `value` into discrete group `group` of `leaf` only if it differs, so that an update that
// keeps its value invalidates nothing and leaves the integrator running.
void WriteGroupIfChanged(Context* leaf, int group, const Eigen::VectorXd& value) {
  if (value != leaf->get_discrete_state(group)) leaf->get_mutable_discrete_state(group) = value;
}

// Adds one event's calls and CPU time to the entry of its system in `timings`.
void AddTiming(const System* system, long calls, double cpu_time_s, std::vector<Simulator::UpdateTiming>* timings) {
  if (calls == 0) return;
  auto found = std::find_if(timings->begin(), timings->end(), [system](const auto& t) { return t.system == system; });
  if (found == timings->end()) {
    timings->push_back({system, 0, 0.0});
    found = timings->end() - 1;
  }
  found->calls += calls;
  found->cpu_time_s += cpu_time_s;
}

std::unique_ptr<Integrator> MakeIntegrator(const System& system, const IntegratorConfig& config) {
  if (config.type == IntegratorType::kRungeKutta4) {
    return std::make_unique<RungeKutta4Integrator>(system, config.fixed_step_s, config.witness_time_tolerance_s);
  }
  CvodeIntegrator::Settings settings;
  settings.method =
      config.type == IntegratorType::kCvodeBdf ? CvodeIntegrator::Method::kBdf : CvodeIntegrator::Method::kAdams;
  settings.relative_tolerance = config.relative_tolerance;
  settings.absolute_tolerance = config.absolute_tolerance;
  settings.max_step_s = config.max_step_s;
  settings.max_steps_per_interval = config.max_steps_per_interval;
  return std::make_unique<CvodeIntegrator>(system, settings);
}

}  // namespace

Simulator::Simulator(const System& system, std::unique_ptr<Context> context, const IntegratorConfig& config)
    : system_(system), context_(context != nullptr ? std::move(context) : system.CreateDefaultContext()) {
  system_.ValidateContext(*context_, "Simulator");
  if (!context_->is_root()) throw std::invalid_argument("Simulator: the context must be a root context");
  set_integrator_config(config);
}

void Simulator::set_integrator_config(const IntegratorConfig& config) {
  if (!(std::isfinite(config.witness_time_tolerance_s) && config.witness_time_tolerance_s > 0.0)) {
    std::ostringstream message;
    message << "Simulator: the witness time tolerance must be finite and > 0 s, got "
            << config.witness_time_tolerance_s;
    throw std::invalid_argument(message.str());
  }
  integrator_ = MakeIntegrator(system_, config);
  config_ = config;
  initialized_ = false;
}

void Simulator::ResetStatistics() {
  statistics_ = {};
  integrator_steps_offset_ = integrator_->num_steps();
  derivative_evaluations_offset_ = integrator_->num_derivative_evaluations();
}

void Simulator::CollectEvents(Context* context) {
  if (context->num_subcontexts() > 0) {
    for (int i = 0; i < context->num_subcontexts(); ++i) CollectEvents(&context->get_mutable_subcontext(i));
    return;
  }
  const auto* leaf = dynamic_cast<const LeafSystem*>(&context->get_system());
  if (leaf == nullptr) return;
  for (const PeriodicDiscreteUpdate& event : leaf->periodic_discrete_updates()) {
    updates_.push_back({context, event.period_s, event.offset_s, &event, nullptr, 0,
                        Eigen::VectorXd(context->get_discrete_state(event.group).size()), nullptr});
  }
  for (const PeriodicAbstractUpdate& event : leaf->periodic_abstract_updates()) {
    updates_.push_back({context, event.period_s, event.offset_s, nullptr, &event, 0, Eigen::VectorXd(),
                        context->get_abstract_state_value(event.index).Clone()});
  }
  for (const PeriodicPublish& event : leaf->periodic_publishes()) publishes_.push_back({context, &event, 0});
  for (const PublishCallback& publish : leaf->per_step_publishes()) step_publishes_.push_back({context, &publish});
  for (const WitnessFunction& witness : leaf->witness_functions()) {
    const Eigen::Index size = witness.update ? context->get_discrete_state(witness.group).size() : 0;
    witnesses_.push_back({{context, &witness}, Eigen::VectorXd(size)});
  }
  for (const InitializationDiscreteUpdate& event : leaf->initialization_discrete_updates()) {
    initialization_updates_.push_back(
        {context, &event, Eigen::VectorXd(context->get_discrete_state(event.group).size())});
  }
}

void Simulator::Initialize() {
  updates_.clear();
  publishes_.clear();
  step_publishes_.clear();
  witnesses_.clear();
  initialization_updates_.clear();
  CollectEvents(context_.get());
  due_.clear();
  due_.reserve(updates_.size());
  pending_witness_updates_.clear();
  pending_witness_updates_.reserve(witnesses_.size());
  std::vector<ContextWitness> watched;
  for (const WitnessEvent& w : witnesses_) watched.push_back(w.witness);
  const double now_s = context_->get_time();
  for (TimedUpdate& u : updates_) u.next_index = FirstIndexAtOrAfter(u.offset_s, u.period_s, now_s);
  for (TimedPublish& p : publishes_) p.next_index = FirstIndexAtOrAfter(p.event->offset_s, p.event->period_s, now_s);
  ApplyInitializationUpdates();
  if (context_->num_continuous_states() > 0) {
    integrator_->SetWitnesses(std::move(watched));
    time_only_witnesses_.SetWitnesses({});
    integrator_->Reset(*context_);
    ++statistics_.integrator_resets;
  } else {
    integrator_->SetWitnesses({});
    time_only_witnesses_.SetWitnesses(std::move(watched));
  }
  integrator_inputs_version_ = context_->get_derivative_inputs_version();
  initialized_ = true;
  if (publish_at_initialization_) {
    DispatchPublishes(now_s, nullptr);
    return;
  }
  for (TimedPublish& p : publishes_) {
    if (SameInstant(PeriodicEventTime(p.event->offset_s, p.event->period_s, p.next_index), now_s)) ++p.next_index;
  }
}

std::vector<Simulator::UpdateTiming> Simulator::GetUpdateTimings() const {
  std::vector<UpdateTiming> timings;
  for (const TimedUpdate& u : updates_) AddTiming(&u.leaf->get_system(), u.calls, u.cpu_time_s, &timings);
  for (const WitnessEvent& w : witnesses_) {
    AddTiming(&w.witness.leaf->get_system(), w.calls, w.cpu_time_s, &timings);
  }
  return timings;
}

void Simulator::ApplyInitializationUpdates() {
  // As at an event time: every update reads the state from before any of them.
  for (InitializationUpdate& u : initialization_updates_) {
    u.next_value = u.leaf->get_discrete_state(u.event->group);
    u.event->update(*u.leaf, u.next_value);
    ++statistics_.discrete_updates;
  }
  for (InitializationUpdate& u : initialization_updates_) WriteGroupIfChanged(u.leaf, u.event->group, u.next_value);
}

void Simulator::CalcWitnessUpdate(int index) {
  WitnessEvent& w = witnesses_[index];
  const WitnessFunction& witness = *w.witness.witness;
  // A witness of a group that an earlier triggered witness also updates continues from its value.
  const Eigen::VectorXd* earlier = nullptr;
  for (int j : pending_witness_updates_) {
    if (j == index) break;
    const ContextWitness& other = witnesses_[j].witness;
    if (other.leaf == w.witness.leaf && other.witness->group == witness.group) earlier = &witnesses_[j].next_value;
  }
  if (earlier != nullptr) {
    w.next_value = *earlier;
  } else {
    w.next_value = w.witness.leaf->get_discrete_state(witness.group);
  }
  const double start_s = measure_update_time_ ? ThreadCpuTime() : 0.0;
  witness.update(*w.witness.leaf, w.next_value);
  if (measure_update_time_) {
    w.cpu_time_s += ThreadCpuTime() - start_s;
    ++w.calls;
  }
  ++statistics_.discrete_updates;
}

void Simulator::ApplyDueDiscreteUpdates(double time_s) {
  due_.clear();
  for (TimedUpdate& u : updates_) {
    if (SameInstant(PeriodicEventTime(u.offset_s, u.period_s, u.next_index), time_s)) due_.push_back(&u);
  }
  // Compute every update from the pre-update state, then write them together.
  for (TimedUpdate* u : due_) {
    const double start_s = measure_update_time_ ? ThreadCpuTime() : 0.0;
    ComputeUpdate(u);
    if (measure_update_time_) {
      u->cpu_time_s += ThreadCpuTime() - start_s;
      ++u->calls;
    }
    ++statistics_.discrete_updates;
  }
  for (int index : pending_witness_updates_) CalcWitnessUpdate(index);
  for (TimedUpdate* u : due_) {
    WriteUpdate(u);
    ++u->next_index;
  }
  for (int index : pending_witness_updates_) {
    const WitnessEvent& w = witnesses_[index];
    WriteGroupIfChanged(w.witness.leaf, w.witness.witness->group, w.next_value);
  }
  pending_witness_updates_.clear();
}

void Simulator::ComputeUpdate(TimedUpdate* u) {
  if (u->discrete != nullptr) {
    u->next_value = u->leaf->get_discrete_state(u->discrete->group);
    u->discrete->update(*u->leaf, u->next_value);
    return;
  }
  u->next_abstract->SetFrom(u->leaf->get_abstract_state_value(u->abstract->index));
  u->abstract->update(*u->leaf, u->next_abstract.get());
}

// Writes only what changed (see WriteGroupIfChanged).
void Simulator::WriteUpdate(TimedUpdate* u) {
  if (u->discrete != nullptr) {
    WriteGroupIfChanged(u->leaf, u->discrete->group, u->next_value);
    return;
  }
  if (!u->next_abstract->Equals(u->leaf->get_abstract_state_value(u->abstract->index))) {
    u->leaf->get_mutable_abstract_state_value(u->abstract->index).SetFrom(*u->next_abstract);
  }
}

void Simulator::DispatchPublishes(double time_s, const std::vector<int>* triggered) {
  for (TimedPublish& p : publishes_) {
    if (!SameInstant(PeriodicEventTime(p.event->offset_s, p.event->period_s, p.next_index), time_s)) continue;
    p.event->publish(*p.leaf);
    ++p.next_index;
    ++statistics_.publishes;
  }
  if (triggered != nullptr) {
    for (int index : *triggered) {
      const ContextWitness& w = witnesses_[index].witness;
      if (!w.witness->publish) continue;
      w.witness->publish(*w.leaf);
      ++statistics_.publishes;
    }
  }
  for (const StepPublish& p : step_publishes_) {
    (*p.publish)(*p.leaf);
    ++statistics_.publishes;
  }
  if (monitor_) monitor_(*context_);
}

double Simulator::NextEventTime(double end_time_s) const {
  // An end time that is an event's instant (within the tolerance) ends at the event's own time, so
  // that a run advanced in pieces integrates exactly the intervals of a run advanced at once.
  double next_s = end_time_s;
  auto snap = [&](double t) {
    if (SameInstant(t, end_time_s)) next_s = t;
  };
  for (const TimedUpdate& u : updates_) snap(PeriodicEventTime(u.offset_s, u.period_s, u.next_index));
  for (const TimedPublish& p : publishes_) snap(PeriodicEventTime(p.event->offset_s, p.event->period_s, p.next_index));
  auto consider = [&](double t) {
    if (t < next_s && !SameInstant(t, next_s)) next_s = t;
  };
  for (const TimedUpdate& u : updates_) consider(PeriodicEventTime(u.offset_s, u.period_s, u.next_index));
  for (const TimedPublish& p : publishes_)
    consider(PeriodicEventTime(p.event->offset_s, p.event->period_s, p.next_index));
  return next_s;
}

double Simulator::AdvanceTimeOnly(double end_time_s, const std::vector<int>** triggered) {
  if (time_only_witnesses_.empty()) {
    context_->SetTime(end_time_s);
    return end_time_s;
  }
  const double start_s = context_->get_time();
  time_only_witnesses_.EvaluateStart();
  context_->SetTime(end_time_s);
  if (!time_only_witnesses_.EvaluateEnd()) return end_time_s;
  const double reached_s = time_only_witnesses_.Bisect(start_s, end_time_s, config_.witness_time_tolerance_s,
                                                       [this](double time_s) { context_->SetTime(time_s); });
  *triggered = &time_only_witnesses_.triggered();
  return reached_s;
}

void Simulator::AdvanceTo(double end_time_s) {
  if (!initialized_) Initialize();
  double now_s = context_->get_time();
  if (!std::isfinite(end_time_s) || (end_time_s < now_s && !SameInstant(end_time_s, now_s))) {
    std::ostringstream message;
    message.precision(17);
    message << "Simulator::AdvanceTo: the end time " << end_time_s
            << " s is not finite or lies before the current time " << now_s << " s";
    throw std::invalid_argument(message.str());
  }
  const bool has_continuous_state = context_->num_continuous_states() > 0;
  while (!SameInstant(now_s, end_time_s)) {
    ApplyDueDiscreteUpdates(now_s);
    const double next_s = NextEventTime(end_time_s);
    const std::vector<int>* triggered = nullptr;
    if (has_continuous_state) {
      if (context_->get_derivative_inputs_version() != integrator_inputs_version_) {
        integrator_->Reset(*context_);
        ++statistics_.integrator_resets;
        integrator_inputs_version_ = context_->get_derivative_inputs_version();
      }
      const IntegrationResult result = integrator_->IntegrateTo(context_.get(), next_s);
      now_s = result.time_s;
      triggered = &result.triggered;
    } else {
      now_s = AdvanceTimeOnly(next_s, &triggered);
    }
    ++statistics_.steps;
    if (triggered != nullptr) {
      for (int index : *triggered) {
        ++statistics_.witness_events;
        if (witnesses_[index].witness.witness->update) pending_witness_updates_.push_back(index);
      }
    }
    DispatchPublishes(now_s, triggered);
  }
  statistics_.integrator_steps = integrator_->num_steps() - integrator_steps_offset_;
  statistics_.derivative_evaluations = integrator_->num_derivative_evaluations() - derivative_evaluations_offset_;
}

}  // namespace rcdpr::systems
