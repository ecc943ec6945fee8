// SPDX-License-Identifier: BSD-3-Clause
// Sensing and delay (model.md section 5): each part against a direct recomputation.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "rrr/app/tune.hpp"
#include "rrr/control/sensing.hpp"
#include "rrr/io/config.hpp"
#include "rrr/io/results.hpp"
#include "support.hpp"
#include "support/controllers.hpp"
#include "support/files.hpp"

namespace fs = std::filesystem;
using namespace rrr;

namespace {

/// The paper's case, sampled at 1 kHz with output at every sample, shortened to keep the
/// suite fast; `extra` adds --set overrides (e.g. sensing keys).
Config sampled_case(std::vector<std::string> extra) {
  std::vector<std::string> o{"trajectory.duration=0.5", "simulation.control_dt=1e-3",
                             "simulation.output_dt=1e-3"};
  o.insert(o.end(), extra.begin(), extra.end());
  return load_default_config(o);
}

SimulationResult run_named(const Config& c, const std::string& name) {
  return test::run_on_nominal(c, test::controller_named(c, name)).result;
}

/// A CSV text as named columns of numbers.
std::map<std::string, std::vector<double>> columns(const std::string& csv) {
  std::istringstream in(csv);
  std::string line, name;
  std::getline(in, line);
  std::vector<std::string> names;
  for (std::istringstream h(line); std::getline(h, name, ',');) names.push_back(name);
  std::map<std::string, std::vector<double>> out;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string cell;
    for (size_t k = 0; std::getline(row, cell, ','); ++k)
      out[names.at(k)].push_back(std::stod(cell));
  }
  return out;
}

/// Drops the last n comma-separated fields of every line.
std::string drop_last_columns(const std::string& csv, int n) {
  std::istringstream in(csv);
  std::string out, line;
  while (std::getline(in, line)) {
    for (int k = 0; k < n; ++k) line.erase(line.rfind(','));
    out += line + "\n";
  }
  return out;
}

using test::slurp;

}  // namespace

TEST_CASE("Sensing present but ideal changes no figure of today's files", "[sensing]") {
  // An empty `sensing` block takes the sensing path (measure, delay line) with every option
  // off: the files must equal the ideal sampled run's, plus the q_m, dq_m columns.
  const Config ideal = sampled_case({});
  const Config sensed = sampled_case({"sensing={}"});
  REQUIRE(sensed.simulation.sensing.present);
  for (const char* name : {"pd", "fuzzy_pd"}) {
    const SimulationResult a = run_named(ideal, name), b = run_named(sensed, name);
    REQUIRE(a.complete);
    REQUIRE_FALSE(a.sensed);
    REQUIRE(b.sensed);
    CHECK(drop_last_columns(trajectory_csv(b), 6) == trajectory_csv(a));
    CHECK(drop_last_columns(torques_csv(b, kFuzzyPdColumns), 6) == torques_csv(a, kFuzzyPdColumns));
    CHECK(b.rhs_evals == a.rhs_evals);
  }
  // The resolved config without sensing or friction carries neither key.
  const std::string yaml = resolved_config_yaml(ideal);
  CHECK(yaml.find("sensing") == std::string::npos);
  CHECK(yaml.find("coulomb") == std::string::npos);
  // ... and with them, written back and read again, the same config.
  const Config full = sampled_case({"sensing.encoder_counts=4096", "sensing.velocity=difference",
                                    "sensing.rate_cutoff=50", "sensing.delay_samples=1",
                                    "manipulator.motor.coulomb=0.01"});
  const std::string text = resolved_config_yaml(full);
  CHECK(resolved_config_yaml(parse_config(text, "r.yaml", ".", {})) == text);
}

TEST_CASE("Quantisation alone: q_m = r round(q / r) on the recorded samples", "[sensing]") {
  constexpr int kCounts = 4096;
  const Config c = sampled_case({"sensing.encoder_counts=4096"});
  const SimulationResult r = run_named(c, "fuzzy_pd");
  REQUIRE(r.complete);
  auto col = columns(trajectory_csv(r));
  const double step = 2.0 * kPi / kCounts;  // the encoder's resolution, reimplemented here
  long quantised = 0;
  for (size_t k = 0; k < col["t"].size(); ++k)
    for (int i = 1; i <= 3; ++i) {
      const double q = col["q" + std::to_string(i)][k];
      const double q_m = col["q_m" + std::to_string(i)][k];
      REQUIRE(q_m == step * std::round(q / step));
      REQUIRE(col["dq_m" + std::to_string(i)][k] == col["dq" + std::to_string(i)][k]);
      REQUIRE(std::abs(q_m - q) <= 0.5 * step);
      quantised += q_m != q;
    }
  REQUIRE(quantised > long(col["t"].size()));  // the encoder really rounded
}

