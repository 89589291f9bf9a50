// rcdpr.systems, the primitive blocks and the reference plant; VectorLog as NumPy arrays.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "python/src/arrays.h"
#include "python/src/bindings.h"
#include "systems/plants/mass_spring_damper.h"
#include "systems/primitives/adder.h"
#include "systems/primitives/constant_vector_source.h"
#include "systems/primitives/demultiplexer.h"
#include "systems/primitives/gain.h"
#include "systems/primitives/multiplexer.h"
#include "systems/primitives/pass_through.h"
#include "systems/primitives/random_source.h"
#include "systems/primitives/saturation.h"
#include "systems/primitives/sequence_source.h"
#include "systems/primitives/vector_log.h"
#include "systems/primitives/vector_log_sink.h"
#include "systems/primitives/zero_order_hold.h"

namespace py = pybind11;

namespace rcdpr::python {

void BindPrimitives(py::module_& m) {
  using namespace systems;

  py::class_<VectorLog>(m, "VectorLog", "A recorded time series (a copy: it does not change with the simulation).")
      .def("size", &VectorLog::size)
      .def("num_samples", &VectorLog::num_samples)
      .def("sample_times",
           [](py::object self) {
             auto times = self.cast<const VectorLog&>().sample_times();
             return ReadOnlyView(times.data(), times.size(), self);
           })
      .def(
          "data",
          [](py::object self) {
            // size x num_samples, one column per sample, column-major as the log stores it.
            auto data = self.cast<const VectorLog&>().data();
            py::array_t<double> view(
                {data.rows(), data.cols()},
                {static_cast<Eigen::Index>(sizeof(double)), static_cast<Eigen::Index>(sizeof(double) * data.rows())},
                data.data(), self);
            py::detail::array_proxy(view.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
            return view;
          },
          "size x num_samples, one column per sample (a read-only view).");

  py::class_<ConstantVectorSource, LeafSystem>(m, "ConstantVectorSource")
      .def(py::init<const Eigen::VectorXd&>(), py::arg("value"));
  py::class_<Gain, LeafSystem>(m, "Gain")
      .def(py::init<double, int>(), py::arg("k"), py::arg("size"))
      .def(py::init<const Eigen::VectorXd&>(), py::arg("k"));
  py::class_<Adder, LeafSystem>(m, "Adder").def(py::init<int, int>(), py::arg("num_inputs"), py::arg("size"));
  py::class_<Multiplexer, LeafSystem>(m, "Multiplexer")
      .def(py::init<const std::vector<int>&>(), py::arg("input_sizes"));
  py::class_<Demultiplexer, LeafSystem>(m, "Demultiplexer")
      .def(py::init<const std::vector<int>&>(), py::arg("output_sizes"));
  py::class_<PassThrough, LeafSystem>(m, "PassThrough").def(py::init<int>(), py::arg("size"));
  py::class_<ZeroOrderHold, LeafSystem>(m, "ZeroOrderHold")
      .def(py::init<double, int, double>(), py::arg("period_s"), py::arg("size"), py::arg("offset_s") = 0.0)
      .def(py::init<double, const Eigen::VectorXd&, double>(), py::arg("period_s"), py::arg("initial_value"),
           py::arg("offset_s") = 0.0);
  py::class_<Saturation, LeafSystem>(m, "Saturation")
      .def(py::init<const Eigen::VectorXd&, const Eigen::VectorXd&>(), py::arg("lower"), py::arg("upper"));
  py::class_<VectorLogSink, LeafSystem>(m, "VectorLogSink")
      .def(py::init<int, double, int>(), py::arg("size"), py::arg("publish_period_s") = 0.0,
           py::arg("reserve_samples") = 0)
      .def(
          "GetLog", [](const VectorLogSink& sink, const Context& context) { return VectorLog(sink.GetLog(context)); },
          py::arg("context"), "A copy of the log recorded in `context`.");
  py::enum_<RandomSource::Distribution>(m, "RandomDistribution")
      .value("kGaussian", RandomSource::Distribution::kGaussian)
      .value("kUniform", RandomSource::Distribution::kUniform);
  py::class_<RandomSource, LeafSystem>(m, "RandomSource")
      .def(py::init<RandomSource::Distribution, int, double>(), py::arg("distribution"), py::arg("size"),
           py::arg("sampling_period_s"));
  py::class_<SequenceSource, LeafSystem>(m, "SequenceSource")
      .def(py::init<const std::string&, std::vector<Eigen::VectorXd>, double, const Eigen::VectorXd&>(),
           py::arg("output_name"), py::arg("values"), py::arg("period_s"), py::arg("initial_value"));
  py::class_<MassSpringDamper, LeafSystem>(m, "MassSpringDamper")
      .def(py::init<double, double, double>(), py::arg("mass_kg"), py::arg("stiffness_n_per_m"),
           py::arg("damping_n_s_per_m"));
}

}  // namespace rcdpr::python
