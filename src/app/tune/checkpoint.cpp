// SPDX-License-Identifier: BSD-3-Clause
#include "rrr/app/tune/checkpoint.hpp"

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "rrr/io/results.hpp"

namespace rrr {

namespace {

/// Version 3: the history is no longer copied into the checkpoint (history.csv is appended;
/// the checkpoint says how far it went) and the tune's kept state travels with the search's.
/// Version 4: the hashes of the input files.
constexpr const char* kCheckpointMagic = "rrr-sim-checkpoint 4";

/// A decimal number at text[pos], ended by `end`; pos moves past the end character.
bool read_number(const std::string& text, size_t& pos, uint64_t& n, char end = '\n') {
  constexpr size_t kMaxDigits = 15;  // lengths far beyond any file, below size_t's range
  const size_t stop = text.find(end, pos);
  if (stop == std::string::npos || stop == pos || stop - pos > kMaxDigits) return false;
  n = 0;
  for (size_t k = pos; k < stop; ++k) {
    if (text[k] < '0' || text[k] > '9') return false;
    n = 10 * n + uint64_t(text[k] - '0');
  }
  pos = stop + 1;
  return true;
}

/// A 16-digit lower-case hexadecimal number at text[pos], ended by a newline.
bool read_hash(const std::string& text, size_t& pos, uint64_t& h) {
  constexpr size_t kDigits = 16;
  if (text.size() < pos + kDigits + 1 || text[pos + kDigits] != '\n') return false;
  h = 0;
  for (size_t k = pos; k < pos + kDigits; ++k) {
    const char c = text[k];
    const int d = c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1;
    if (d < 0) return false;
    h = 16 * h + uint64_t(d);
  }
  pos += kDigits + 1;
  return true;
}

/// A part "TAG BYTES\nTEXT" at text[pos].
bool read_part(const std::string& text, size_t& pos, const std::string& tag, std::string& part) {
  const std::string head = tag + " ";
  if (text.compare(pos, head.size(), head) != 0) return false;
  pos += head.size();
  uint64_t n = 0;
  if (!read_number(text, pos, n) || n > text.size() - pos) return false;
  part = text.substr(pos, size_t(n));
  pos += size_t(n);
  return true;
}

size_t lines_before(const std::string& text, size_t pos) {
  return size_t(std::count(text.begin(), text.begin() + long(std::min(pos, text.size())), '\n'));
}

/// Word `k` of line `n` of text (both counted from 0), "" if there is none.
std::string word_of(const std::string& text, size_t n, size_t k) {
  size_t at = 0;
  for (size_t l = 0; l < n; ++l) {
    at = text.find('\n', at);
    if (at == std::string::npos) return "";
    ++at;
  }
  std::istringstream line(text.substr(at, text.find('\n', at) - at));
  std::string w;
  for (size_t j = 0; j <= k; ++j)
    if (!(line >> w)) return "";
  return w;
}

/// Checks of read-back values, each naming the file, its line and the field.
struct ValueCheck {
  const std::string& path;
  const ga::Problem& space;
  int bits;

