// SPDX-License-Identifier: BSD-3-Clause
// The checks of a controller's integral and model-based terms (model.md 5c, "Round-4
// decisions"): each key given must do something, and nothing is counted twice.
#include <string>

#include "rrr/control/fis_ranges.hpp"
#include "rrr/io/actuator_config.hpp"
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
  for (const std::string& scaling : scaling_keys(root, path))
    for (const auto& [key, signal] : factors)
      if (!in.reads(signal) && node_at(root, path + "." + scaling + "." + key))
        fail(scaling + "." + key,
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
  for (const std::string& scaling : scaling_keys(root, path)) {
    if (node_at(root, path + "." + scaling + ".su"))
      fail(scaling + ".su",
           "does not apply to a fis_pid controller: its torque is the PID's, the "
           "FIS's outputs change the gains");
    if (node_at(root, path + "." + scaling + ".si"))
      fail(scaling + ".si",
           "does not apply to a fis_pid controller: its FIS reads the error and "
           "its rate");
  }
  // Every actuator's file (model.md 5c): two inputs, and the outputs the schedule names.
  for (int i = 0; i < 3; ++i) {
    const ControllerConfig a = actuator_config(c, i);
    if (!a.fis) continue;
    if (a.fis->inputs.size() != 2) {
      fail(file_key(c, i), "'" + a.file + "' has " + std::to_string(a.fis->inputs.size()) +
                               " inputs: a gain schedule's FIS reads two (the error and its rate)");
      continue;
    }
    std::string outputs;
    for (const FuzzyVariable& v : a.fis->outputs) outputs += (outputs.empty() ? "" : ", ") + v.name;
    const std::pair<const char*, const std::string*> named[] = {
        {"kp", &c.schedule.kp}, {"ki", &c.schedule.ki}, {"kd", &c.schedule.kd}};
    for (const auto& [gain, name] : named)
      if (!name->empty() && schedule_output(*a.fis, *name) < 0)
        fail(std::string("schedule.") + gain,
             "'" + a.file + "' has no output named '" + *name + "' (outputs: " + outputs + ")");
    if (!has_actuator_files(c)) break;
  }
}

/// The three files of a controller with one per actuator read the same signals: the same
/// input count (inputs: is one list for all three, model.md 5c).
void check_actuator_files(Walker& w, const YAML::Node& root, const std::string& path,
                          const ControllerConfig& c) {
  if (!has_actuator_files(c) || !c.fis) return;
  const size_t n = c.fis->inputs.size();
  for (int i = 1; i < 3; ++i) {
    const ControllerConfig::ActuatorFile& f = c.other_files[size_t(i - 1)];
    if (!f.fis || f.fis->inputs.size() == n) continue;
    const std::string key = path + "." + file_key(c, i);
    w.fail(node_at(root, key), key, Fault::Value,
           "'" + f.file + "' has " + std::to_string(f.fis->inputs.size()) + " inputs but '" +
               c.file + "' (actuator 1's) has " + std::to_string(n) +
               ": the three files must read the same signals (inputs)");
  }
}

/// Level 1 for any FIS normalises each actuator's file by its own symmetric ranges ("Round-4
/// decisions").
void check_level1_ranges(Walker& w, const YAML::Node& root, const std::string& path,
                         const ControllerConfig& c) {
  auto fail = [&](const std::string& key, const std::string& what) {
    w.fail(node_at(root, path + "." + key), path + "." + key, Fault::Value, what);
  };
  for (int i = 0; i < 3; ++i) {
    const ControllerConfig a = actuator_config(c, i);
    if (!a.fis) continue;
    if (const std::string why = level1_ranges_refusal(*a.fis, c.type != ControllerType::FisPid);
        !why.empty())
      fail("scaling", "auto cannot scale '" + a.file + "': " + why);
    if (!has_actuator_files(c)) break;
  }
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
  for (const std::string& scaling : scaling_keys(root, path))
    if (c.type == ControllerType::FuzzyPd && node_at(root, path + "." + scaling + ".si"))
      fail(scaling + ".si",
           "scales the integral, which a fuzzy_pd does not read (its inputs are the "
           "error and its rate)");
  if ((c.type == ControllerType::Fis || c.type == ControllerType::FisPid) && c.scaling_auto &&
      c.fis) {
    check_level1_ranges(w, root, path, c);
    if (!fis_inputs(c).reads(FisSignal::Error))
      fail("scaling", "auto scales the error input by level 1's e_max: no input of '" + c.file +
                          "' reads the error");
    else if (!(c.kp > 0.0))
      fail("kp", "must be > 0 for scaling: auto (level 1 divides by it)");
  }
  check_actuator_files(w, root, path, c);
  if (c.type == ControllerType::Fis) check_fis_inputs(w, root, path, c);
  if (c.type == ControllerType::FisPid) check_schedule(w, root, path, c);
}

std::vector<std::string> scaling_keys(const YAML::Node& root, const std::string& path) {
  if (!node_at(root, path + ".scaling").IsSequence()) return {"scaling"};
  return {"scaling.0", "scaling.1", "scaling.2"};
}

std::string file_key(const ControllerConfig& c, int i) {
  return has_actuator_files(c) ? "file." + std::to_string(i) : "file";
}

}  // namespace rrr
