// SPDX-License-Identifier: BSD-3-Clause
#include "rrr/tuning/auglag.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace rrr::ga {

namespace {

// Conn, Gould and Toint (1997), Algorithm 3.1, with their suggested constants.
/// lambda_0 > 0: the barrier needs positive multipliers to start with.
constexpr double kInitialMultiplier = 1.0;
/// alpha_lambda in (0, 1]: the shifts s_i = mu lambda_i^alpha_lambda.
constexpr double kShiftExponent = 1.0;
/// eta_0, and the exponents of the feasibility tolerance: eta = eta_0 mu^alpha_eta after a
/// penalty increase, eta <- eta mu^beta_eta after a multiplier update.
constexpr double kInitialFeasibility = 1.0;
constexpr double kFeasibilityResetExponent = 0.1;
constexpr double kFeasibilityTightenExponent = 0.9;
/// A subproblem has converged when the average relative change of its best Theta over this
/// fraction of stall_generations is within the function tolerance (MATLAB does not document
/// its subproblem limit; a fifth keeps several subproblems inside the generation budget).
constexpr int kSubproblemWindowDivisor = 5;
/// Theta of a candidate beyond the barrier (c_i >= s_i, where the logarithm is undefined):
/// above any finite Theta of our problems, ordered by how far beyond.
constexpr double kBeyondBarrier = 1e10;
/// The shortest subproblem window: an average change needs two generations' values.
constexpr int kMinSubproblemWindow = 2;

double penalty_mu(const AuglagState& s) {
  return 1.0 / s.rho;
}

int subproblem_window(const Options& o) {
  return std::max(kMinSubproblemWindow, o.stall_generations / kSubproblemWindowDivisor);
}

void keep_best_feasible(AuglagState& s) {
  for (const Individual& i : s.ga.population)
    if (i.e.violation <= 0.0 && (!s.best_feasible || i.e.objective < s.best_feasible->e.objective))
      s.best_feasible = i;
}

const Individual& least_theta(const AugmentedLagrangianGa& a, const AuglagState& s) {
  const Individual* b = &s.ga.population.front();
  for (const Individual& i : s.ga.population)
    if (a.theta(s, i.e) < a.theta(s, b->e)) b = &i;
  return *b;
}

/// The window of the last `n + 1` entries, oldest first (or all there are).
std::vector<double> last(const std::vector<double>& v, size_t n) {
  return std::vector<double>(v.end() - long(std::min(v.size(), n + 1)), v.end());
}

/// Appends x and keeps only the last `n + 1` entries: all that the stall tests read (`last`,
/// and a size above n), so that the state, and the checkpoint that holds it, does not grow
/// with the generations.
void append_to_window(std::vector<double>& v, double x, size_t n) {
  v.push_back(x);
  if (v.size() > n + 1) v.erase(v.begin(), v.end() - long(n + 1));
}

}  // namespace

AugmentedLagrangianGa::AugmentedLagrangianGa(Problem problem, Options options)
    : ga_(std::move(problem), options) {}

std::vector<double> AugmentedLagrangianGa::shifts(const AuglagState& s) const {
  std::vector<double> sh(s.lambda.size());
  for (size_t i = 0; i < sh.size(); ++i)
    sh[i] = penalty_mu(s) * std::pow(s.lambda[i], kShiftExponent);
  return sh;
}

double AugmentedLagrangianGa::theta(const AuglagState& s, const Evaluation& e) const {
  double barrier = 0.0, beyond = 0.0;
  for (size_t i = 0; i < s.lambda.size(); ++i) {
    const double si = penalty_mu(s) * std::pow(s.lambda[i], kShiftExponent);
    const double ci = i < e.constraints.size() ? e.constraints[i] : 0.0;
    if (ci >= si)
      beyond += ci - si;
    else
      barrier -= s.lambda[i] * si * std::log(si - ci);
  }
  // f / f_ref (model.md 6, scale-free): with f in metres the barrier term (about 0.1 at the
  // initial penalty) would outweigh the objective by two orders and rank by torque.
  return beyond > 0.0 ? kBeyondBarrier + beyond
                      : e.objective / ga_.problem().objective_reference + barrier;
}

AuglagState AugmentedLagrangianGa::start(Evaluator& evaluator,
                                         const std::vector<Genes>& initial) const {
  AuglagState s;
  s.ga = ga_.start(evaluator, initial);
  s.rho = ga_.options().penalty_initial;
  s.lambda.assign(s.ga.population.front().e.constraints.size(), kInitialMultiplier);
  s.eta = kInitialFeasibility * std::pow(penalty_mu(s), kFeasibilityResetExponent);
  keep_best_feasible(s);
  s.ga.best_score = theta(s, least_theta(*this, s).e);
  s.theta_best.push_back(s.ga.best_score);
  return s;
}

