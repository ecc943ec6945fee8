// SPDX-License-Identifier: BSD-3-Clause
// The inference system's evaluation (model.md 5.3b, 6b): the active sets of each input from
// its compiled cells, the rules' firing strengths (the grid's cells of the active sets, then
// the loose rules), and the defuzzification of each output. The compile step that builds the
// cells and the grid is inference_system.cpp's. Allocates nothing.
#include <algorithm>
#include <cmath>

#include "defuzzify.hpp"
#include "rrr/control/inference_system.hpp"

namespace rrr {

namespace {

/// Up to this many cuts an input's cell is found by a scan (its branches predict better
/// than a binary search's on a few values), beyond it by bisection.
constexpr int kScannedCuts = 16;

/// Sorts the first n of the fired rules by their index (few and nearly sorted: insertion).
template <typename Firing>
void sort_by_rule(Firing& f, int from, int n) {
  for (int i = from + 1; i < n; ++i)
    for (int j = i; j > from && f.rule[size_t(j - 1)] > f.rule[size_t(j)]; --j) {
      std::swap(f.rule[size_t(j - 1)], f.rule[size_t(j)]);
      std::swap(f.strength[size_t(j - 1)], f.strength[size_t(j)]);
    }
}

}  // namespace

// The candidates of x's cell are evaluated in index order and kept when non-zero: the sets a
// full scan would keep, in the same order, with the same memberships. NaN (no cell) scans all.
void InferenceSystem::active_sets(const double* x, Active& a) const {
  for (int w = 0; w < n_in_; ++w) {
    const Input& in = inputs_[size_t(w)];
    // Local pointers: the stores into `a` below cannot then make the compiler reload them.
    const Set* sets = in.sets.data();
    const double* cuts = in.cuts.data();
    const int* cell_begin = in.cell_begin.data();
    const int* cell_sets = in.cell_sets.data();
    int* set = a.set[size_t(w)].data();
    double* mu = a.mu[size_t(w)].data();
    const double v = x[w];
    int count = 0;
    auto keep = [&](int k) {
      if (const double m = sets[k](v); m > 0.0) set[count] = k, mu[count++] = m;
    };
    if (std::isnan(v)) {
      for (int k = 0; k < int(in.sets.size()); ++k) keep(k);
    } else {
      // x's cell: the last cut <= x (x >= lo = cuts[0]); a few cuts are scanned in order.
      const int n = int(in.cuts.size());
      int j = 0;
      if (n <= kScannedCuts)
        while (j + 1 < n && cuts[j + 1] <= v) ++j;
      else
        j = std::max(0, int(std::upper_bound(cuts, cuts + n, v) - cuts) - 1);
      for (int c = cell_begin[j]; c < cell_begin[j + 1]; ++c) keep(cell_sets[c]);
    }
    a.count[size_t(w)] = count;
  }
  for (int w = n_in_; w < kMaxInputs; ++w) {  // the padding: one set of membership 1
    a.count[size_t(w)] = 1;
    a.set[size_t(w)][0] = 0;
    a.mu[size_t(w)][0] = 1.0;
  }
}

// A rule's strength: its antecedents' memberships (1 - mu for NOT) combined left to right by
// AND or OR, times its weight; rules that do not fire (strength 0) add nothing anywhere.
void InferenceSystem::fire(const Active& a, Firing& f) const {
  const bool prod = d_.and_method == AndMethod::Prod;
  f.count = 0;
  const auto& m0 = a.mu[0];
  const auto& m1 = a.mu[1];
  const auto& m2 = a.mu[2];
  // No grid (more than kMaxCells cells): every rule is loose, grid_begin_ holds one entry.
  if (grid_begin_.size() > 1)
    for (int p = 0; p < a.count[0]; ++p)
      for (int q = 0; q < a.count[1]; ++q)
        for (int t = 0; t < a.count[2]; ++t) {
          const int cell =
              (a.set[0][size_t(p)] * grid_size_[1] + a.set[1][size_t(q)]) * grid_size_[2] +
              a.set[2][size_t(t)];
          for (int g = grid_begin_[size_t(cell)]; g < grid_begin_[size_t(cell + 1)]; ++g) {
            const int r = grid_rules_[size_t(g)];
            double s =
                prod ? m0[size_t(p)] * m1[size_t(q)] : std::min(m0[size_t(p)], m1[size_t(q)]);
            s = prod ? s * m2[size_t(t)] : std::min(s, m2[size_t(t)]);
            s *= rules_[size_t(r)].weight;
            if (s > 0.0) f.rule[size_t(f.count)] = r, f.strength[size_t(f.count++)] = s;
          }
        }
  sort_by_rule(f, 0, f.count);
  if (loose_rules_.empty()) return;
  // Every input's memberships, 0 for the sets that are not active.
  std::array<std::array<double, kMaxSets>, kMaxInputs> mu;
  for (int w = 0; w < n_in_; ++w) {
    std::fill_n(mu[size_t(w)].begin(), inputs_[size_t(w)].sets.size(), 0.0);
    for (int c = 0; c < a.count[size_t(w)]; ++c)
      mu[size_t(w)][size_t(a.set[size_t(w)][size_t(c)])] = a.mu[size_t(w)][size_t(c)];
  }
  const int from_grid = f.count;
  for (const int r : loose_rules_) {
    const Rule& rule = rules_[size_t(r)];
    std::array<double, kMaxInputs> m{};
    int terms = 0;
    for (int w = 0; w < n_in_; ++w) {
      const int k = rule.antecedent[size_t(w)];
      if (k > 0) m[size_t(terms++)] = rule.hedges[size_t(w)](mu[size_t(w)][size_t(k - 1)]);
      if (k < 0) m[size_t(terms++)] = 1.0 - mu[size_t(w)][size_t(-k - 1)];
    }
    double s = m[0];  // the readers refuse a rule without an antecedent
    for (int t = 1; t < terms; ++t) {
      if (rule.is_or)
        s = d_.or_method == OrMethod::Max ? std::max(s, m[size_t(t)])
                                          : s + m[size_t(t)] - s * m[size_t(t)];
      else
        s = prod ? s * m[size_t(t)] : std::min(s, m[size_t(t)]);
    }
    s *= rule.weight;
    if (s > 0.0) f.rule[size_t(f.count)] = r, f.strength[size_t(f.count++)] = s;
  }
  if (from_grid > 0) sort_by_rule(f, 0, f.count);
}

// The grid's cells of the active sets, each with its min-max antecedent strength
// min(mu_1, mu_2, mu_3) (the padding's 1 leaves a two-input min as it is).
template <typename Visit>
void InferenceSystem::for_each_active_cell(const Active& a, Visit visit) const {
  for (int p = 0; p < a.count[0]; ++p) {
    const int row = a.set[0][size_t(p)] * grid_size_[1];
    for (int q = 0; q < a.count[1]; ++q) {
      const int plane = (row + a.set[1][size_t(q)]) * grid_size_[2];
      const double m01 = std::min(a.mu[0][size_t(p)], a.mu[1][size_t(q)]);
      for (int t = 0; t < a.count[2]; ++t)
        visit(plane + a.set[2][size_t(t)], std::min(m01, a.mu[2][size_t(t)]));
    }
  }
}

// The min-max partition's output-set strengths straight from the grid: max is exact and
// commutative, so the order of the cells does not matter. A cell's rule of weight 1 gives
// m * 1 = m: the one-rule cells' table (cell_consequent_) gives the same strengths.
double InferenceSystem::partition_min_max(const Active& a, int o) const {
  const Output& out = outputs_[size_t(o)];
  fuzzy::SetStrengths s(int(out.sets.size()));
  int first = s.first, last = s.last;
  // SetStrengths::raise, with the range kept in registers until the loop ends.
  auto raise = [&](int k, double v) {
    s.w[size_t(k)] = std::max(s.w[size_t(k)], v);
    first = std::min(first, k);
    last = std::max(last, k);
  };
  if (!cell_consequent_.empty()) {
    const int* consequent = cell_consequent_.data() + size_t(o) * (grid_begin_.size() - 1);
    for_each_active_cell(a, [&](int cell, double m) {
      if (const int k = consequent[cell]; k >= 0 && m > 0.0) raise(k, m);
    });
  } else {
    const int* consequent = grid_consequent_.data() + size_t(o) * grid_rules_.size();
    const int* begin = grid_begin_.data();
    const double* weight = grid_weight_.data();
    for_each_active_cell(a, [&](int cell, double m) {
      for (int g = begin[cell]; g < begin[cell + 1]; ++g) {
        const int k = consequent[g];
        if (k < 0) continue;
        if (const double v = m * weight[g]; v > 0.0) raise(k, v);
      }
    });
  }
  s.first = first, s.last = last;
  const fuzzy::OutputView view{out.sets.data(), int(out.sets.size()), out.lo, out.hi};
  if (s.last < 0) return view.middle();  // no rule fires
  return fuzzy::partition_min_max_centroid(view, s);
}

// The same strengths as partition_min_max by the same max(w, min(mu_1, mu_2)), the active
// sets found without candidate lists: in a partition they are k - 1 and k, k the peaks <= x,
// evaluated by the same Triangle and kept by the same test (mu > 0), so the lists are
// active_sets' own. A NaN input (no cell) goes the general way.
double InferenceSystem::two_partitions_min_max(const double* x, int o) const {
  int set[2][2], count[2];
  double mu[2][2];
  for (int w = 0; w < 2; ++w) {
    const std::vector<Set>& sets = inputs_[size_t(w)].sets;
    const int n = int(sets.size());
    const double v = x[w];
    int k = 0;
    while (k < n && sets[size_t(k)].p[1] <= v) ++k;
    int c = 0;
    for (int i = std::max(0, k - 1); i <= std::min(n - 1, k); ++i) {
      const auto& p = sets[size_t(i)].p;
      if (const double m = Triangle{p[0], p[1], p[2]}(v); m > 0.0) set[w][c] = i, mu[w][c++] = m;
    }
    count[w] = c;
  }
  const Output& out = outputs_[size_t(o)];
  fuzzy::SetStrengths s(int(out.sets.size()));
  const int* consequent = cell_consequent_.data() + size_t(o) * (grid_begin_.size() - 1);
  for (int p = 0; p < count[0]; ++p)
    for (int q = 0; q < count[1]; ++q)
      if (const int k = consequent[set[0][p] * grid_size_[1] + set[1][q]]; k >= 0)
        s.raise(k, std::min(mu[0][p], mu[1][q]));
  const fuzzy::OutputView view{out.sets.data(), int(out.sets.size()), out.lo, out.hi};
  if (s.last < 0) return view.middle();  // no rule fires
  return fuzzy::partition_min_max_centroid(view, s);
}

double InferenceSystem::defuzzify(const double* x, const Firing& f, int o) const {
  const Output& out = outputs_[size_t(o)];
  const fuzzy::OutputView view{out.sets.data(), int(out.sets.size()), out.lo, out.hi};
  if (d_.kind == SystemKind::Sugeno) {  // MATLAB's weighted average, rule by rule
    double num = 0.0, den = 0.0;
    for (int i = 0; i < f.count; ++i) {
      const Rule& r = rules_[size_t(f.rule[size_t(i)])];
      const int k = r.consequent[size_t(o)];
      if (k < 0) continue;
      num += f.strength[size_t(i)] * d_.outputs[size_t(o)].sets[size_t(k)].value(x, n_in_);
      den += f.strength[size_t(i)];
    }
    if (!(den > 0.0)) return view.middle();
    return d_.defuzz == DefuzzMethod::Wtsum ? num : num / den;
  }
  // Rules with the same consequent merged into one strength where that gives the same bits:
  // prod-sum (sum_r w_r U(y) as (sum_r w_r) U(y), rounded as the paper's fuzzy PD rounds it)
  // and max aggregation, where max_r imp(w_r, U(y)) = imp(max_r w_r, U(y)) exactly (min and
  // max pick an operand; rounding w U is monotone in w). Fewer terms at each of the output
  // samples: the aggregate is most of an evaluation's cost.
  const bool sum_merge = d_.imp_method == ImpMethod::Prod && d_.agg_method == AggMethod::Sum;
  const bool max_merge = d_.agg_method == AggMethod::Max;
  Fired fired;
  for (int i = 0; i < f.count; ++i) {
    const int k = rules_[size_t(f.rule[size_t(i)])].consequent[size_t(o)];
    if (k < 0) continue;
    const double s = f.strength[size_t(i)];
    if (sum_merge || max_merge) {
      int j = 0;
      while (j < fired.count && fired.set[size_t(j)] != k) ++j;
      if (j == fired.count)
        fired.set[size_t(fired.count)] = k, fired.strength[size_t(fired.count++)] = 0.0;
      fired.strength[size_t(j)] =
          sum_merge ? fired.strength[size_t(j)] + s : std::max(fired.strength[size_t(j)], s);
    } else {
      fired.set[size_t(fired.count)] = k;
      fired.strength[size_t(fired.count++)] = s;
    }
  }
  if (fired.count == 0) return view.middle();
  if (defuzzifier_.rule == CentroidRule::Exact)
    return fuzzy::exact_centroid(view, fired, d_.imp_method, d_.agg_method, out.partition);
  return fuzzy::sampled_defuzzify(view, fired, d_.imp_method, d_.agg_method, d_.defuzz,
                                  defuzzifier_);
}

double InferenceSystem::evaluate_one(const double* x_in, int output) const {
  std::array<double, kMaxInputs> x;
  if (two_partitions_) {  // the paper's fuzzy PD: its two inputs, then the two-set path
    x[0] = std::clamp(x_in[0], inputs_[0].lo, inputs_[0].hi);
    x[1] = std::clamp(x_in[1], inputs_[1].lo, inputs_[1].hi);
    if (!std::isnan(x[0]) && !std::isnan(x[1])) return two_partitions_min_max(x.data(), output);
  }
  for (int w = 0; w < n_in_; ++w)
    x[size_t(w)] = std::clamp(x_in[w], inputs_[size_t(w)].lo, inputs_[size_t(w)].hi);
  Active a;
  active_sets(x.data(), a);
  if (partition_min_max_) return partition_min_max(a, output);
  Firing f;
  fire(a, f);
  return defuzzify(x.data(), f, output);
}

void InferenceSystem::evaluate(const double* x_in, double* y) const {
  std::array<double, kMaxInputs> x;
  for (int w = 0; w < n_in_; ++w)
    x[size_t(w)] = std::clamp(x_in[w], inputs_[size_t(w)].lo, inputs_[size_t(w)].hi);
  if (two_partitions_ && !std::isnan(x[0]) && !std::isnan(x[1])) {
    for (int o = 0; o < n_out_; ++o) y[o] = two_partitions_min_max(x.data(), o);
    return;
  }
  Active a;
  active_sets(x.data(), a);
  if (partition_min_max_) {
    for (int o = 0; o < n_out_; ++o) y[o] = partition_min_max(a, o);
    return;
  }
  Firing f;
  fire(a, f);
  for (int o = 0; o < n_out_; ++o) y[o] = defuzzify(x.data(), f, o);
}

}  // namespace rrr
