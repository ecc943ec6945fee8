// SPDX-License-Identifier: BSD-3-Clause
#include "rrr/io/actuator_tuning.hpp"

#include <algorithm>

#include "rrr/io/actuator_config.hpp"
#include "rrr/io/tuned_parameters.hpp"

namespace rrr {

bool per_actuator_tuned(const ControllerConfig& c) {
  return (c.type == ControllerType::Fis || c.type == ControllerType::FisPid) && per_actuator(c);
}

std::vector<std::string> actuator_mf_names(const std::vector<std::string>& mf, int i, bool& none) {
  std::vector<std::string> own;
  for (const std::string& name : mf) {
    const bool prefixed =
        name.size() > 3 && name[0] == 'a' && name[1] >= '1' && name[1] <= '3' && name[2] == '.';
    if (!prefixed)
      own.push_back(name);
    else if (name[1] - '1' == i)
      own.push_back(name.substr(3));
  }
  none = !mf.empty() && own.empty();
  return own;
}

GeneLayout actuator_gene_layout(const TuningConfig& t, const ControllerConfig& c,
                                const FuzzyScaling& scaling,
                                const std::vector<FuzzyScaling>& others) {
  const GeneGroups groups = genes_of(t, c);
  GeneLayout l;
  l.groups = groups;
  l.level1 = scaling;
  l.gain_octaves = t.gain_octaves;
  for (int i = 0; i < 3; ++i) {
    TuningConfig own = t;
    bool none = false;
    own.mf = actuator_mf_names(t.mf, i, none);
    own.genes = groups;
    // The gains are the controller's: actuator 1's layout holds them.
    auto drop = [&](GeneGroup g) {
      own.genes.erase(std::remove(own.genes.begin(), own.genes.end(), g), own.genes.end());
    };
    if (i > 0) drop(GeneGroup::Gains);
    if (none) drop(GeneGroup::Mf);
    const FuzzyScaling& reference =
        i == 0 ? scaling : (others.empty() ? actuator_scaling(c, i) : others[size_t(i - 1)]);
    // An actuator left without genes still holds its reference (no genes, dimension 0).
    GeneLayout a =
        own.genes.empty()
            ? GeneLayout{{}, reference, c.error, c.rate, {}, t.gain_octaves, nullptr, {}, {}, {}}
            : gene_layout(own, actuator_config(c, i), reference);
    l.actuators.push_back(std::move(a));
  }
  return l;
}

ControllerConfig with_actuator_candidates(const ControllerConfig& c, const std::string& name,
                                          const Candidate& x) {
  ControllerConfig k = with_candidate(actuator_config(c, 0), name, x.actuators.front());
  k.other_scalings = c.other_scalings;
  // A tuned system makes the actuators' files differ even when one file served all three.
  bool files = has_actuator_files(c);
  for (const Candidate& a : x.actuators) files = files || a.system;
  k.other_files.clear();
  for (int i = 1; i < 3; ++i) {
    const ControllerConfig a = with_candidate(actuator_config(c, i), name, x.actuators[size_t(i)]);
    if (files) k.other_files.push_back({a.file, a.fis});
    set_actuator_scaling(k, i, a.scaling);
  }
  // The gains are actuator 1's candidate's (with_candidate set them on k).
  return k;
}

}  // namespace rrr