TEST_CASE("The differenced rate and its low-pass follow their closed forms", "[sensing]") {
  constexpr double dt = 1e-3, f_c = 40.0;
  SECTION("plain backward difference of q = c t^2: v_k = c dt (2k - 1), v_0 = 0") {
    SensingSettings s;
    s.velocity = SensingSettings::Rate::Difference;
    Sensing sensing(s, dt);
    const double c = 0.7;
    for (long k = 0; k < 200; ++k) {
      const double t = k * dt;
      const Measurement m = sensing.measure(k, Vec3::Constant(c * t * t), Vec3::Zero());
      const double expected = k == 0 ? 0.0 : c * dt * (2.0 * k - 1.0);
      REQUIRE(m.dq_m(0) == Approx(expected).margin(1e-12));
    }
  }
  SECTION("low-passed ramp q = b t: w_k = b (1 - (1 - a)^k), a = 1 - exp(-2 pi f_c dt)") {
    SensingSettings s;
    s.velocity = SensingSettings::Rate::Difference;
    s.rate_cutoff = f_c;
    Sensing sensing(s, dt);
    const double b = 0.35, a = 1.0 - std::exp(-2.0 * kPi * f_c * dt);
    for (long k = 0; k < 400; ++k) {
      const Measurement m = sensing.measure(k, Vec3(b * k * dt, -b * k * dt, 0.0), Vec3::Zero());
      const double w = b * (1.0 - std::pow(1.0 - a, double(k)));
      REQUIRE(m.dq_m(0) == Approx(w).margin(1e-12));
      REQUIRE(m.dq_m(1) == Approx(-w).margin(1e-12));
      REQUIRE(m.dq_m(2) == 0.0);
    }
  }
}

TEST_CASE("A run that ends between two sampling instants takes no extra sample at its end",
          "[sensing]") {
  // duration 0.0105 s with control_dt 1e-3: the last sampling instant is 0.010 s; the row at
  // T = 0.0105 must show the measurement and the torque held since then (model.md 5: a
  // differenced rate over the 0.5 ms to T with the 1 ms divisor would be wrong).
  const Config c = sampled_case(
      {"trajectory.duration=0.0105", "sensing={velocity: difference, encoder_counts: 4096}"});
  const SimulationResult r = run_named(c, "pd");
  REQUIRE(r.complete);
  REQUIRE(r.samples.size() >= 3);
  const Sample& last = r.samples.back();
  const Sample& held = r.samples[r.samples.size() - 2];
  CHECK(last.t == Approx(0.0105));
  CHECK(held.t == Approx(0.010));
  CHECK(last.q_m == held.q_m);
  CHECK(last.dq_m == held.dq_m);
  CHECK(last.control.tau == held.control.tau);
}

TEST_CASE("A delay of d samples shifts the applied torque by exactly d samples", "[sensing]") {
  for (int d : {1, 3}) {
    const Config c = sampled_case({"sensing.delay_samples=" + std::to_string(d)});
    const SimulationResult r = run_named(c, "pd");
    REQUIRE(r.complete);
    // The PD's torque from the true state at sample k - d, recomputed from the recorded
    // errors (without noise or quantisation the controller saw the true state).
    const double kp = 10.0, kd = 1.0;
    for (size_t k = 0; k < r.samples.size(); ++k) {
      const Vec3& tau = r.samples[k].control.tau;
      if (k < size_t(d)) {
        REQUIRE(tau == Vec3::Zero());
      } else {
        const Sample& then = r.samples[k - size_t(d)];
        REQUIRE_NEAR(tau, Vec3(kp * then.control.e + kd * then.control.de), 1e-15);
      }
    }
  }
}

