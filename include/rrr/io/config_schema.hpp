// SPDX-License-Identifier: BSD-3-Clause
// The config's schema: one description per section of every key, its type, its bound, its
// variant and when it is written, visited by three archives (Drake's Serialize(Archive*)
// idea): the reader (config_reader.cpp) reads and type-checks through it, the writer
// (config_writer.cpp) writes the resolved config through it, and the key lister
// (config_keys.cpp) lists every dotted key from it. So the three cannot disagree.
//
// An archive A offers, for a key of the current mapping:
//   number(key, double&, Bound), integer(key, int&, min), unsigned_integer(key, uint64&),
//   boolean(key, bool&), choice(key, Enum&), text(key, string&) (free text, written quoted),
//   vec(key, Eigen vector&, Bound), signs(key, array<int, 3>&), breakpoints(key, Breakpoints&),
//   waypoints(key, times, poses), csv_rows(key, columns, first_zero, file, times, rows),
//   gene_groups(key, GeneGroups&) (tuning.genes: one group or a list, config_genes.hpp),
//   signals(key, vector<FisSignal>&) (a FIS's inputs: a list of signal words),
//   words(key, vector<string>&) (a list of names: tuning.mf),
//   fis_file(key, file, output, system, centroid, others) (an imported controller's .fis or
//   .fll, or a list of three, one per actuator (others: actuators 2 and 3's); the reader sets
//   the centroid to the file's tool's, the default of inference.centroid);
//   map(key, Style, fn), optional_map(key, Style, bool& present, fn),
//   auto_or_map(key, bool& is_auto, fn), auto_map_or_list(key, bool& is_auto, T& first,
//   vector<T>& others, fn(archive, T&)) ('auto', one mapping, or a list of three: first and
//   the two others), keyword_or_number(key, word, bool& is_word, double&,
//   Bound), list(key, noun, vector<T>&, fn(archive, T&));
//   require(key); include(cond): true for the reader and the lister, cond for the writer (a
//   key written only when it says something); cases(selector, value, OtherKeys, phrase, fn):
//   the keys that depend on a selector's value (fn(value) for the reader and the writer,
//   fn(each value) for the lister). Checks across fields live in config_checks.cpp.
#pragma once

#include <cmath>

#include "rrr/io/config.hpp"
#include "rrr/io/config_genes.hpp"
#include "rrr/io/config_walker.hpp"