void AugmentedLagrangianGa::advance(AuglagState& s, Evaluator& evaluator) const {
  ga_.advance(s.ga, evaluator, [&](const Evaluation& e) { return theta(s, e); });
  keep_best_feasible(s);
  const int window = subproblem_window(ga_.options());
  append_to_window(s.theta_best, theta(s, least_theta(*this, s).e), size_t(window));
  if (int(s.theta_best.size()) > window &&
      average_relative_change(last(s.theta_best, size_t(window))) <=
          ga_.options().function_tolerance)
    end_subproblem(s);
}

void AugmentedLagrangianGa::end_subproblem(AuglagState& s) const {
  // The subproblem's minimiser x_k and the first-order multiplier estimates there,
  // lambda_bar_i = lambda_i s_i / (s_i - c_i(x_k)) (Conn, Gould and Toint, eq. 3.4).
  const Evaluation& e = least_theta(*this, s).e;
  // MATLAB's outer iteration ends here: its stall test watches this Theta (of the
  // subproblem just solved) and whether its minimiser is feasible.
  append_to_window(s.outer_theta, theta(s, e), size_t(ga_.options().stall_generations));
  s.outer_feasible = e.violation <= 0.0;
  const std::vector<double> sh = shifts(s);
  std::vector<double> lambda_bar(s.lambda.size());
  double measure = 0.0;  // || c_i(x_k) lambda_bar_i / lambda_i^alpha_lambda ||_inf
  bool defined = true;
  for (size_t i = 0; i < s.lambda.size(); ++i) {
    const double ci = i < e.constraints.size() ? e.constraints[i] : 0.0;
    if (ci >= sh[i]) {
      defined = false;
      break;
    }
    lambda_bar[i] = s.lambda[i] * sh[i] / (sh[i] - ci);
    measure =
        std::max(measure, std::abs(ci * lambda_bar[i]) / std::pow(s.lambda[i], kShiftExponent));
  }
  if (defined && measure <= s.eta) {
    s.lambda = lambda_bar;
    s.eta *= std::pow(penalty_mu(s), kFeasibilityTightenExponent);
  } else {
    s.rho *= ga_.options().penalty_factor;
    s.eta = kInitialFeasibility * std::pow(penalty_mu(s), kFeasibilityResetExponent);
  }
  ++s.subproblem;
  // A new subproblem: its Theta starts afresh from the current population.
  s.theta_best.assign(1, theta(s, least_theta(*this, s).e));
  s.ga.best_score = s.theta_best.front();
  s.ga.stall = 0;
}

bool AugmentedLagrangianGa::finished(const AuglagState& s) const {
  const Options& o = ga_.options();
  if (s.ga.generation >= o.generations) return true;
  // MATLAB's ALGA stall test: the average relative change of the penalty fitness (Theta at
  // each subproblem's minimiser) over stall_generations outer iterations, with that
  // minimiser feasible. Never on the best feasible objective alone: that stops a run whose
  // multipliers have not settled yet.
  return s.outer_feasible && int(s.outer_theta.size()) > o.stall_generations &&
         average_relative_change(last(s.outer_theta, size_t(o.stall_generations))) <=
             o.function_tolerance;
}

const Individual& AugmentedLagrangianGa::best(const AuglagState& s) const {
  return s.best_feasible ? *s.best_feasible : least_theta(*this, s);
}

Report AugmentedLagrangianGa::report(const AuglagState& s) const {
  Report r;
  r.generation = s.ga.generation;
  r.evaluations = s.ga.evaluations;
  const Individual& b = best(s);
  // In the problem's units: Theta times f_ref (the objective itself when feasible).
  const double ref = ga_.problem().objective_reference;
  r.best_fitness = s.best_feasible ? b.e.objective : theta(s, b.e) * ref;
  r.best = b.x;
  double sum = 0.0;
  int feasible = 0;
  for (const Individual& i : s.ga.population) {
    sum += theta(s, i.e);
    feasible += i.e.violation <= 0.0;
  }
  r.mean_fitness = sum / double(s.ga.population.size()) * ref;
  r.feasible_fraction = double(feasible) / double(s.ga.population.size());
  return r;
}