TEST_CASE("The noise has the configured mean and standard deviation", "[sensing]") {
  // N variates: the sample mean's standard error is sigma / sqrt(N), the sample standard
  // deviation's about sigma / sqrt(2 N); 4 standard errors fail a correct generator with
  // probability 6e-5 (and the seed is fixed, so the test is deterministic).
  constexpr double kBound = 4.0;
  auto check = [&](const std::vector<double>& x, double sigma) {
    const double n = double(x.size());
    double mean = 0.0, var = 0.0;
    for (double v : x) mean += v / n;
    for (double v : x) var += (v - mean) * (v - mean) / (n - 1.0);
    CHECK(std::abs(mean) < kBound * sigma / std::sqrt(n));
    CHECK(std::abs(std::sqrt(var) - sigma) < kBound * sigma / std::sqrt(2.0 * n));
  };
  SECTION("the generator itself, every actuator and channel") {
    for (int i = 0; i < 3; ++i)
      for (int channel = 0; channel < 2; ++channel) {
        std::vector<double> x;
        for (long k = 0; k < 50000; ++k) x.push_back(gaussian(7, i, k, channel));
        check(x, 1.0);
      }
  }
  SECTION("as applied in a run: q_m - q and dq_m - dq") {
    const double sigma_q = 2e-4, sigma_dq = 5e-3;
    const Config c =
        sampled_case({"sensing.angle_noise=2e-4", "sensing.rate_noise=5e-3", "sensing.seed=11"});
    const SimulationResult r = run_named(c, "pd");
    REQUIRE(r.complete);
    std::vector<double> nq, ndq;
    double cross = 0.0;  // angle and rate noise are independent
    for (const Sample& x : r.samples)
      for (int i = 0; i < 3; ++i) {
        nq.push_back(x.q_m(i) - x.q(i));
        ndq.push_back(x.dq_m(i) - x.dq(i));
        cross += nq.back() * ndq.back() / (sigma_q * sigma_dq);
      }
    check(nq, sigma_q);
    check(ndq, sigma_dq);
    CHECK(std::abs(cross / double(nq.size())) < kBound / std::sqrt(double(nq.size())));
  }
}

TEST_CASE("Noise depends only on (seed, actuator, sample, channel)", "[sensing]") {
  CHECK(gaussian(3, 1, 17, 0) == gaussian(3, 1, 17, 0));
  CHECK(gaussian(3, 1, 17, 0) != gaussian(4, 1, 17, 0));
  CHECK(gaussian(3, 1, 17, 0) != gaussian(3, 2, 17, 0));
  CHECK(gaussian(3, 1, 17, 0) != gaussian(3, 1, 18, 0));
  CHECK(gaussian(3, 1, 17, 0) != gaussian(3, 1, 17, 1));
}

TEST_CASE("A noisy tune gives the same files for 1 and 2 threads", "[sensing][tuning]") {
  auto cfg = [](int threads) {
    return load_default_config(
        {"trajectory.duration=0.4", "simulation.control_dt=1e-3", "simulation.output_dt=2e-3",
         "sensing.encoder_counts=4096", "sensing.angle_noise=1e-4", "sensing.velocity=difference",
         "sensing.rate_cutoff=100", "sensing.delay_samples=1", "manipulator.motor.coulomb=0.01",
         "tuning.population=8", "tuning.generations=3", "tuning.monte_carlo.count=2",
         "tuning.monte_carlo.vary_noise_seed=true", "tuning.threads=" + std::to_string(threads)});
  };
  std::string dirs[2];
  for (int k = 0; k < 2; ++k) {
    dirs[k] = std::string(TEST_TMP_DIR) + "/sensing-tune-" + std::to_string(::getpid()) + "-" +
              std::to_string(k + 1);
    fs::remove_all(dirs[k]);
    TuneOptions o;
    o.dir = dirs[k];
    tune(cfg(k + 1), o);
  }
  for (const char* f : {"tuned.yaml", "history.csv"})  // summary.csv has wall times
    CHECK(slurp(dirs[0] + "/" + f) == slurp(dirs[1] + "/" + f));
  CHECK(slurp(dirs[0] + "/tuned.yaml").find("sensing:") != std::string::npos);
  // Monte Carlo draws sense with their own noise seeds.
  const std::vector<Scenario> sc = make_scenarios(cfg(1));
  REQUIRE(sc.size() == 3);
  CHECK(sc[1].simulation.sensing.seed == sc[0].simulation.sensing.seed + 1);
  CHECK(sc[2].simulation.sensing.seed == sc[0].simulation.sensing.seed + 2);
}
