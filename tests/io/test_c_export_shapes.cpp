// SPDX-License-Identifier: BSD-3-Clause
// The C export of inference systems beyond the two-input, one-output shape (descriptions
// built in code: one and three inputs, three outputs) and of the exact centroid's every path
// (a partition, product-sum's closed form, the piece-by-piece integral): compiled with strict
// flags, the C returns the engine's doubles bit for bit.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include "rrr/io/c_export.hpp"
#include "support.hpp"
#include "support/compiled_c.hpp"

namespace fs = std::filesystem;
using namespace rrr;
using namespace rrr::test;

namespace {

FuzzyVariable partition(const std::string& name, int n, double range) {
  FuzzyVariable v{name, -1.0, 1.0, {}};
  const double h = 2.0 / (n - 1);
  for (int k = 0; k < n; ++k) {
    const double b = -1.0 + h * k;
    v.sets.push_back({name + std::to_string(k), SetType::Tri, {b - h, b, b + h, 0.0}});
  }
  v.lo = -range, v.hi = range;
  return v;
}

/// The system compiled as C (cc, strict, -O2 with FMA allowed where the CPU has it), loaded.
class Compiled : public CompiledC {
 public:
  Compiled(const InferenceSystem& f, const std::string& name) : CompiledC(write(f, name), name) {}

 private:
  static std::string write(const InferenceSystem& f, const std::string& name) {
    const std::string dir = scratch_path("cshape", name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    const CController c = c_controller(f, {}, 0.0, name);
    std::ofstream(dir + "/" + name + ".h") << c.header;
    std::ofstream(dir + "/" + name + ".c") << c.source;
    return dir;
  }
};

std::vector<std::array<double, 3>> points(int n) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> X(-1.2, 1.2);
  std::vector<std::array<double, 3>> p(static_cast<size_t>(n));
  for (auto& x : p) x = {X(rng), X(rng), X(rng)};
  return p;
}

}  // namespace

TEST_CASE("The C export of one- and three-input systems returns the engine's doubles",
          "[c_export]") {
  InferenceSystem::Description one;
  one.and_method = AndMethod::Prod, one.imp_method = ImpMethod::Prod;
  one.agg_method = AggMethod::Sum, one.or_method = OrMethod::Probor;
  one.inputs = {partition("e", 5, 1.0)};
  one.outputs = {partition("u", 5, 2.0)};
  for (int k = 0; k < 5; ++k) one.rules.push_back({{k + 1, 0, 0}, {k}});
  const InferenceSystem f1(one, {});
  const Compiled c1(f1, "one");
  using Fn1 = double (*)(double);
  const auto u1 = reinterpret_cast<Fn1>(c1.symbol("one_u_hat"));
  REQUIRE(u1);
  CHECK(!c1.symbol("one_tau"));  // a torque law needs the error and its rate

  InferenceSystem::Description three;
  three.inputs = {partition("e", 3, 1.0), partition("de", 4, 1.0), partition("z", 3, 1.0)};
  three.outputs = {partition("u", 7, 1.0)};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 3; ++k) three.rules.push_back({{i + 1, j + 1, k + 1}, {(i + j + k) % 7}});
  three.rules.push_back({{-1, 0, 2}, {3}, 0.5, true});  // NOT, don't care, OR, a weight
  for (const Defuzzifier z : {Defuzzifier{}, Defuzzifier{CentroidRule::Midpoint, 64}}) {
    INFO(enum_name(z.rule));
    const InferenceSystem f3(three, z);
    const Compiled c3(f3, z.rule == CentroidRule::Exact ? "three_exact" : "three_sampled");
    using Fn3 = double (*)(double, double, double);
    const auto u3 = reinterpret_cast<Fn3>(
        c3.symbol(z.rule == CentroidRule::Exact ? "three_exact_u_hat" : "three_sampled_u_hat"));
    REQUIRE(u3);
    int differ = 0;
    for (const auto& x : points(2000)) {
      differ += !(u1(x[0]) == f1.evaluate_one(x.data(), 0));
      differ += !(u3(x[0], x[1], x[2]) == f3.evaluate_one(x.data(), 0));
    }
    CHECK(differ == 0);
  }
}

TEST_CASE("The C export of several outputs and of every exact centroid path is bit for bit",
          "[c_export]") {
  // dKp: a partition (closed form); dKi: trapezoids (the piecewise integral); dKd: wide
  // triangles; under min-max, and under product-sum (dKp's and dKd's whole triangles: the
  // closed form; dKi: pieces).
  InferenceSystem::Description d;
  d.inputs = {partition("e", 3, 1.0), partition("de", 3, 1.0)};
  FuzzyVariable ki{"dKi", 0.0, 1.0, {}};
  ki.sets = {{"lo", SetType::Trap, {-0.5, 0.0, 0.2, 0.6}},
             {"hi", SetType::Trap, {0.3, 0.7, 1.0, 1.0}}};
  FuzzyVariable kd{"dKd", -1.0, 1.0, {}};
  for (int k = 0; k < 5; ++k)
    kd.sets.push_back({"d" + std::to_string(k),
                       SetType::Tri,
                       {-1.0 + 0.3 * k, -0.6 + 0.3 * k, -0.2 + 0.3 * k, 0.0}});
  d.outputs = {partition("dKp", 3, 1.0), ki, kd};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      d.rules.push_back({{i + 1, j + 1, 0}, {(i + j) / 2, i == j ? -1 : (i + j) % 2, i + j}});
  for (const bool product : {false, true}) {
    INFO((product ? "product-sum" : "min-max"));
    if (product)
      d.and_method = AndMethod::Prod, d.imp_method = ImpMethod::Prod, d.agg_method = AggMethod::Sum;
    const InferenceSystem f(d, {});
    const std::string name = product ? "gains_ps" : "gains_mm";
    const Compiled c(f, name);
    using Fn = void (*)(const double*, double*);
    const auto outputs = reinterpret_cast<Fn>(c.symbol(name + "_outputs"));
    REQUIRE(outputs);
    CHECK(c.symbol(name + "_tau"));  // two inputs: the torque of the first output
    int differ = 0;
    for (const auto& x : points(3000)) {
      double ours[3], theirs[3];
      f.evaluate(x.data(), ours);
      outputs(x.data(), theirs);
      for (int o = 0; o < 3; ++o) differ += !(ours[o] == theirs[o]);
    }
    CHECK(differ == 0);
  }
}