namespace rrr::schema {

/// How the writer lays out a mapping: one key a line, or `{a: 1, b: 2}`.
enum class Style { Block, Flow };

/// What a key of another variant is: not known at all (a controller's keys follow its type),
/// or known but not applicable ("does not apply to a line trajectory").
enum class OtherKeys { Unknown, DoesNotApply };

template <class A>
void visit(A& a, LinkInertia& l) {
  a.number("mass", l.mass, positive);
  a.number("com", l.com, non_negative);
  a.number("inertia", l.inertia, non_negative);
}

template <class A>
void visit(A& a, Manipulator& m) {
  a.number("base_side", m.base_side, positive);
  a.number("l1", m.l1, positive);
  a.number("l2", m.l2, positive);
  a.number("l3", m.l3, positive);
  a.signs("working_modes", m.working_modes);
  a.map("proximal", Style::Flow, [&](auto& s) { visit(s, m.proximal); });
  a.map("distal", Style::Flow, [&](auto& s) { visit(s, m.distal); });
  a.map("platform", Style::Flow, [&](auto& s) {
    s.number("mass", m.platform_mass, positive);
    s.number("inertia", m.platform_inertia, non_negative);
  });
  a.map("motor", Style::Flow, [&](auto& s) {
    s.number("inertia", m.motor_inertia, non_negative);
    s.number("damping", m.motor_damping, non_negative);
    // Written only when set, so that a frictionless config's files stay as they were.
    if (s.include(m.motor_coulomb != 0.0 ||
                  m.motor_coulomb_velocity != Manipulator{}.motor_coulomb_velocity)) {
      s.number("coulomb", m.motor_coulomb, non_negative);
      s.number("coulomb_velocity", m.motor_coulomb_velocity, positive);
    }
  });
  a.vec("gravity", m.gravity, any);
}

template <class A>
void visit(A& a, TrajectoryConfig& t) {
  a.choice("type", t.type);
  a.number("duration", t.duration, positive);
  a.cases("type", t.type, OtherKeys::DoesNotApply, "a %s trajectory", [&](TrajectoryType type) {
    switch (type) {
      case TrajectoryType::Circle:
        a.vec("center", t.center, any);
        a.number("radius", t.radius, positive);
        a.number("start_angle", t.start_angle, any);
        a.number("turns", t.turns, any);
        a.number("phi", t.phi, any);
        break;
      case TrajectoryType::Line:
        a.require("from");
        a.require("to");
        a.vec("from", t.from, any);
        a.vec("to", t.to, any);
        break;
      case TrajectoryType::Waypoints:
        a.waypoints("points", t.times, t.poses);
        break;
      case TrajectoryType::Csv:
        a.csv_rows("file", {"t", "x", "y", "phi"}, true, t.file, t.times, t.poses);
        break;
    }
  });
}

template <class A>
void visit(A& a, SimulationSettings& s) {
  a.choice("integrator", s.integrator);
  a.number("rtol", s.rtol, positive);
  a.number("atol", s.atol, positive);
  a.number("step", s.step, positive);
  a.number("max_step", s.max_step, positive);
  a.number("output_dt", s.output_dt, positive);
  a.number("control_dt", s.control_dt, non_negative);
  a.integer("max_steps", s.max_steps, 1);
}

/// A `sensing` block (model.md section 5); present whenever the config has one.
template <class A>
void visit(A& a, SensingSettings& z) {
  a.integer("encoder_counts", z.encoder_counts, 0);
  a.number("angle_noise", z.angle_noise, non_negative);
  a.number("rate_noise", z.rate_noise, non_negative);
  a.choice("velocity", z.velocity);
  a.number("rate_cutoff", z.rate_cutoff, non_negative);
  a.integer("delay_samples", z.delay_samples, 0);
  a.unsigned_integer("seed", z.seed);
}

template <class A>
void visit(A& a, TorqueConfig& t) {
  a.choice("type", t.type);
  a.cases("type", t.type, OtherKeys::DoesNotApply, "%s torques", [&](TorqueType type) {
    if (type == TorqueType::Sine) {
      a.vec("offset", t.offset, any);
      a.vec("amplitude", t.amplitude, any);
      a.vec("frequency", t.frequency, non_negative);
      a.vec("phase", t.phase, any);
    } else {
      a.csv_rows("file", {"t", "tau1", "tau2", "tau3"}, false, t.file, t.times, t.torques);
    }
  });
}

/// A controller's `model:` (model.md 5c): only the overrides given are written.
template <class A>
void visit(A& a, ModelOverrides& o) {
  auto given = [](double v) { return !std::isnan(v); };
  auto link = [&](const char* key, ModelOverrides::Link& l) {
    if (a.include(given(l.mass) || given(l.com) || given(l.inertia)))
      a.map(key, Style::Flow, [&](auto& s) {
        if (s.include(given(l.mass))) s.number("mass", l.mass, positive);
        if (s.include(given(l.com))) s.number("com", l.com, non_negative);
        if (s.include(given(l.inertia))) s.number("inertia", l.inertia, non_negative);
      });
  };
  link("proximal", o.proximal);
  link("distal", o.distal);
  if (a.include(given(o.platform_mass) || given(o.platform_inertia)))
    a.map("platform", Style::Flow, [&](auto& s) {
      if (s.include(given(o.platform_mass))) s.number("mass", o.platform_mass, positive);
      if (s.include(given(o.platform_inertia)))
        s.number("inertia", o.platform_inertia, non_negative);
    });
  if (a.include(given(o.motor_inertia) || given(o.motor_damping) || given(o.motor_coulomb) ||
                given(o.motor_coulomb_velocity)))
    a.map("motor", Style::Flow, [&](auto& s) {
      if (s.include(given(o.motor_inertia))) s.number("inertia", o.motor_inertia, non_negative);
      if (s.include(given(o.motor_damping))) s.number("damping", o.motor_damping, non_negative);
      if (s.include(given(o.motor_coulomb))) s.number("coulomb", o.motor_coulomb, non_negative);
      if (s.include(given(o.motor_coulomb_velocity)))
        s.number("coulomb_velocity", o.motor_coulomb_velocity, positive);
    });
  if (a.include(given(o.gravity.x()))) a.vec("gravity", o.gravity, any);
}

template <class A>
void visit(A& a, ControllerConfig& c) {
  a.require("name");
  a.require("type");
  a.text("name", c.name);
  a.choice("type", c.type);
  a.cases("type", c.type, OtherKeys::Unknown, "%s controllers", [&](ControllerType type) {
    const bool fuzzy = type == ControllerType::FuzzyPd || type == ControllerType::Fis;
    const bool imported = type == ControllerType::Fis || type == ControllerType::FisPid;
    const bool closed_loop = type != ControllerType::OpenLoop;
    // model.md 5c: ki is the gain of pid and fis_pid, and on a fuzzy controller (fuzzy PD + I)
    // written only when set; c0 (the parallel fuzzy PID) likewise.
    const bool pid = type == ControllerType::Pid || type == ControllerType::FisPid;
    const bool integral = pid || fuzzy;
    if (closed_loop) {
      a.number("kp", c.kp, fuzzy ? positive : non_negative);
      if (pid || (fuzzy && a.include(c.ki > 0.0))) a.number("ki", c.ki, non_negative);
      a.number("kd", c.kd, non_negative);
    }
    if (fuzzy && a.include(c.c0 > 0.0)) a.number("c0", c.c0, non_negative);
    if (integral && a.include(c.anti_windup != AntiWindup::Clamping))
      a.choice("anti_windup", c.anti_windup);
    if (closed_loop) {
      // Read on every closed-loop type, so that the checks can say why it does not apply.
      if (a.include(c.feedforward != Feedforward::None)) a.choice("feedforward", c.feedforward);
      a.optional_map("model", Style::Block, c.model.present, [&](auto& s) { visit(s, c.model); });
    }
    if (imported) {
      // model.md 6b: the output first, so that reading the file can pick it.
      if (type == ControllerType::Fis && a.include(!c.output.empty())) a.text("output", c.output);
      a.require("file");
      // model.md 5c: one file, or a list of three, one per actuator.
      a.fis_file("file", c.file, c.output, c.fis, c.centroid, c.other_files);
    }
    // model.md 5c: what each FIS input reads (before the scaling, whose factors follow it).
    if (type == ControllerType::Fis && a.include(!c.inputs.empty())) a.signals("inputs", c.inputs);
    if (type == ControllerType::FisPid) {
      a.map("schedule", Style::Flow, [&](auto& s) {
        if (s.include(!c.schedule.kp.empty())) s.text("kp", c.schedule.kp);
        if (s.include(!c.schedule.ki.empty())) s.text("ki", c.schedule.ki);
        if (s.include(!c.schedule.kd.empty())) s.text("kd", c.schedule.kd);
      });
      const ControllerConfig::ScheduleGains one;
      if (a.include(c.schedule_gains.kp != one.kp || c.schedule_gains.ki != one.ki ||
                    c.schedule_gains.kd != one.kd))
        a.map("schedule_gains", Style::Flow, [&](auto& s) {
          s.number("kp", c.schedule_gains.kp, any);
          s.number("ki", c.schedule_gains.ki, any);
          s.number("kd", c.schedule_gains.kd, any);
        });
    }
    if (fuzzy || imported) {
      // Scaling by signal ("Round-4 decisions"): a factor is written for each signal read;
      // a factor given for a signal not read is refused by the checks.
      const FisInputs in = fis_inputs(c);
      // One mapping for all actuators or a list of three, one per actuator (model.md 5c).
      a.auto_map_or_list("scaling", c.scaling_auto, c.scaling, c.other_scalings,
                         [&](auto& s, FuzzyScaling& k) {
                           if (s.include(in.reads(FisSignal::Error)))
                             s.number("se", k.se, positive);
                           // sce = 0 switches the rate input off; level 1 gives it for kd = 0
                           // (S_ce = K_D S_e / K_P, model.md 6), and a written config must
                           // load again.
                           if (s.include(in.reads(FisSignal::Rate)))
                             s.number("sce", k.sce, non_negative);
                           if (s.include(in.reads(FisSignal::Integral)))
                             s.number("si", k.si, non_negative);
                           // Read on a fis_pid too, so that the checks can say why it does not
                           // apply.
                           if (s.include(fuzzy)) s.number("su", k.su, positive);
                         });
    }
    if (imported)
      a.map("inference", Style::Flow, [&](auto& s) {
        s.choice("centroid", c.centroid);
        if (s.include(c.samples > 0)) s.integer("samples", c.samples, 2);
      });
    if (type == ControllerType::FuzzyPd) {
      a.map("breakpoints", Style::Flow, [&](auto& s) {
        s.breakpoints("error", c.error);
        s.breakpoints("rate", c.rate);
      });
      a.map("inference", Style::Flow, [&](auto& s) {
        s.choice("method", c.inference);
        s.integer("samples", c.samples, 0);
      });
    }
    if (type == ControllerType::OpenLoop) {
      a.require("torque");
      a.map("torque", Style::Block, [&](auto& s) { visit(s, c.torque); });
    }
  });
  // torque_limit: 0 would clamp every torque to zero, which no one means: a limit is > 0 and
  // no limit is the key left out (so that every key given is also written back).
  if (a.include(c.torque_limit > 0.0)) a.number("torque_limit", c.torque_limit, positive);
}

template <class A>
void visit(A& a, ScenarioConfig& c) {
  a.require("name");
  a.text("name", c.name);
  a.map("payload", Style::Flow, [&](auto& s) {
    s.number("mass", c.payload_mass, non_negative);
    s.number("inertia", c.payload_inertia, non_negative);
  });
  a.map("links", Style::Flow, [&](auto& s) {
    s.number("l1", c.l1_scale, positive);
    s.number("l2", c.l2_scale, positive);
    s.number("l3", c.l3_scale, positive);
    s.number("mass", c.mass_scale, positive);
  });
  a.optional_map("trajectory", Style::Block, c.own_trajectory,
                 [&](auto& s) { visit(s, c.trajectory); });
  if (a.include(c.control_dt >= 0.0)) a.number("control_dt", c.control_dt, non_negative);
  // The scenario's own sensors, in place of the nominal ones.
  a.optional_map("sensing", Style::Block, c.own_sensing, [&](auto& s) { visit(s, c.sensing); });
}

template <class A>
void visit(A& a, MonteCarloConfig& m) {
  a.integer("count", m.count, 0);
  a.integer("seed", m.seed, 0);
  a.number("payload_mass", m.payload_mass, non_negative);
  a.number("payload_inertia", m.payload_inertia, non_negative);
  a.number("length_error", m.length_error, non_negative);
  a.number("mass_error", m.mass_error, non_negative);
  if (a.include(m.vary_noise_seed)) a.boolean("vary_noise_seed", m.vary_noise_seed);
}

template <class A>
void visit(A& a, TuningConfig& t) {
  a.text("controller", t.controller);
  a.choice("algorithm", t.algorithm);
  a.integer("population", t.population, 2);
  a.integer("generations", t.generations, 1);
  a.integer("elite", t.elite, 0);
  a.number("crossover_fraction", t.crossover_fraction, non_negative);
  a.number("crossover_ratio", t.crossover_ratio, positive);
  a.integer("bits", t.bits, 0);
  a.map("penalty", Style::Flow, [&](auto& s) {
    s.number("initial", t.penalty_initial, positive);
    s.number("factor", t.penalty_factor, positive);
  });
  a.keyword_or_number("torque_bound", "pd", t.torque_bound_pd, t.torque_bound, positive);
  a.integer("seed", t.seed, 0);
  a.integer("threads", t.threads, 0);
  a.integer("stall_generations", t.stall_generations, 1);
  a.choice("polish", t.polish);
  a.choice("scenario_fitness", t.scenario_fitness);
  a.choice("objective", t.objective);
  a.number("torque_variation_bound", t.torque_variation_bound, non_negative);
  a.choice("constraint_handling", t.constraint_handling);
  a.number("function_tolerance", t.function_tolerance, positive);
  // Written only when not the default, so that a default config's files and fingerprint are
  // those of the tool before the key existed (a checkpoint of then still resumes): nothing
  // given, or the breakpoints alone (the only controller that has them, the fuzzy PD, has
  // them by default).
  if (a.include(!t.genes.empty() && t.genes != GeneGroups{GeneGroup::Breakpoints}))
    a.gene_groups("genes", t.genes);
  if (a.include(t.gain_octaves != kDefaultGainOctaves))
    a.number("gain_octaves", t.gain_octaves, positive);
  if (a.include(!t.mf.empty())) a.words("mf", t.mf);
  if (a.include(t.integer != IntegerGenes::Round)) a.choice("integer", t.integer);
  if (a.include(t.hybrid != Hybrid::Pattern)) a.choice("hybrid", t.hybrid);
  if (a.include(!t.scenarios.empty()))
    a.list("scenarios", "scenarios", t.scenarios, [](auto& s, ScenarioConfig& c) { visit(s, c); });
  if (a.include(t.monte_carlo.count > 0))
    a.map("monte_carlo", Style::Flow, [&](auto& s) { visit(s, t.monte_carlo); });
}

template <class A>
void visit(A& a, Config& c) {
  a.map("manipulator", Style::Block, [&](auto& s) { visit(s, c.manipulator); });
  a.map("trajectory", Style::Block, [&](auto& s) { visit(s, c.trajectory); });
  a.map("simulation", Style::Block, [&](auto& s) { visit(s, c.simulation); });
  // A block, even an empty one, turns the sensing path on.
  a.optional_map("sensing", Style::Block, c.simulation.sensing.present,
                 [&](auto& s) { visit(s, c.simulation.sensing); });
  a.list("controllers", "controllers", c.controllers,
         [](auto& s, ControllerConfig& k) { visit(s, k); });
  a.map("tuning", Style::Block, [&](auto& s) { visit(s, c.tuning); });
  a.map("output", Style::Block, [&](auto& s) { s.text("dir", c.output_dir); });
}

}  // namespace rrr::schema
