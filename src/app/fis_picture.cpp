// SPDX-License-Identifier: BSD-3-Clause
#include "rrr/app/fis_picture.hpp"

#include <algorithm>
#include <vector>

#include "rrr/app/assembly.hpp"
#include "rrr/io/actuator_config.hpp"
#include "rrr/io/report_folder.hpp"

namespace rrr {

namespace {

/// The points a variable's sets are drawn at: kPictureSamples uniform ones and every set
/// parameter inside the range (a trimf's or trapmf's corners, a Gaussian's centre), sorted.
std::vector<double> sample_points(const FuzzyVariable& v) {
  std::vector<double> x;
  for (int k = 0; k < kPictureSamples; ++k)
    x.push_back(v.lo + (v.hi - v.lo) * k / (kPictureSamples - 1));
  for (const FuzzySet& s : v.sets)
    for (int k = 0; k < parameter_count(s.type); ++k)
      if (s.p[size_t(k)] > v.lo && s.p[size_t(k)] < v.hi) x.push_back(s.p[size_t(k)]);
  std::sort(x.begin(), x.end());
  x.erase(std::unique(x.begin(), x.end()), x.end());
  return x;
}

std::string numbers(const std::vector<double>& v, int digits) {
  std::string s = "[";
  for (size_t k = 0; k < v.size(); ++k) s += (k ? "," : "") + json_number(v[k], digits);
  return s + "]";
}

bool is_value(SetType t) {
  return t == SetType::Constant || t == SetType::Linear;
}

std::string variable_json(const FuzzyVariable& v) {
  const std::vector<double> x = sample_points(v);
  std::string sets = "[";
  for (size_t k = 0; k < v.sets.size(); ++k) {
    const FuzzySet& s = v.sets[k];
    std::vector<double> params(s.p.begin(), s.p.begin() + parameter_count(s.type)), mu;
    if (!is_value(s.type))
      for (const double at : x) mu.push_back(s(at));
    sets += std::string(k ? "," : "") + "{\"name\":" + json_string(s.name) +
            ",\"type\":" + json_string(enum_name(s.type)) + ",\"params\":" + numbers(params, 9) +
            ",\"mu\":" + (is_value(s.type) ? "null" : numbers(mu, 5)) + "}";
  }
  return "{\"name\":" + json_string(v.name) + ",\"range\":[" + json_number(v.lo) + "," +
         json_number(v.hi) + "],\"x\":" + numbers(x, 7) + ",\"sets\":" + sets + "]}";
}

/// A list of variables' JSON (a description's inputs, its outputs).
template <class Variables>
std::string variables_json(const Variables& variables) {
  std::string s = "[";
  for (const FuzzyVariable& v : variables) s += (s.size() > 1 ? "," : "") + variable_json(v);
  return s + "]";
}

}  // namespace

std::string fis_picture_json(const InferenceSystem::Description& d,
                             const std::function<double(double, double)>& surface, int grid) {
  // A one-input system's surface is u(x1) along both axes (its second axis its only input).
  const FuzzyVariable &a = d.inputs[0], &b = d.inputs[d.inputs.size() > 1 ? 1 : 0];
  std::vector<double> x, y, u;
  for (int i = 0; i < grid; ++i) {
    x.push_back(a.lo + (a.hi - a.lo) * i / (grid - 1));
    y.push_back(b.lo + (b.hi - b.lo) * i / (grid - 1));
  }
  for (const double xi : x)
    for (const double yj : y) u.push_back(surface(xi, yj));
  return "{\"name\":" + json_string(d.name) +
         ",\"kind\":" + json_string(d.kind == SystemKind::Sugeno ? "sugeno" : "mamdani") +
         ",\"rules\":" + std::to_string(d.rules.size()) +
         ",\"inputs\":" + variables_json(d.inputs) + ",\"outputs\":" + variables_json(d.outputs) +
         ",\"surface\":{\"n\":" + std::to_string(grid) + ",\"x\":" + numbers(x, 7) +
         ",\"y\":" + numbers(y, 7) + ",\"u\":" + numbers(u, 6) + "}}";
}

std::string fuzzy_picture_json(const ControllerConfig& c, int grid, int actuator) {
  const InferenceSystem system = make_inference_system(actuator_config(c, actuator));
  const auto& in = system.description().inputs;
  // The surface over the first two inputs, a third at the middle of its range.
  const double x3 = in.size() > 2 ? 0.5 * (in[2].lo + in[2].hi) : 0.0;
  std::string json = fis_picture_json(
      system.description(),
      [&](double x1, double x2) {
        const double x[3] = {x1, x2, x3};
        return system.evaluate_one(x, 0);
      },
      grid);
  if (has_actuator_files(c))
    json.insert(json.size() - 1,
                ",\"actuator\":" + std::to_string(actuator + 1) + ",\"actuators\":3");
  return json;
}

}  // namespace rrr
