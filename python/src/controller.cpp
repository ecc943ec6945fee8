// SPDX-License-Identifier: BSD-3-Clause
// rrrsim.controller: a controller of a config as the simulation builds it (the application
// layer's make_control_law and, for a fuzzy controller, its inference system), evaluated at
// the points a script gives.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "config.hpp"
#include "errors.hpp"
#include "rrr/app/assembly.hpp"
#include "rrr/app/level1.hpp"
#include "rrr/io/actuator_config.hpp"

namespace py = pybind11;

namespace rrrsim {

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

class Controller {
 public:
  /// loaded: a config loaded for a run (rrrsim.Config), or for the controllers alone (what
  /// `rrr-sim fis eval` loads: any of the readers' 1 to 3 inputs; rrrsim.controller of a path
  /// or dict). The torque law needs the config a run accepts: where the run refuses it, tau
  /// raises the run's error and eval still works.
  /// actuator: 1, 2 or 3, whose file and scaling eval uses (model.md 5c: one FIS per actuator;
  /// a single file serves all three); tau is every actuator's.
  Controller(const LoadedConfig& loaded, const std::string& name, int actuator)
      : actuator_(actuator) {
    if (actuator < 1 || actuator > 3)
      throw UsageError("actuator must be 1, 2 or 3 (got " + std::to_string(actuator) + ")");
    bool found = false;
    std::string names;
    for (const auto& k : loaded.config.controllers) {
      found = found || k.name == name;
      names += (names.empty() ? "" : ", ") + k.name;
    }
    if (!found)
      throw UsageError("no controller named '" + name + "' (the config has: " + names + ")");
    rrr::Config config = loaded.config;
    runnable_ = loaded.use == rrr::ConfigUse::Everything;
    if (!runnable_) {
      try {
        config = loaded.source.load(rrr::ConfigUse::Everything);
        runnable_ = true;
      } catch (const rrr::ConfigError&) {
        law_error_ = std::current_exception();
      }
    }
    for (const auto& k : config.controllers)
      if (k.name == name) config_ = k;
    // scaling: auto is resolved by level 1 (the run's config only), as a run resolves it.
    if (runnable_) {
      rrr::Assembly a = rrr::assemble(config, rrr::AssemblyScope::NominalOnly);
      const auto failed = rrr::resolve_auto_scaling(a);
      if (failed.count(name)) throw std::runtime_error(name + ": " + failed.at(name));
      for (const auto& k : a.config.controllers)
        if (k.name == name) config_ = k;
      law_ = std::make_unique<rrr::ControlLaw>(rrr::make_control_law(config_, a.model()));
    }
    // Every controller with a fuzzy system: a fis_pid's is its schedule (outputs dKp, ...).
    if (config_.type == rrr::ControllerType::FuzzyPd || config_.type == rrr::ControllerType::Fis ||
        config_.type == rrr::ControllerType::FisPid)
      system_ = std::make_unique<rrr::InferenceSystem>(
          rrr::make_inference_system(rrr::actuator_config(config_, actuator - 1)));
  }

  std::string name() const { return config_.name; }
  int actuator() const { return actuator_; }
  std::string type() const { return rrr::enum_name(config_.type); }
  bool fuzzy() const { return system_ != nullptr; }
  /// The fuzzy system's input and output names (empty lists for another controller).
  std::vector<std::string> variables(bool outputs) const {
    std::vector<std::string> out;
    if (system_)
      for (const auto& v : outputs ? system_->description().outputs : system_->description().inputs)
        out.push_back(v.name);
    return out;
  }

  /// tau for joint errors e = q_d - q and their rates (shape (3,) or (N, 3)).
  py::array_t<double> tau(const Array& e, const Array& de, const py::object& z) const {
    if (!law_) std::rethrow_exception(law_error_);
    if (!z.is_none())
      throw UsageError(config_.name + ": a " + type() + " controller has no integral state z");
    if (e.ndim() < 1 || e.shape(e.ndim() - 1) != 3 || e.ndim() > 2 || e.ndim() != de.ndim() ||
        e.size() != de.size())
      throw UsageError("tau: e and de must both have shape (3,) or (N, 3)");
    std::vector<py::ssize_t> shape(e.shape(), e.shape() + e.ndim());
    py::array_t<double> out(shape);
    const double* pe = e.data();
    const double* pde = de.data();
    double* pt = out.mutable_data();
    {
      py::gil_scoped_release release;
      const rrr::Vec3 zero = rrr::Vec3::Zero();
      for (py::ssize_t k = 0; k < e.size() / 3; ++k) {
        const rrr::Vec3 q_d(pe[3 * k], pe[3 * k + 1], pe[3 * k + 2]);
        const rrr::Vec3 dq_d(pde[3 * k], pde[3 * k + 1], pde[3 * k + 2]);
        const rrr::ControlOutput o = law_->evaluate(0.0, zero, zero, q_d, dq_d);
        for (int i = 0; i < 3; ++i) pt[3 * k + i] = o.tau(i);
      }
    }
    return out;
  }

