// SPDX-License-Identifier: BSD-3-Clause
// The inference system's compile step (model.md 5.3b): a Description checked against the
// engine's limits, each input cut into cells with their candidate sets, the AND rules indexed
// by their cell of the set grid, the min-max partition's fast path chosen. Evaluating the
// compiled form is inference_system_eval.cpp's.
#include "rrr/control/inference_system.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace rrr {

namespace {

void refuse(const std::string& why) {
  throw std::invalid_argument("fis: " + why);
}

/// Where a set can be non-zero: [lo, hi] (infinite for the sets that are nowhere 0).
std::pair<double, double> support(const InferenceSystem::Set& s) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  const auto& p = s.p;
  switch (s.type) {
    case SetType::Tri:
      return {std::min({p[0], p[1], p[2]}), std::max({p[0], p[1], p[2]})};
    case SetType::Trap:
    case SetType::Pi:
      return {std::min({p[0], p[1], p[2], p[3]}), std::max({p[0], p[1], p[2], p[3]})};
    case SetType::S:
      return {std::min(p[0], p[1]), inf};
    case SetType::Z:
      return {-inf, std::max(p[0], p[1])};
    default:
      return {-inf, inf};
  }
}

/// Triangles sorted by peak, each foot at the neighbouring peaks (a_k = b_(k-1), c_k =
/// b_(k+1)), no degenerate side. For an input: where b_(k-1) <= x < b_k every set but k - 1
/// and k is 0 at x (a set below has its right foot at a peak <= x, one above its left foot
/// at a peak > x).
bool is_partition(const std::vector<InferenceSystem::Set>& sets) {
  for (size_t k = 0; k < sets.size(); ++k) {
    const auto& p = sets[k].p;
    if (sets[k].type != SetType::Tri || !(p[0] < p[1] && p[1] < p[2])) return false;
    if (k > 0 && (p[0] != sets[k - 1].p[1] || sets[k - 1].p[2] != p[1])) return false;
  }
  return true;
}

}  // namespace

std::string InferenceSystem::exact_centroid_refusal(const Description& d) {
  if (d.kind != SystemKind::Mamdani) return "";
  if (d.defuzz != DefuzzMethod::Centroid)
    return std::string("its defuzzification is ") + enum_name(d.defuzz) + ", not centroid";
  if (d.imp_method != ImpMethod::Min && d.imp_method != ImpMethod::Prod)
    return "its implication is not min or prod";
  if (d.agg_method == AggMethod::Probor) return "its aggregation is probor, not max or sum";
  for (const FuzzyVariable& v : d.outputs)
    for (const FuzzySet& s : v.sets)
      if (s.type != SetType::Tri && s.type != SetType::Trap)
        return "output '" + v.name + "' has a " + enum_name(s.type) + " set ('" + s.name +
               "'), not trimf or trapmf";
  return "";
}

InferenceSystem::InferenceSystem(Description d, Defuzzifier defuzzifier)
    : d_(std::move(d)), defuzzifier_(defuzzifier) {
  n_in_ = int(d_.inputs.size());
  n_out_ = int(d_.outputs.size());
  if (n_in_ < 1 || n_in_ > kMaxInputs) refuse("one to three inputs");
  if (n_out_ < 1 || n_out_ > kMaxOutputs) refuse("one to eight outputs");
  const bool sugeno = d_.kind == SystemKind::Sugeno;
  for (const auto* list : {&d_.inputs, &d_.outputs})
    for (const FuzzyVariable& v : *list) {
      // A Sugeno output's range is not used (MATLAB's [0 0] loads).
      const bool range_used = !(sugeno && list == &d_.outputs);
      if (v.sets.empty() || v.sets.size() > size_t(kMaxSets) ||
          (range_used ? !(v.lo < v.hi) : !(v.lo <= v.hi)))
        refuse("variable '" + v.name + "' has no sets, too many, or an empty range");
    }
  if (d_.rules.empty() || d_.rules.size() > size_t(kMaxRules)) refuse("no rules or too many");
  for (const FuzzyRule& r : d_.rules) {
    for (int w = 0; w < kMaxInputs; ++w) {
      const int n = w < n_in_ ? int(d_.inputs[size_t(w)].sets.size()) : 0;
      if (std::abs(r.antecedent[size_t(w)]) > n) refuse("a rule names a missing input set");
    }
    if (r.consequent.size() != size_t(n_out_)) refuse("a rule has no consequent per output");
    for (int o = 0; o < n_out_; ++o)
      if (r.consequent[size_t(o)] < -1 ||
          r.consequent[size_t(o)] >= int(d_.outputs[size_t(o)].sets.size()))
        refuse("a rule names a missing output set");
  }
  if (!sugeno) {
    if (defuzzifier_.rule == CentroidRule::Exact) {
      const std::string why = exact_centroid_refusal(d_);
      if (!why.empty()) refuse("the exact centroid needs a piecewise-linear system: " + why);
    } else if (defuzzifier_.samples < 2) {
      refuse("a sampled centroid needs at least 2 samples");
    }
  }
  compile();
}

