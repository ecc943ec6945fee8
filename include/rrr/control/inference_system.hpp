// SPDX-License-Identifier: BSD-3-Clause
// The one fuzzy inference engine (model.md sections 5 and 6b): a Description of one to three
// inputs and one or more outputs (the sets, operators, rules and defuzzification of a
// MATLAB/Octave .fis or fuzzylite .fll file, or of the paper's fuzzy PD), compiled once into
// an InferenceSystem that evaluates it without allocating. Pure: reading the files is
// io/fis_import's, the paper's sets are control/fis.hpp's.
#pragma once

#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "rrr/control/hedge.hpp"
#include "rrr/model/enum_names.hpp"

namespace rrr {

/// Triangle rising from a to a peak 1 at b and falling to c (a <= b <= c). A degenerate side
/// (a == b or b == c) is a shoulder: the set is 1 at b.
struct Triangle {
  double a, b, c;
  double operator()(double x) const {
    if (x < b) return x <= a ? 0.0 : (x - a) / (b - a);
    if (x > b) return x >= c ? 0.0 : (c - x) / (c - b);
    return 1.0;
  }
};

/// How the centroid of a Mamdani aggregate is computed. Exact integrates the piecewise-linear
/// aggregate; the sampled rules use `samples` points (cells for Midpoint) of the output range:
/// Discrete is MATLAB's sum(y mu) / sum(mu), Trapezoid is Octave's fuzzy-logic-toolkit
/// (trapz), Midpoint is fuzzylite's Centroid with resolution = samples.
enum class CentroidRule { Exact, Discrete, Trapezoid, Midpoint };

/// The words of `fis eval --centroid`: each rule by the tool whose centroid it is.
template <>
struct EnumNames<CentroidRule> {
  static constexpr std::array<std::pair<CentroidRule, const char*>, 4> table{
      {{CentroidRule::Exact, "exact"},
       {CentroidRule::Discrete, "matlab"},
       {CentroidRule::Trapezoid, "octave"},
       {CentroidRule::Midpoint, "fuzzylite"}}};
};

struct Defuzzifier {
  CentroidRule rule = CentroidRule::Exact;
  int samples = 0;
};

/// The membership functions of MATLAB's toolbox, each with MATLAB's parameter order
/// (trimf [a b c], gaussmf [sigma c], ...), and a Sugeno output's constant [c] and linear
/// [p1 .. pn r] (z = p1 x1 + ... + pn xn + r for n inputs).
enum class SetType { Tri, Trap, Gauss, Gauss2, Gbell, Sig, Dsig, Psig, S, Z, Pi, Constant, Linear };

template <>
struct EnumNames<SetType> {
  static constexpr std::array<std::pair<SetType, const char*>, 13> table{
      {{SetType::Tri, "trimf"},
       {SetType::Trap, "trapmf"},
       {SetType::Gauss, "gaussmf"},
       {SetType::Gauss2, "gauss2mf"},
       {SetType::Gbell, "gbellmf"},
       {SetType::Sig, "sigmf"},
       {SetType::Dsig, "dsigmf"},
       {SetType::Psig, "psigmf"},
       {SetType::S, "smf"},
       {SetType::Z, "zmf"},
       {SetType::Pi, "pimf"},
       {SetType::Constant, "constant"},
       {SetType::Linear, "linear"}}};
};

/// How many parameters each set type takes (a linear output one per input and a constant).
int parameter_count(SetType t, int inputs = 2);

/// Membership of x in a set of type t with parameters p in MATLAB's order (MATLAB's
/// definition of each type; 0 for a Sugeno output, which has none).
double membership(SetType t, const std::array<double, 4>& p, double x);

struct FuzzySet {
  std::string name;
  SetType type = SetType::Tri;
  std::array<double, 4> p{};  ///< parameters in MATLAB's order
  /// Membership at x (Mamdani sets).
  double operator()(double x) const { return membership(type, p, x); }
  /// A Sugeno output's value at the n inputs x.
  double value(const double* x, int n) const {
    if (type == SetType::Constant) return p[0];
    double z = p[0] * x[0];
    for (int j = 1; j < n; ++j) z += p[size_t(j)] * x[j];
    return z + p[size_t(n)];
  }
};

struct FuzzyVariable {
  std::string name;
  double lo = -1.0, hi = 1.0;  ///< its range
  std::vector<FuzzySet> sets;
};

/// At most three inputs (error, rate, integral: model.md 5c).
inline constexpr int kMaxFuzzyInputs = 3;

/// One rule: antecedent set of each input (1-based; 0 don't care, also for the inputs a
/// system does not have; -k NOT set k: 1 - mu), one consequent set per output (0-based; -1:
/// the rule says nothing of that output), its weight and connective.
struct FuzzyRule {
  std::array<int, kMaxFuzzyInputs> antecedent{};
  std::vector<int> consequent;
  double weight = 1.0;
  bool is_or = false;
  /// A .fll proposition's hedges (model.md 5c), applied to that antecedent's membership; a
  /// chain ending in `any` names no set (its antecedent is 1, the set unused).
  std::array<HedgeChain, kMaxFuzzyInputs> hedges{};
};

enum class SystemKind { Mamdani, Sugeno };
enum class AndMethod { Min, Prod };
enum class OrMethod { Max, Probor };
enum class ImpMethod { Min, Prod };
enum class AggMethod { Max, Sum, Probor };
/// Mamdani: centroid, bisector, mom, lom, som on the sampled output range; Sugeno: wtaver,
/// wtsum.
enum class DefuzzMethod { Centroid, Bisector, Mom, Lom, Som, Wtaver, Wtsum };

template <>
struct EnumNames<DefuzzMethod> {
  static constexpr std::array<std::pair<DefuzzMethod, const char*>, 7> table{
      {{DefuzzMethod::Centroid, "centroid"},
       {DefuzzMethod::Bisector, "bisector"},
       {DefuzzMethod::Mom, "mom"},
       {DefuzzMethod::Lom, "lom"},
       {DefuzzMethod::Som, "som"},
       {DefuzzMethod::Wtaver, "wtaver"},
       {DefuzzMethod::Wtsum, "wtsum"}}};
};

class InferenceSystem {
 public:
  static constexpr int kMaxInputs = kMaxFuzzyInputs;
  static constexpr int kMaxOutputs = 8;
  static constexpr int kMaxSets = 64;  ///< per variable
  static constexpr int kMaxRules = 1024;