  [[noreturn]] void fail(size_t line, const std::string& what) const {
    throw OutputError(path + ":" + std::to_string(line) + ": " + what +
                      "; run without --resume to start over");
  }
  static std::string value(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
  }
  void finite(size_t line, const std::string& field, double v) const {
    if (!std::isfinite(v)) fail(line, field + " is " + value(v) + ", not a finite number");
  }
  void non_negative(size_t line, const std::string& field, double v) const {
    finite(line, field, v);
    if (v < 0.0) fail(line, field + " is " + value(v) + ", below 0");
  }
  void positive(size_t line, const std::string& field, double v) const {
    finite(line, field, v);
    if (!(v > 0.0)) fail(line, field + " is " + value(v) + ", not above 0");
  }
  /// An individual, its genes at `line` and its objective and violation at `values_line` (the
  /// same line in the GA's record, the next in ALGA's).
  /// Genes at `line`: inside the search space's bounds, on its grid, ordered.
  void genes(size_t line, const std::string& who, const ga::Genes& x) const {
    const double grid = bits > 0 ? std::ldexp(1.0, bits) : 0.0;
    for (size_t d = 0; d < x.size(); ++d) {
      const std::string field = who + "'s gene " + std::to_string(d + 1);
      const double v = x[d], lo = space.lower[d], hi = space.upper[d];
      // The search space's bounds: a breakpoint's inside (0, 1), a scaling gene's [-2, 2].
      if (!(v >= lo && v <= hi))
        fail(line, field + " is " + value(v) + ", outside [" + value(lo) + ", " + value(hi) + "]");
      if (bits > 0 && std::nearbyint(v * grid) != v * grid)
        fail(line, field + " is " + value(v) + ", not on the 2^-" + std::to_string(bits) + " grid");
    }
    if (!space.feasible(x)) fail(line, who + "'s genes break the ordering of the search space");
  }
  void individual(size_t line, size_t values_line, const std::string& who,
                  const ga::Individual& i) const {
    genes(line, who, i.x);
    // Every objective is a norm of the tracking error (tuning.objective): never below 0.
    non_negative(values_line, who + "'s objective", i.e.objective);
    non_negative(values_line, who + "'s violation", i.e.violation);
  }
  /// The best feasible individual: one that meets every constraint (violation 0), or a resume
  /// would report an infeasible point as the tune's result.
  void best_feasible(size_t line, size_t values_line, const ga::Individual& i) const {
    const std::string who = "the best feasible individual";
    individual(line, values_line, who, i);
    if (i.e.violation != 0.0)
      fail(values_line, who + "'s violation is " + value(i.e.violation) + ", not 0");
  }
  void constraints(size_t line, const std::string& who, const std::vector<double>& c) const {
    for (size_t j = 0; j < c.size(); ++j)
      finite(line, who + "'s constraint " + std::to_string(j + 1), c[j]);
  }
  /// The GA record, its first line at `line`.
  void ga(size_t line, const ga::State& s) const {
    positive(line + 1, "the penalty", s.penalty);
    positive(line + 1, "the mutation step", s.step);
    finite(line + 1, "the best score", s.best_score);
    // xoshiro256**'s one state it never leaves: all-zero gives 0 for ever (seed_state never
    // makes it), so every draw of the resumed run would be the same.
    if (s.rng[0] == 0 && s.rng[1] == 0 && s.rng[2] == 0 && s.rng[3] == 0)
      fail(line + 2, "the random state is all zero (xoshiro256** never leaves it)");
    for (size_t k = 0; k < s.population.size(); ++k)
      individual(line + 4 + k, line + 4 + k, "individual " + std::to_string(k + 1),
                 s.population[k]);
    const size_t best_line = line + 5 + s.population.size();
    if (s.has_best_feasible) best_feasible(best_line, best_line, s.best_feasible);
  }
};

/// The path of an input_hashes line ("HASH PATH").
std::string input_path(const std::string& line) {
  const size_t space = line.find(' ');
  return space == std::string::npos ? line : line.substr(space + 1);
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

/// Compares the inputs a checkpoint recorded with the current ones: the first that differs is
/// named (a changed file, or one read now and not then, or the other way round).
void check_inputs(const std::string& recorded, const std::string& current,
                  const std::function<void(const std::string&)>& fail) {
  const std::vector<std::string> was = lines_of(recorded), is = lines_of(current);
  for (size_t k = 0; k < std::max(was.size(), is.size()); ++k) {
    if (k < was.size() && k < is.size() && was[k] == is[k]) continue;
    if (k < is.size() && k < was.size() && input_path(was[k]) == input_path(is[k]))
      fail("the input " + input_path(is[k]) + " differs from the one the checkpoint was made with");
    fail(k < is.size()
             ? "the input " + input_path(is[k]) + " was not read by the checkpoint's tune"
             : "the checkpoint's tune read " + input_path(was[k]) + ", this one does not");
  }
}

}  // namespace

std::vector<std::string> tune_input_files(const Config& config, std::vector<std::string> extra) {
  extra.push_back(config.trajectory.file);
  for (const ScenarioConfig& s : config.tuning.scenarios) extra.push_back(s.trajectory.file);
  for (const ControllerConfig& c : config.controllers) {
    extra.push_back(c.torque.file);
    // Every file a controller reads: a fis's system, a fis_pid's schedule.
    if (c.type == ControllerType::Fis || c.type == ControllerType::FisPid) extra.push_back(c.file);
    for (const ControllerConfig::ActuatorFile& f : c.other_files) extra.push_back(f.file);
  }
  std::vector<std::string> out;
  for (const std::string& f : extra)
    if (!f.empty() && std::find(out.begin(), out.end(), f) == out.end()) out.push_back(f);
  return out;
}

std::string input_hashes(const std::vector<std::string>& files) {
  std::string out;
  for (const std::string& f : files) {
    std::ifstream in(f, std::ios::binary);
    std::stringstream bytes;
    if (in.is_open()) bytes << in.rdbuf();
    if (!in.is_open() || in.bad()) throw OutputError(f + ": cannot read the input file to hash it");
    const std::string b = bytes.str();
    char hash[20];
    std::snprintf(hash, sizeof hash, "%016" PRIx64, fnv1a(kFnvOffset, b.data(), b.size()));
    out += std::string(hash) + " " + f + "\n";
  }
  return out;
}

std::string fingerprint(Config c) {
  c.tuning.threads = 0;
  c.output_dir.clear();
  return resolved_config_yaml(c);
}

void write_checkpoint(const std::string& path, const std::string& print,
                      const CheckpointParts& parts) {
  char history[80];
  std::snprintf(history, sizeof history, "history %" PRIu64 " %" PRIu64 " %016" PRIx64 "\n",
                parts.history.bytes, parts.history.rows, parts.history.hash);
  std::ostringstream o;
  o << kCheckpointMagic << "\n"
    << print.size() << "\n"
    << print << "inputs " << parts.inputs.size() << "\n"
    << parts.inputs << history << "kept " << parts.kept.size() << "\n"
    << parts.kept << "state " << parts.state.size() << "\n"
    << parts.state;
  write_file_atomically(path, o.str());
}

CheckpointParts read_checkpoint(
    const std::string& path, const std::string& inputs, const std::string& print, size_t population,
    size_t dimension, const std::function<const ga::State&(const std::string&)>& deserialise,
    const std::function<int()>& generation) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw OutputError(path + ": no checkpoint to resume from");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  auto fail = [&](const std::string& why) {
    throw OutputError(path + ": " + why + "; run without --resume to start over");
  };
  size_t pos = text.find('\n');
  if (pos == std::string::npos || text.compare(0, pos, kCheckpointMagic) != 0) {
    if (text.rfind("rrr-sim-checkpoint ", 0) == 0)
      fail("a checkpoint of another rrr-sim version (this one reads '" +
           std::string(kCheckpointMagic) + "')");
    fail("not an rrr-sim checkpoint");
  }
  ++pos;
  uint64_t len = 0;
  if (!read_number(text, pos, len) || len > text.size() - pos)
    fail("truncated checkpoint (the config's length)");
  const bool same_config = text.compare(pos, size_t(len), print) == 0 && len == print.size();
  pos += size_t(len);
  CheckpointParts parts;
  if (!read_part(text, pos, "inputs", parts.inputs))
    fail("truncated checkpoint (the input files' hashes)");
  // A changed file first, by name: a config edited is named so, before its text's fingerprint.
  check_inputs(parts.inputs, inputs, fail);
  if (!same_config) fail("the checkpoint was made with a different config");
  const std::string history_tag = "history ";
  if (text.compare(pos, history_tag.size(), history_tag) != 0)
    fail("truncated checkpoint (no history line)");
  pos += history_tag.size();
  if (!read_number(text, pos, parts.history.bytes, ' ') ||
      !read_number(text, pos, parts.history.rows, ' ') || !read_hash(text, pos, parts.history.hash))
    fail("corrupt history line");
  if (!read_part(text, pos, "kept", parts.kept)) fail("truncated checkpoint (the kept state)");
  parts.kept_line = lines_before(text, pos - parts.kept.size()) + 1;
  if (!read_part(text, pos, "state", parts.state)) fail("truncated checkpoint (the state)");
  parts.state_line = lines_before(text, pos - parts.state.size()) + 1;
  if (pos != text.size())
    fail("the checkpoint holds " + std::to_string(text.size() - pos) +
         " bytes after its state (appended to)");
  const ga::State* state = nullptr;
  try {
    state = &deserialise(parts.state);
  } catch (const ga::RecordError& e) {  // a value the record's reader names, at its line
    throw OutputError(path + ":" + std::to_string(parts.state_line + e.line) + ": " + e.what() +
                      "; run without --resume to start over");
  } catch (const std::exception& e) {
    fail(std::string("corrupt GA state: ") + e.what());
  }
  // The other stated sizes: a row per generation (0 included), the configured population,
  // the layout's genes each (tuning.genes: 4, 3 or 7).
  const int g = generation();
  if (parts.history.rows != uint64_t(g) + 1)
    fail("the history has " + std::to_string(parts.history.rows) + " rows for generation " +
         std::to_string(g));
  const ga::State& s = *state;
  if (s.population.size() != population)
    fail("the GA state holds " + std::to_string(s.population.size()) + " individuals, not " +
         std::to_string(population));
  for (const ga::Individual& i : s.population)
    if (i.x.size() != dimension)
      fail("an individual with " + std::to_string(i.x.size()) + " genes, not the " +
           std::to_string(dimension) + " of tuning.genes");
  if (s.has_best_feasible && s.best_feasible.x.size() != dimension)
    fail("a best individual with " + std::to_string(s.best_feasible.x.size()) + " genes");
  return parts;
}

void check_genes(const std::string& path, size_t line, const std::string& who, const ga::Genes& x,
                 const ga::Problem& space, int bits) {
  ValueCheck{path, space, bits}.genes(line, who, x);
}

void check_state_values(const std::string& path, size_t state_line, const std::string&,
                        const ga::State& s, const ga::Problem& space, int bits) {
  ValueCheck{path, space, bits}.ga(state_line, s);
}

void check_state_values(const std::string& path, size_t state_line, const std::string& state_text,
                        const ga::AuglagState& s, const ga::Problem& space, int bits) {
  const ValueCheck check{path, space, bits};
  // auglag-state's lines (ga/auglag.cpp's serialise): the tag; rho, eta, subproblem; lambda;
  // theta_best; outer_theta; has_best and the best feasible individual's three lines; one line of
  // constraint values per individual; the GA record's length, then the GA record.
  check.positive(state_line + 1, "the penalty parameter rho", s.rho);
  check.positive(state_line + 1, "the feasibility eta", s.eta);
  if (s.subproblem < 0)
    check.fail(state_line + 1,
               "the subproblem count is " + std::to_string(s.subproblem) + ", below 0");
  // The flags as written: the reader takes any has_best but 0 for 1, any outer_feasible but 1
  // for 0.
  struct Flag {
    size_t line, word;
    const char* name;
  };
  for (const Flag f : {Flag{1, 3, "the last subproblem's feasibility flag"},
                       Flag{5, 0, "the best-feasible flag"}}) {
    const std::string w = word_of(state_text, f.line, f.word);
    if (w != "0" && w != "1")
      check.fail(state_line + f.line, std::string(f.name) + " is '" + w + "', not 0 or 1");
  }
  // One multiplier per constraint of the problem (model.md 6: lambda_i for each c_i).
  if (space.constraints > 0 && s.lambda.size() != space.constraints)
    check.fail(state_line + 2, std::to_string(s.lambda.size()) + " multipliers, not " +
                                   std::to_string(space.constraints) + " (one per constraint)");
  for (size_t j = 0; j < s.lambda.size(); ++j)
    check.non_negative(state_line + 2, "multiplier lambda_" + std::to_string(j + 1), s.lambda[j]);
  for (double v : s.theta_best) check.finite(state_line + 3, "a best Theta", v);
  for (double v : s.outer_theta) check.finite(state_line + 4, "a subproblem's Theta", v);
  size_t line = state_line + 6;
  if (s.best_feasible) {
    check.best_feasible(line, line + 1, *s.best_feasible);
    check.constraints(line + 2, "the best feasible individual", s.best_feasible->e.constraints);
    if (s.best_feasible->e.constraints.size() != s.lambda.size())
      check.fail(line + 2, "the best feasible individual has " +
                               std::to_string(s.best_feasible->e.constraints.size()) +
                               " constraint values for " + std::to_string(s.lambda.size()) +
                               " multipliers");
    line += 3;
  }
  for (size_t k = 0; k < s.ga.population.size(); ++k) {
    const auto& c = s.ga.population[k].e.constraints;
    check.constraints(line + k, "individual " + std::to_string(k + 1), c);
    if (c.size() != s.lambda.size())
      check.fail(line + k, "individual " + std::to_string(k + 1) + " has " +
                               std::to_string(c.size()) + " constraint values for " +
                               std::to_string(s.lambda.size()) + " multipliers");
  }
  const size_t ga_at = state_text.find("ga-state");
  check.ga(state_line + lines_before(state_text, ga_at), s.ga);
}

}  // namespace rrr
