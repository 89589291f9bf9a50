#pragma once

// The binding functions of the module rcdpr._rcdpr, one per source file, each filling one
// submodule (rcdpr.systems, rcdpr.diagrams, ...) in the order of the library's dependencies.

#include <pybind11/pybind11.h>

namespace rcdpr::python {

void BindFramework(pybind11::module_& systems);        // System, LeafSystem, Context, ports (framework_py.cc)
void BindAnalysis(pybind11::module_& systems);         // Simulator, integrators (analysis_py.cc)
void BindPrimitives(pybind11::module_& systems);       // primitives, MassSpringDamper (primitives_py.cc)
void BindDiagrams(pybind11::module_& diagrams);        // DiagramBuilder, Diagram (diagrams_py.cc)
void BindLearning(pybind11::module_& learning);        // environments, actors (learning_py.cc)
void BindCdpr(pybind11::module_& cdpr);                // configuration, model, rCDPR blocks (cdpr_py.cc)
void BindCdprClosedLoop(pybind11::module_& cdpr);      // ClosedLoop, EpisodeMetrics (closed_loop_py.cc)
void BindCdprLearning(pybind11::module_& cdpr);        // agents, an agent's environment (cdpr_learning_py.cc)
void BindOptim(pybind11::module_& optim);              // slider priors (optim_py.cc)
void BindExperiments(pybind11::module_& experiments);  // registry, runs (experiments_py.cc)
void BindRobustness(pybind11::module_& experiments);   // robustness studies (robustness_py.cc)

}  // namespace rcdpr::python