  struct Description {
    std::string name;
    SystemKind kind = SystemKind::Mamdani;
    AndMethod and_method = AndMethod::Min;
    OrMethod or_method = OrMethod::Max;
    ImpMethod imp_method = ImpMethod::Min;
    AggMethod agg_method = AggMethod::Max;
    DefuzzMethod defuzz = DefuzzMethod::Centroid;
    std::vector<FuzzyVariable> inputs;   ///< 1 to kMaxInputs
    std::vector<FuzzyVariable> outputs;  ///< 1 to kMaxOutputs
    std::vector<FuzzyRule> rules;
    int resolution = 0;  ///< a .fll defuzzifier's own resolution (0: none given)
  };

  /// Compiles d. Throws std::invalid_argument when it breaks the limits above, a rule names a
  /// set that does not exist, or the defuzzifier does not apply (the readers and the config
  /// checks refuse first, with the file's line or the key).
  InferenceSystem(Description d, Defuzzifier defuzzifier);

  /// Every output at the inputs x[0, input_count()), each clamped to its input's range, into
  /// y[0, output_count()). Mamdani: the exact centroid, or the output range sampled by the
  /// defuzzifier (Discrete: MATLAB's linspace, Trapezoid: Octave's trapz, Midpoint:
  /// fuzzylite's cells); the range's midpoint when no rule fires. Allocates nothing.
  void evaluate(const double* x, double* y) const;
  /// Output `output` alone (the same number evaluate gives it).
  double evaluate_one(const double* x, int output) const;
  /// A two-input system's first output at (x1, x2).
  double evaluate(double x1, double x2) const {
    const double x[2] = {x1, x2};
    return evaluate_one(x, 0);
  }

  int input_count() const { return int(d_.inputs.size()); }
  int output_count() const { return int(d_.outputs.size()); }
  const Description& description() const { return d_; }
  Defuzzifier defuzzifier() const { return defuzzifier_; }
  InferenceSystem with_defuzzifier(Defuzzifier d) const { return InferenceSystem(d_, d); }

  /// Why the exact centroid does not apply to d (empty: it does): a Mamdani system whose
  /// output sets are trimf or trapmf, implication min or prod, aggregation max or sum and
  /// defuzzification centroid has a piecewise-linear aggregate, integrated exactly.
  static std::string exact_centroid_refusal(const Description& d);

