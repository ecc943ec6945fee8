// SPDX-License-Identifier: BSD-3-Clause
// The checks of a controller's integral and model-based terms (model.md 5c, "Round-4
// decisions"): each key given must do something, and nothing is counted twice.
#include <string>

#include "rrr/control/fis_ranges.hpp"
#include "rrr/io/config_checks.hpp"

namespace rrr {
namespace {

/// The inputs of a type: fis controller and their factors, by signal ("Round-4 decisions").
void check_fis_inputs(Walker& w, const YAML::Node& root, const std::string& path,
                      const ControllerConfig& c) {
  auto fail = [&](const std::string& key, const std::string& what) {
    w.fail(node_at(root, path + "." + key), path + "." + key, Fault::Value, what);
  };
  if (!c.fis) return;
  const size_t n = c.fis->inputs.size();
  if (!c.inputs.empty() && c.inputs.size() != n) {
    fail("inputs", "lists " + std::to_string(c.inputs.size()) + " signals but '" + c.file +
                       "' has " + std::to_string(n) + " input" + (n == 1 ? "" : "s"));
    return;
  }
  const FisInputs in = fis_inputs(c);
  const std::pair<const char*, FisSignal> factors[] = {
      {"se", FisSignal::Error}, {"sce", FisSignal::Rate}, {"si", FisSignal::Integral}};
  for (const auto& [key, signal] : factors)
    if (!in.reads(signal) && node_at(root, path + ".scaling." + key))
      fail(std::string("scaling.") + key,
           std::string("scales the ") + enum_name(signal) + ", which no input of '" + c.file +
               "' reads (inputs: " + std::to_string(in.count) + ", see 'inputs')");
  if (!in.reads(FisSignal::Integral)) return;
  if (c.ki > 0.0)
    fail("ki",
         "cannot be combined with an integral input: the FIS reads the integral already (one "
         "integral per controller)");
  if (c.c0 > 0.0)
    fail("c0", "cannot be combined with an integral input: one integral per controller");
  if (c.scaling_auto)
    fail("scaling",
         "auto cannot scale an integral input: level 1 has no integral gain for it (ki is "
         "refused with an integral input); give scaling: {se, sce, si, su}");
}

/// A gain-scheduled PID's schedule names outputs of its FIS; it has no S_u (model.md 5c).
void check_schedule(Walker& w, const YAML::Node& root, const std::string& path,
                    const ControllerConfig& c) {
  auto fail = [&](const std::string& key, const std::string& what) {
    w.fail(node_at(root, path + "." + key), path + "." + key, Fault::Value, what);
  };
  if (node_at(root, path + ".scaling.su"))
    fail("scaling.su",
         "does not apply to a fis_pid controller: its torque is the PID's, the "
         "FIS's outputs change the gains");
  if (node_at(root, path + ".scaling.si"))
    fail("scaling.si",
         "does not apply to a fis_pid controller: its FIS reads the error and "
         "its rate");
  if (!c.fis) return;
  if (c.fis->inputs.size() != 2) {
    fail("file", "'" + c.file + "' has " + std::to_string(c.fis->inputs.size()) +
                     " inputs: a gain schedule's FIS reads two (the error and its rate)");
    return;
  }
  std::string outputs;
  for (const FuzzyVariable& v : c.fis->outputs) outputs += (outputs.empty() ? "" : ", ") + v.name;
  const std::pair<const char*, const std::string*> named[] = {
      {"kp", &c.schedule.kp}, {"ki", &c.schedule.ki}, {"kd", &c.schedule.kd}};
  for (const auto& [gain, name] : named)
    if (!name->empty() && schedule_output(*c.fis, *name) < 0)
      fail(std::string("schedule.") + gain,
           "'" + c.file + "' has no output named '" + *name + "' (outputs: " + outputs + ")");
}

}  // namespace

void check_control_terms(Walker& w, const YAML::Node& root, const std::string& path,
                         const ControllerConfig& c) {
  auto fail = [&](const std::string& key, const std::string& what) {
    w.fail(node_at(root, path + "." + key), path + "." + key, Fault::Value, what);
  };
  const std::string type = enum_name(c.type);
  const bool model_based =
      c.type == ControllerType::ComputedTorque || c.type == ControllerType::PdGravity;
  if (model_based && c.feedforward != Feedforward::None)
    fail("feedforward",
         "does not apply to a " + type + " controller: its law holds the model's " +
             (c.type == ControllerType::PdGravity ? "gravity torque" : "inverse dynamics") +
             " already (it would be counted twice)");
  if (c.model.present && !model_based && c.feedforward == Feedforward::None)
    fail("model", "'" + c.name + "' (" + type +
                      ") has no model terms (no computed torque, gravity or feedforward): its "
                      "model would not be used");
  if (c.ki > 0.0 && c.c0 > 0.0)
    fail("c0",
         "cannot be combined with ki: one integral per controller (c0 integrates the "
         "fuzzy output, ki the error)");
  const bool scheduled_integral = c.type == ControllerType::FisPid && !c.schedule.ki.empty();
  // Only a type that can have an integral reads the key (on others it is an unknown key).
  const bool integral_type = c.type == ControllerType::Pid || c.type == ControllerType::FisPid ||
                             c.type == ControllerType::FuzzyPd || c.type == ControllerType::Fis;
  if (integral_type && node_at(root, path + ".anti_windup") && c.ki == 0.0 && c.c0 == 0.0 &&
      !reads_integral(c) && !scheduled_integral)
    fail("anti_windup",
         "'" + c.name + "' has no integral to hold (ki and c0 are 0" +
             std::string(c.type == ControllerType::Fis ? ", and no FIS input reads the integral)"
                                                       : ")"));
  if (c.type == ControllerType::FuzzyPd && node_at(root, path + ".scaling.si"))
    fail("scaling.si",
         "scales the integral, which a fuzzy_pd does not read (its inputs are the "
         "error and its rate)");
  if ((c.type == ControllerType::Fis || c.type == ControllerType::FisPid) && c.scaling_auto &&
      c.fis) {
    // Level 1 for any FIS ("Round-4 decisions") normalises by symmetric ranges.
    if (const std::string why = level1_ranges_refusal(*c.fis, c.type != ControllerType::FisPid);
        !why.empty())
      fail("scaling", "auto cannot scale '" + c.file + "': " + why);
    else if (!fis_inputs(c).reads(FisSignal::Error))
      fail("scaling", "auto scales the error input by level 1's e_max: no input of '" + c.file +
                          "' reads the error");
    else if (!(c.kp > 0.0))
      fail("kp", "must be > 0 for scaling: auto (level 1 divides by it)");
  }
  if (c.type == ControllerType::Fis) check_fis_inputs(w, root, path, c);
  if (c.type == ControllerType::FisPid) check_schedule(w, root, path, c);
}

}  // namespace rrr
