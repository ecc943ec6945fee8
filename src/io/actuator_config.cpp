// SPDX-License-Identifier: BSD-3-Clause
#include "rrr/io/actuator_config.hpp"

#include <stdexcept>

namespace rrr {
namespace {

void check_index(int i) {
  if (i < 0 || i > 2) throw std::out_of_range("actuator index " + std::to_string(i));
}

}  // namespace

const std::string& actuator_file(const ControllerConfig& c, int i) {
  check_index(i);
  return i == 0 || !has_actuator_files(c) ? c.file : c.other_files[size_t(i - 1)].file;
}

const FuzzyScaling& actuator_scaling(const ControllerConfig& c, int i) {
  check_index(i);
  return i == 0 || c.other_scalings.empty() ? c.scaling : c.other_scalings[size_t(i - 1)];
}

ControllerConfig actuator_config(const ControllerConfig& c, int i) {
  check_index(i);
  ControllerConfig k = c;
  if (i > 0 && has_actuator_files(c)) {
    k.file = c.other_files[size_t(i - 1)].file;
    k.fis = c.other_files[size_t(i - 1)].fis;
  }
  k.scaling = actuator_scaling(c, i);
  k.other_files.clear();
  k.other_scalings.clear();
  return k;
}

void set_actuator_scaling(ControllerConfig& c, int i, const FuzzyScaling& s) {
  check_index(i);
  if (i == 0) {
    c.scaling = s;
    return;
  }
  if (c.other_scalings.empty()) c.other_scalings.assign(2, c.scaling);
  c.other_scalings[size_t(i - 1)] = s;
}

std::string actuator_phrase(const ControllerConfig& c, int i) {
  return per_actuator(c) ? "actuator " + std::to_string(i + 1) + "'s " : "";
}

}  // namespace rrr