  /// The fuzzy system's outputs at the inputs (one array per input, broadcast together as
  /// numpy does): a fuzzy_pd's normalised surface u_hat(e_hat, de_hat), an imported system's
  /// outputs in its file's units, as `rrr-sim fis eval --points` computes them. One output: an
  /// array of the broadcast shape (a float for scalar inputs); several: {output name: that}.
  py::object eval(const py::args& inputs) const {
    if (!system_)
      throw UsageError(config_.name + ": eval is for fuzzy controllers (fuzzy_pd, fis); this is " +
                       "a " + type() + " controller (its torque: tau)");
    const int n = system_->input_count(), m = system_->output_count();
    if (int(inputs.size()) != n) {
      std::string names;
      for (const std::string& v : variables(false)) names += (names.empty() ? "" : ", ") + v;
      throw UsageError("eval: " + config_.name + " takes " + std::to_string(n) + " input" +
                       (n == 1 ? "" : "s") + " (" + names + "; got " +
                       std::to_string(inputs.size()) + ")");
    }
    const py::tuple broadcast = py::module_::import("numpy").attr("broadcast_arrays")(*inputs);
    std::vector<Array> x;
    for (const py::handle a : broadcast) x.push_back(py::cast<Array>(a));
    const std::vector<py::ssize_t> shape(x[0].shape(), x[0].shape() + x[0].ndim());
    std::vector<py::array_t<double>> y;
    for (int o = 0; o < m; ++o) y.emplace_back(shape);
    std::vector<const double*> px;
    for (const Array& a : x) px.push_back(a.data());
    std::vector<double*> outs;
    for (auto& a : y) outs.push_back(a.mutable_data());
    const py::ssize_t size = x[0].size();
    {
      py::gil_scoped_release release;
      double xi[rrr::InferenceSystem::kMaxInputs], yi[rrr::InferenceSystem::kMaxOutputs];
      for (py::ssize_t k = 0; k < size; ++k) {
        for (int i = 0; i < n; ++i) xi[i] = px[size_t(i)][k];
        system_->evaluate(xi, yi);
        for (int o = 0; o < m; ++o) outs[size_t(o)][k] = yi[o];
      }
    }
    // A scalar for scalar inputs, as numpy's functions give one.
    auto result = [&](py::array_t<double>& a) -> py::object {
      if (shape.empty()) return py::float_(a.data()[0]);
      return std::move(a);
    };
    if (m == 1) return result(y[0]);
    py::dict out;
    const std::vector<std::string> names = variables(true);
    for (int o = 0; o < m; ++o) out[py::str(names[size_t(o)])] = result(y[size_t(o)]);
    return std::move(out);
  }

 private:
  rrr::ControllerConfig config_;
  int actuator_ = 1;
  bool runnable_ = false;         ///< config_ is from the config a run accepts
  std::exception_ptr law_error_;  ///< why there is no law_: the run's config error
  std::unique_ptr<rrr::ControlLaw> law_;
  std::unique_ptr<rrr::InferenceSystem> system_;
};

}  // namespace

void bind_controller(py::module_& m) {
  py::class_<Controller>(m, "_Controller")
      .def(py::init<const LoadedConfig&, const std::string&, int>(), py::arg("config"),
           py::arg("name"), py::arg("actuator") = 1)
      .def_property_readonly("name", &Controller::name)
      .def_property_readonly("actuator", &Controller::actuator)
      .def_property_readonly("type", &Controller::type)
      .def_property_readonly("fuzzy", &Controller::fuzzy)
      .def_property_readonly("inputs", [](const Controller& c) { return c.variables(false); })
      .def_property_readonly("outputs", [](const Controller& c) { return c.variables(true); })
      .def("tau", &Controller::tau, py::arg("e"), py::arg("de"), py::arg("z") = py::none())
      .def("eval", &Controller::eval);  // *inputs
}

}  // namespace rrrsim
