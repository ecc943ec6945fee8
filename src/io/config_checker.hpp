// SPDX-License-Identifier: BSD-3-Clause
// The semantic checks' shared parts (config_checks.cpp): the checker and its rules, whose
// work bounds are in config_check_work.cpp and whose names are in config_check_names.cpp.
#pragma once

#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "rrr/io/config_walker.hpp"

namespace rrr {

/// Longest controller or scenario name: a run writes `controller@scenario/` folders, and
/// two names, the '@' and a temporary's suffix must fit the file system's 255-byte names.
constexpr size_t kMaxNameChars = 100;

/// Equal as file names on a case-insensitive file system too.
bool same_name(const std::string& a, const std::string& b);

/// Checks of one config against the nodes they are placed at.
struct Checker {
  Walker& w;
  const YAML::Node& root;

  /// Every check here is of values (a range that depends on another key, a rule across keys).
  /// A fault found twice (a scenario's run shares the nominal settings at fault) is one line.
  void fail(const std::string& path, const std::string& what);
  /// One rule for waypoints and CSV poses: the path ends within the trajectory's duration.
  void last_time(const std::string& path, const TrajectoryConfig& t);
  /// Of the keys a rule reads, the one to blame: the first a --set gave (the user has just
  /// changed it, the file's value was fine before), else the first the file gives (a
  /// default the user never wrote is no place to point at), else the first.
  std::string blamed(std::initializer_list<std::string> keys) const;
  /// A scenario's own duration: the nominal run passed the same settings, so it is the
  /// scenario's duration that asks too much.
  static bool own_duration(const std::string& duration_key) {
    return duration_key != "trajectory.duration";
  }
  /// A rule between a setting and a duration: which of the two to blame.
  std::string blame(const std::string& key, const std::string& duration_key) const {
    return own_duration(duration_key) ? blamed({duration_key, key}) : blamed({key, duration_key});
  }

  // Work bounds (config_check_work.cpp).

  /// The cost of one evaluation of c (at path): a sampled centroid's points (at most
  /// kMaxInferenceSamples) and its rules x points (at most kMaxRuleSamples).
  /// file_key: the key of c's file at path ("file", or "file.<i>" of a list of three).
  void inference_cost(const std::string& path, const ControllerConfig& c,
                      const std::string& file_key = "file");
  /// The runs the config asks for: a tune's population x generations x scenarios (the
  /// nominal case, the listed ones, the Monte Carlo draws), `run --scenarios`' controllers x
  /// scenarios; at most kMaxRuns.
  void runs(const Config& c);
  /// The output and control periods against the duration (duration_key: where it is set).
  void periods(const std::string& duration_key, double duration, const SimulationSettings& sim,
               const std::string& control_dt_key);
  /// The oscillations along a run of trajectory tc (at path): a circle's turns and each
  /// open-loop controller's sine torque periods (of the components it drives), with the key
  /// that sets each.
  static std::vector<std::pair<std::string, double>> oscillations(
      const std::string& path, const TrajectoryConfig& tc,
      const std::vector<ControllerConfig>& controllers);
  /// The work budget (simulation.max_steps) against the steps a run needs at least, known
  /// before it starts: every integrator ends a step at each control instant, rk4 also at
  /// each output instant and takes duration / step steps, an adaptive one takes at least
  /// duration / max_step; `periods` is the number of oscillations (circle turns, sine
  /// torque periods) along the run, each needing at least kMinStepsPerPeriod adaptive
  /// steps. Blames the key that asks for the most steps (or the --set among its keys).
  void budget(const std::string& duration_key, double duration, const SimulationSettings& sim,
              const std::string& control_dt_key,
              const std::vector<std::pair<std::string, double>>& periods);

  // Names (config_check_names.cpp).

  /// A controller's or scenario's name names a folder of the run (`name/` or
  /// `controller@scenario/`): letters, digits, '_', '-', '.', not '.' or '..', not the
  /// manifest's `.rrr-sim` (nor a name of its family), no temporary's ".tmp-", short enough,
  /// and none of the
  /// entries a run writes beside the controller folders (compared ignoring case, as a
  /// case-insensitive file system would). `folder` says what the folder is.
  void folder_name(const std::string& key, const std::string& name, const std::string& folder);
  /// The names a tune derives from the tuned controller's (tune.cpp): tuned.yaml holds it
  /// renamed `<name>_tuned`, and `run DIR/tuned.yaml`, `rrr-sim report` and a Pareto point's
  /// reproduction load that file, so the new name must load: no longer than kMaxNameChars and
  /// no other controller's (ignoring case, as unique_names). The summary's rows (pd,
  /// fuzzy_pd_uniform, fuzzy_pd_paper, `<name>_level1`, `<name>_tuned`) are fixed or end in
  /// `_level1` or `_tuned`, so they never repeat one another, and name no folder. Only the tune
  /// checks this: tuned.yaml itself would fail it once `<name>_tuned_tuned` is too long.
  void tuned_name(const TuningConfig& t, const std::vector<ControllerConfig>& controllers);
  /// Two entries of a list with one name (ignoring case: one folder on a case-insensitive
  /// file system): the later is blamed, or the earlier when a --set renamed it.
  template <typename T>
  void unique_names(const std::vector<T>& list, const std::string& path) {
    for (size_t k = 0; k < list.size(); ++k)
      for (size_t j = 0; j < k; ++j)
        if (!list[k].name.empty() && same_name(list[j].name, list[k].name)) {
          const std::string later = path + "." + std::to_string(k) + ".name";
          const std::string earlier = path + "." + std::to_string(j) + ".name";
          if (blamed({later, earlier}) == later)
            fail(later, "repeats the name '" + list[j].name + "' of " + earlier);
          else
            fail(earlier, "repeats the name '" + list[k].name + "' of " + later);
          break;
        }
  }

  // Rules across fields (config_checks.cpp).

  void sensing(const std::string& path, const SensingSettings& z);
  void controller(const std::string& path, const ControllerConfig& c);
  void tuning(const TuningConfig& t, const SimulationSettings& nominal,
              const TrajectoryConfig& nominal_trajectory,
              const std::vector<ControllerConfig>& controllers);
  /// Sensing exists only for a sampled controller: the nominal case and every scenario that
  /// has sensing (its own or the nominal one) must sample at a control_dt > 0.
  void sensing_period(const Config& c);
};

}  // namespace rrr