void InferenceSystem::compile() {
  auto sets_of = [](const FuzzyVariable& v) {
    std::vector<Set> s;
    for (const FuzzySet& f : v.sets) s.push_back({f.type, f.p});
    return s;
  };
  for (const FuzzyVariable& v : d_.inputs) {
    Input in;
    in.lo = v.lo, in.hi = v.hi;
    in.sets = sets_of(v);
    in.cuts = {v.lo, v.hi};
    for (const Set& s : in.sets)
      for (const double x : {support(s).first, support(s).second})
        if (x > v.lo && x < v.hi) in.cuts.push_back(x);
    std::sort(in.cuts.begin(), in.cuts.end());
    in.cuts.erase(std::unique(in.cuts.begin(), in.cuts.end()), in.cuts.end());
    for (size_t j = 0; j < in.cuts.size(); ++j) {
      in.cell_begin.push_back(int(in.cell_sets.size()));
      const bool last = j + 1 == in.cuts.size();
      for (size_t k = 0; k < in.sets.size(); ++k) {
        const auto [a, c] = support(in.sets[k]);
        const bool covers = !last && a <= in.cuts[j] && c >= in.cuts[j + 1];
        if (covers || in.sets[k](in.cuts[j]) > 0.0) in.cell_sets.push_back(int(k));
      }
    }
    in.cell_begin.push_back(int(in.cell_sets.size()));
    in.partition = is_partition(in.sets);
    inputs_.push_back(std::move(in));
  }
  bool partitions = true;
  for (const FuzzyVariable& v : d_.outputs) {
    Output out;
    out.lo = v.lo, out.hi = v.hi;
    out.sets = sets_of(v);
    out.partition = is_partition(out.sets);
    partitions &= out.partition;
    outputs_.push_back(std::move(out));
  }

  // The grid of AND rules: each input's set count, padded with 1 (one set of membership 1).
  long cells = 1;
  for (int w = 0; w < kMaxInputs; ++w) {
    grid_size_[size_t(w)] = w < n_in_ ? int(inputs_[size_t(w)].sets.size()) : 1;
    cells *= grid_size_[size_t(w)];
  }
  constexpr long kMaxCells = 1L << 16;  // beyond it (41^3 and more) every rule is loose
  std::vector<std::vector<int>> in_cell(cells <= kMaxCells ? size_t(cells) : 0);
  for (size_t r = 0; r < d_.rules.size(); ++r) {
    const FuzzyRule& x = d_.rules[r];
    Rule c;
    c.antecedent = x.antecedent;
    c.hedges = x.hedges;
    c.consequent.fill(-1);
    std::copy(x.consequent.begin(), x.consequent.end(), c.consequent.begin());
    c.weight = x.weight;
    c.is_or = x.is_or;
    rules_.push_back(c);
    bool grid = !in_cell.empty() && !x.is_or;
    for (int w = 0; w < n_in_; ++w)
      grid &= x.antecedent[size_t(w)] > 0 && x.hedges[size_t(w)].empty();
    if (!grid) {
      loose_rules_.push_back(int(r));
      continue;
    }
    long cell = 0;
    for (int w = 0; w < kMaxInputs; ++w)
      cell = cell * grid_size_[size_t(w)] + (w < n_in_ ? x.antecedent[size_t(w)] - 1 : 0);
    in_cell[size_t(cell)].push_back(int(r));
  }
  for (const std::vector<int>& c : in_cell) {
    grid_begin_.push_back(int(grid_rules_.size()));
    grid_rules_.insert(grid_rules_.end(), c.begin(), c.end());
  }
  grid_begin_.push_back(int(grid_rules_.size()));
  // The grid's rules as the min-max partition reads them: output by output, then weights.
  for (int o = 0; o < n_out_; ++o)
    for (const int r : grid_rules_)
      grid_consequent_.push_back(rules_[size_t(r)].consequent[size_t(o)]);
  for (const int r : grid_rules_) grid_weight_.push_back(rules_[size_t(r)].weight);
  partition_min_max_ = d_.kind == SystemKind::Mamdani && d_.and_method == AndMethod::Min &&
                       d_.imp_method == ImpMethod::Min && d_.agg_method == AggMethod::Max &&
                       defuzzifier_.rule == CentroidRule::Exact && loose_rules_.empty() &&
                       partitions;
  // One rule of weight 1 per cell at most: a cell's consequent read straight from a table.
  const size_t n_cells = grid_begin_.size() - 1;
  bool single = partition_min_max_;
  for (size_t c = 0; single && c < n_cells; ++c) single = grid_begin_[c + 1] - grid_begin_[c] <= 1;
  for (const double w : grid_weight_) single &= w == 1.0;
  two_partitions_ = single && n_in_ == 2 && inputs_[0].partition && inputs_[1].partition;
  if (single) {
    cell_consequent_.assign(size_t(n_out_) * n_cells, -1);
    for (int o = 0; o < n_out_; ++o)
      for (size_t c = 0; c < n_cells; ++c)
        if (grid_begin_[c + 1] > grid_begin_[c])
          cell_consequent_[size_t(o) * n_cells + c] =
              rules_[size_t(grid_rules_[size_t(grid_begin_[c])])].consequent[size_t(o)];
  }
}

}  // namespace rrr