  /// Whether output o's sets are triangles sorted by peak with each foot at the neighbouring
  /// peaks: then at most two overlap between consecutive peaks, and the exact min-max
  /// centroid is a closed form over the intervals next to the fired sets.
  bool output_partition(int o) const { return outputs_[size_t(o)].partition; }

  /// A compiled set: its type and parameters, without the name.
  struct Set {
    SetType type = SetType::Tri;
    std::array<double, 4> p{};
    double operator()(double x) const {
      return type == SetType::Tri ? Triangle{p[0], p[1], p[2]}(x) : membership(type, p, x);
    }
  };
  /// The output sets that fire and their strengths: merged per set where that gives the same
  /// bits (max aggregation; prod implication with sum aggregation), else one per rule.
  struct Fired {
    int count = 0;
    std::array<int, kMaxRules> set;
    std::array<double, kMaxRules> strength;
  };

 private:
  /// One input: its range and sets, and where each set can be non-zero. The cuts are the
  /// range's ends and every set's support ends inside it; cell j is [cuts[j], cuts[j + 1])
  /// (the last one the point hi), and its candidates are the sets that cover it or are
  /// non-zero at its left end: every set with non-zero membership at an x in the cell.
  struct Input {
    double lo = -1.0, hi = 1.0;
    std::vector<Set> sets;
    /// Triangles sorted by peak, each foot at the neighbouring peaks: at x only the two sets
    /// around it (k - 1 and k, k the peaks <= x) can be non-zero.
    bool partition = false;
    std::vector<double> cuts;
    std::vector<int> cell_begin;  ///< candidates of cell j: cell_sets[cell_begin[j], [j + 1])
    std::vector<int> cell_sets;
  };
  struct Output {
    double lo = -1.0, hi = 1.0;
    std::vector<Set> sets;
    bool partition = false;
  };
  /// A rule as evaluated: antecedents (as the Description's), consequent per output, weight.
  struct Rule {
    std::array<int, kMaxInputs> antecedent{};
    std::array<HedgeChain, kMaxInputs> hedges{};
    std::array<int, kMaxOutputs> consequent{};
    double weight = 1.0;
    bool is_or = false;
  };
  /// The rules that fire, in the Description's order, with their strengths.
  struct Firing {
    int count = 0;
    std::array<int, kMaxRules> rule;
    std::array<double, kMaxRules> strength;
  };
  /// The sets of each input with non-zero membership at x: indices and memberships.
  struct Active {
    std::array<int, kMaxInputs> count{};
    std::array<std::array<int, kMaxSets>, kMaxInputs> set;
    std::array<std::array<double, kMaxSets>, kMaxInputs> mu;
  };

  void compile();
  void active_sets(const double* x, Active& a) const;
  void fire(const Active& a, Firing& f) const;
  template <typename Visit>
  void for_each_active_cell(const Active& a, Visit visit) const;
  double partition_min_max(const Active& a, int o) const;
  double two_partitions_min_max(const double* x, int o) const;
  double defuzzify(const double* x, const Firing& f, int o) const;

  Description d_;
  Defuzzifier defuzzifier_;
  int n_in_ = 0, n_out_ = 0;
  std::vector<Input> inputs_;
  std::vector<Output> outputs_;
  std::vector<Rule> rules_;
  /// AND rules naming a set of every input are indexed by their cell of the set grid
  /// (cell (i, j, k) = (i n_2 + j) n_3 + k): only the cells of active sets are visited.
  std::array<int, kMaxInputs> grid_size_{};
  std::vector<int> grid_begin_, grid_rules_;
  /// The grid's rules' consequents (output o: [o * grid_rules_.size(), ...)) and weights.
  std::vector<int> grid_consequent_;
  std::vector<double> grid_weight_;
  /// The min-max partition's grid when every cell holds at most one rule, of weight 1 (the
  /// paper's fuzzy PD): output o's consequent of cell c at [o * cells + c], -1 for none.
  std::vector<int> cell_consequent_;
  std::vector<int> loose_rules_;  ///< the others (OR, NOT, don't care), visited always
  /// Mamdani min-max with the exact centroid, every rule in the grid and every output a
  /// partition: the output sets' strengths straight from the grid, the closed-form centroid.
  bool partition_min_max_ = false;
  /// That, with two inputs each a partition and at most one rule of weight 1 per cell (the
  /// paper's fuzzy PD): at most two sets per input, four cells, no candidate lists.
  bool two_partitions_ = false;
};

}  // namespace rrr