namespace {

void write_numbers(std::ostream& o, const std::vector<double>& v) {
  o << v.size();
  for (double x : v) o << " " << hex(x);
  o << "\n";
}

double read_number(std::istream& in) {
  std::string w;
  if (!(in >> w)) throw std::runtime_error("checkpoint: truncated auglag state");
  char* end = nullptr;
  const double v = std::strtod(w.c_str(), &end);
  if (*end != '\0') throw std::runtime_error("checkpoint: bad number '" + w + "'");
  return v;
}

std::vector<double> read_numbers(std::istream& in) {
  size_t n = 0;
  if (!(in >> n)) throw std::runtime_error("checkpoint: truncated auglag state");
  // Each number takes at least two characters (a digit and a blank): a larger count than the
  // rest of the record holds is refused before anything is allocated for it.
  const std::streamsize left = in.rdbuf()->in_avail();
  if (left < 0 || n > size_t(left) / 2)
    throw std::runtime_error("checkpoint: a list of " + std::to_string(n) +
                             " numbers, more than the rest of the auglag state holds");
  std::vector<double> v(n);
  for (double& x : v) x = read_number(in);
  return v;
}

void write_individual(std::ostream& o, const Individual& i) {
  write_numbers(o, i.x);
  o << hex(i.e.objective) << " " << hex(i.e.violation) << "\n";
  write_numbers(o, i.e.constraints);
}

Individual read_individual(std::istream& in) {
  Individual i;
  i.x = read_numbers(in);
  i.e.objective = read_number(in);
  i.e.violation = read_number(in);
  i.e.constraints = read_numbers(in);
  return i;
}

}  // namespace

// The GA's own record does not carry the constraint values: they follow it, one line each.
std::string serialise(const AuglagState& s) {
  std::ostringstream o;
  o << "auglag-state 2\n"
    << hex(s.rho) << " " << hex(s.eta) << " " << s.subproblem << " " << (s.outer_feasible ? 1 : 0)
    << "\n";
  write_numbers(o, s.lambda);
  write_numbers(o, s.theta_best);
  write_numbers(o, s.outer_theta);
  o << (s.best_feasible ? 1 : 0) << "\n";
  if (s.best_feasible) write_individual(o, *s.best_feasible);
  for (const Individual& i : s.ga.population) write_numbers(o, i.e.constraints);
  const std::string ga_text = serialise(s.ga);
  o << ga_text.size() << "\n" << ga_text;
  return o.str();
}

AuglagState deserialise_auglag(const std::string& text) {
  std::istringstream in(text);
  std::string tag;
  int version = 0;
  if (!(in >> tag >> version) || tag != "auglag-state" || version != 2)
    throw std::runtime_error("checkpoint: not an auglag-state 2 record");
  AuglagState s;
  s.rho = read_number(in);
  s.eta = read_number(in);
  std::string count, outer_feasible;
  if (!(in >> count >> outer_feasible))
    throw std::runtime_error("checkpoint: truncated auglag state");
  // Any integer an int holds (a negative one is the value check's to refuse); one beyond is
  // named here, at its line (the record's second), not taken for a truncated record.
  errno = 0;
  char* end = nullptr;
  const long long n = std::strtoll(count.c_str(), &end, 10);
  if (end == count.c_str() || *end != '\0')
    throw RecordError(1, "the subproblem count is '" + count.substr(0, 20) + "', not an integer");
  if (errno == ERANGE || n < std::numeric_limits<int>::min() || n > std::numeric_limits<int>::max())
    throw RecordError(
        1, "the subproblem count is " + count.substr(0, 24) +
               (count[0] == '-' ? std::string(", below 0")
                                : ", above " + std::to_string(std::numeric_limits<int>::max())));
  s.subproblem = int(n);
  // A flag other than 0 or 1 (whatever its size) is the value check's to name, from the text.
  s.outer_feasible = outer_feasible == "1";
  s.lambda = read_numbers(in);
  s.theta_best = read_numbers(in);
  s.outer_theta = read_numbers(in);
  // As the feasibility flag: any word but 0 reads the individual; the value check names a
  // flag other than 0 or 1.
  std::string has_best;
  if (!(in >> has_best)) throw std::runtime_error("checkpoint: truncated auglag state");
  if (has_best != "0") s.best_feasible = read_individual(in);
  std::vector<std::vector<double>> constraints;
  std::streampos mark = in.tellg();
  // Constraint lines until the GA record's length line (a lone number followed by its text).
  std::string rest = text.substr(size_t(mark));
  const size_t ga_at = rest.find("ga-state");
  if (ga_at == std::string::npos) throw std::runtime_error("checkpoint: truncated auglag state");
  std::istringstream head(rest.substr(0, ga_at));
  std::vector<std::string> lines;
  for (std::string line; std::getline(head, line);)
    if (!line.empty()) lines.push_back(line);
  if (lines.empty()) throw std::runtime_error("checkpoint: truncated auglag state");
  lines.pop_back();  // the GA record's length
  s.ga = deserialise(rest.substr(ga_at));
  if (lines.size() != s.ga.population.size())
    throw std::runtime_error("checkpoint: auglag constraints do not match the population");
  for (size_t k = 0; k < lines.size(); ++k) {
    std::istringstream l(lines[k]);
    s.ga.population[k].e.constraints = read_numbers(l);
  }
  return s;
}

}  // namespace rrr::ga
