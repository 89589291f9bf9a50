// rcdpr.learning: environments (the Environment interface, DiagramEnv with Python hooks, the
// pendulum) and trained actors (ActorPolicy). The Gymnasium-style wrapper is
// pure Python (rcdpr/gym.py).
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include "experiments/config/learning_config.h"
#include "learning/environments/diagram_env.h"
#include "learning/environments/environment.h"
#include "learning/environments/pendulum_env.h"
#include "learning/networks/actor_policy.h"
#include "python/src/bindings.h"
#include "python/src/lent_objects.h"
#include "python/src/ownership.h"
#include "python/src/port_mimic.h"

namespace py = pybind11;

namespace rcdpr::python {
namespace {

using learning::DiagramEnv;
using learning::Environment;

// The diagram a DiagramEnv hook receives, as a Python object (the diagram's own: the environment
// took it from Python, and its Python object keeps the environment alive).
py::object View(const diagrams::Diagram& diagram) { return py::cast(&diagram, py::return_value_policy::reference); }

// Calls a hook with the diagram and its root context, lent for the call (python/src/lent_objects.h).
template <class... Args>
py::object CallHook(const py::function& hook, const char* name, const diagrams::Diagram& diagram,
                    const systems::Context& root, Args... args) {
  return CallWithLentContext(root, name, [&](py::handle context) { return hook(View(diagram), context, args...); });
}

DiagramEnv::Hooks MakeHooks(py::function reset, py::function terminated, py::function truncated,
                            std::optional<py::function> termination_reward, std::optional<py::function> after_step) {
  DiagramEnv::Hooks hooks;
  hooks.reset = [reset](const diagrams::Diagram& diagram, systems::Context* root, std::uint64_t seed) {
    CallHook(reset, "DiagramEnv's reset hook", diagram, *root, seed);
  };
  hooks.terminated = [terminated](const diagrams::Diagram& diagram, const systems::Context& root) {
    return CallHook(terminated, "DiagramEnv's terminated hook", diagram, root).cast<bool>();
  };
  hooks.truncated = [truncated](const diagrams::Diagram& diagram, const systems::Context& root, int steps) {
    return CallHook(truncated, "DiagramEnv's truncated hook", diagram, root, steps).cast<bool>();
  };
  if (termination_reward) {
    hooks.termination_reward = [f = *termination_reward](const diagrams::Diagram& diagram, const systems::Context& root,
                                                         int steps) {
      return CallHook(f, "DiagramEnv's termination_reward hook", diagram, root, steps).cast<double>();
    };
  }
  if (after_step) {
    hooks.after_step = [f = *after_step](const diagrams::Diagram& diagram, const systems::Context& root) {
      CallHook(f, "DiagramEnv's after_step hook", diagram, root);
    };
  }
  return hooks;
}

void BindEnvironments(py::module_& m) {
  py::class_<Environment>(m, "Environment",
                          "A Markov decision process with a box action space (learning/environments/environment.h). "
                          "Reset and Step return copies; rcdpr.gym.Env gives it the Gymnasium API.")
      .def("observation_size", &Environment::observation_size)
      .def("action_size", &Environment::action_size)
      .def("action_low", &Environment::action_low)
      .def("action_high", &Environment::action_high)
      .def(
          "Reset", [](Environment& env, std::uint64_t seed) { return Eigen::VectorXd(env.Reset(seed)); },
          py::arg("seed"))
      .def(
          "Step",
          [](Environment& env, const Eigen::VectorXd& action) {
            const learning::StepResult& result = env.Step(action);
            return py::make_tuple(Eigen::VectorXd(result.observation), result.reward, result.terminated,
                                  result.truncated);
          },
          py::arg("action"), "(observation, reward, terminated, truncated)");

  py::class_<DiagramEnv, Environment>(m, "DiagramEnv", py::dynamic_attr(),
                                      "A diagram with input 'action' and outputs 'observation' and 'reward' as an "
                                      "MDP (learning/environments/diagram_env.h); it takes the diagram over. Hooks: "
                                      "reset(diagram, context, seed), terminated(diagram, context) -> bool, "
                                      "truncated(diagram, context, steps) -> bool, optional "
                                      "termination_reward(diagram, context, steps) -> float and "
                                      "after_step(diagram, context).")
      .def(
          "__init__",
          [](py::detail::value_and_holder& v_h, py::object diagram, double step_period_s,
             const systems::IntegratorConfig& integrator, const Eigen::VectorXd& action_low,
             const Eigen::VectorXd& action_high, py::function reset, py::function terminated, py::function truncated,
             std::optional<py::function> termination_reward, std::optional<py::function> after_step) {
            py::handle self(reinterpret_cast<PyObject*>(v_h.inst));
            DiagramEnv::Hooks hooks = MakeHooks(reset, terminated, truncated, termination_reward, after_step);
            // Validated on a mimic of the diagram first (port_mimic.h), then built with the diagram.
            DiagramEnv(MakeDiagramMimic(diagram.cast<const diagrams::Diagram&>()), step_period_s, integrator,
                       action_low, action_high, hooks);
            std::unique_ptr<diagrams::Diagram> taken(
                static_cast<diagrams::Diagram*>(TakeSystem(diagram, self).release()));
            v_h.value_ptr() =
                new DiagramEnv(std::move(taken), step_period_s, integrator, action_low, action_high, std::move(hooks));
          },
          py::detail::is_new_style_constructor(), py::arg("diagram"), py::arg("step_period_s"), py::arg("integrator"),
          py::arg("action_low"), py::arg("action_high"), py::arg("reset"), py::arg("terminated"), py::arg("truncated"),
          py::arg("termination_reward") = py::none(), py::arg("after_step") = py::none())
      .def("diagram", &DiagramEnv::diagram, py::return_value_policy::reference_internal)
      .def("context", &DiagramEnv::context, py::return_value_policy::reference_internal)
      .def("step_period_s", &DiagramEnv::step_period_s);

  py::class_<learning::PendulumEnv, Environment>(m, "PendulumEnv", "Gym's Pendulum-v1, hand-written.")
      .def(py::init<>());

  py::class_<experiments::LearningConfig>(m, "LearningConfig", "The section 'learning' (in part).")
      .def_readwrite("max_position_error_m", &experiments::LearningConfig::max_position_error_m)
      .def_readwrite("termination_reward_per_step", &experiments::LearningConfig::termination_reward_per_step)
      .def_readwrite("evaluation_trajectories", &experiments::LearningConfig::evaluation_trajectories)
      .def_readwrite("first_evaluation_seed", &experiments::LearningConfig::first_evaluation_seed);
}

void BindActors(py::module_& m) {
  py::class_<learning::ActorPolicy>(m, "ActorPolicy",
                                    "A trained deterministic policy (a policy file): action = "
                                    "center + half_range * tanh-actor(observation).")
      .def_static("Load", py::overload_cast<const std::string&>(&learning::ActorPolicy::Load), py::arg("path"))
      .def("Save", &learning::ActorPolicy::Save, py::arg("path"))
      .def("observation_size", &learning::ActorPolicy::observation_size)
      .def("action_size", &learning::ActorPolicy::action_size)
      .def(
          "metadata", [](const learning::ActorPolicy& policy) { return policy.metadata().strings; },
          "The policy's string metadata (agent, robot, ...).")
      .def(
          "CalcAction",
          [](learning::ActorPolicy& policy, const Eigen::VectorXd& observation) {
            if (observation.size() != policy.observation_size()) {
              throw std::invalid_argument("ActorPolicy::CalcAction: expected an observation of size " +
                                          std::to_string(policy.observation_size()) + ", got " +
                                          std::to_string(observation.size()));
            }
            Eigen::VectorXd action(policy.action_size());
            policy.CalcAction(observation, action);
            return action;
          },
          py::arg("observation"), "The action for one (normalised, as the environment gives it) observation.");
}

}  // namespace

void BindLearning(py::module_& m) {
  BindEnvironments(m);
  BindActors(m);
}

}  // namespace rcdpr::python
