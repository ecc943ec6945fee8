// SPDX-License-Identifier: BSD-3-Clause
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "rrr/tuning/fis_genes.hpp"

namespace rrr {

namespace {

/// The least width or transition width, a fraction of the variable's width W (model.md 6c).
constexpr double kLeastWidthFraction = 1e-3;
/// gbellmf's exponent b = b_0 2^g, g in [-kExponentOctaves, kExponentOctaves].
constexpr double kExponentOctaves = 2.0;
/// The least gap d between consecutive position parameters of a set, a fraction of W.
constexpr double kLeastGapFraction = 1e-3;

/// What each parameter of a set type is: P a position, W a width, S a slope, E an exponent,
/// C a Sugeno linear coefficient.
std::string roles(SetType t, int inputs) {
  switch (t) {
    case SetType::Tri:
      return "PPP";
    case SetType::Trap:
    case SetType::Pi:
      return "PPPP";
    case SetType::Gauss:
      return "WP";
    case SetType::Gauss2:
      return "WPWP";
    case SetType::Gbell:
      return "WEP";
    case SetType::Sig:
      return "SP";
    case SetType::Dsig:
    case SetType::Psig:
      return "SPSP";
    case SetType::S:
    case SetType::Z:
      return "PP";
    case SetType::Constant:
      return "P";
    case SetType::Linear:
      return std::string(size_t(inputs), 'C') + "P";
  }
  return "";
}

/// The parameters that must stay in order inside a set (a <= b <= c ...).
bool ordered_positions(SetType t) {
  return t == SetType::Tri || t == SetType::Trap || t == SetType::Pi || t == SetType::S ||
         t == SetType::Z;
}

/// A set's centre as weights of its parameters (model.md "Round-4 decisions"); none for a
/// Sugeno output's.
std::vector<std::pair<int, double>> centre_weights(SetType t) {
  switch (t) {
    case SetType::Tri:
    case SetType::Gauss:
    case SetType::Sig:
      return {{1, 1.0}};
    case SetType::Gbell:
      return {{2, 1.0}};
    case SetType::Trap:
    case SetType::Pi:
      return {{1, 0.5}, {2, 0.5}};
    case SetType::S:
    case SetType::Z:
      return {{0, 0.5}, {1, 0.5}};
    case SetType::Gauss2:
    case SetType::Dsig:
    case SetType::Psig:
      return {{1, 0.5}, {3, 0.5}};
    case SetType::Constant:
    case SetType::Linear:
      return {};
  }
  return {};
}

const FuzzyVariable& variable_of(const FisDescription& d, const SetRef& r) {
  return r.output ? d.outputs[size_t(r.variable)] : d.inputs[size_t(r.variable)];
}

double half_width(const FuzzyVariable& v) {
  return 0.5 * (v.hi - v.lo);
}

/// Where a position may go: the range widened by its width on each side; a Sugeno output's
/// constants within its range (within the constants' hull when the range is [0 0]).
std::pair<double, double> position_bounds(const FuzzyVariable& v, int inputs) {
  const bool sugeno =
      !v.sets.empty() && (v.sets[0].type == SetType::Constant || v.sets[0].type == SetType::Linear);
  if (!sugeno) return {v.lo - (v.hi - v.lo), v.hi + (v.hi - v.lo)};
  if (v.hi > v.lo) return {v.lo, v.hi};
  double lo = INFINITY, hi = -INFINITY;
  for (const FuzzySet& s : v.sets) {
    const double c = s.type == SetType::Constant ? s.p[0] : s.p[size_t(inputs)];
    lo = std::min(lo, c), hi = std::max(hi, c);
  }
  return {lo, hi};
}

/// A name's characters that a CSV header keeps plainly.
std::string plain(const std::string& s) {
  std::string out = s;
  for (char& c : out)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return out;
}

/// The column-name part of each set of v: its plain name, or, when two sets of v share one
/// (names differing only in characters plain() replaces, a repeated or an empty name), every
/// set's plain name after its position (s1_, s2_, ...): a column name stays unique, and one
/// name (mf_<in|out><variable>_<set part>_<parameter>) reads back to one parameter.
std::vector<std::string> set_parts(const FuzzyVariable& v) {
  std::vector<std::string> parts;
  for (const FuzzySet& s : v.sets) parts.push_back(plain(s.name));
  std::vector<std::string> sorted = parts;
  std::sort(sorted.begin(), sorted.end());
  const bool unique = std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end() &&
                      (sorted.empty() || !sorted.front().empty());
  if (!unique)
    for (size_t k = 0; k < parts.size(); ++k)
      parts[k] = "s" + std::to_string(k + 1) + "_" + parts[k];
  return parts;
}

/// The variable index a name means by its own name (by an alias: aliases given), -1 if none.
int variable_index(const std::vector<FuzzyVariable>& vs, const std::string& name,
                   const std::vector<std::string>* aliases = nullptr) {
  for (size_t k = 0; k < vs.size(); ++k)
    if (aliases ? k < aliases->size() && (*aliases)[k] == name : vs[k].name == name) return int(k);
  return -1;
}

}  // namespace

std::string select_sets(const FisDescription& d, const std::vector<std::string>& names,
                        std::vector<SetRef>& sets, const std::vector<std::string>& input_aliases) {
  std::vector<SetRef> chosen;
  auto add_all = [&](bool output, int v) {
    const FuzzyVariable& var = output ? d.outputs[size_t(v)] : d.inputs[size_t(v)];
    for (size_t k = 0; k < var.sets.size(); ++k) chosen.push_back({output, v, int(k)});
  };
  if (names.empty()) {
    for (size_t v = 0; v < d.inputs.size(); ++v) add_all(false, int(v));
    for (size_t v = 0; v < d.outputs.size(); ++v) add_all(true, int(v));
  }
  std::vector<std::string> output_aliases;
  for (size_t k = 0; k < d.outputs.size(); ++k)
    output_aliases.push_back("output" + std::to_string(k + 1));
  for (const std::string& n : names) {
    const size_t dot = n.rfind('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == n.size())
      return "'" + n + "' is not VARIABLE.SET or VARIABLE.*";
    const std::string var = n.substr(0, dot), set = n.substr(dot + 1);
    // The variable by its own name, else by an alias; a name that is one variable's own and
    // another's alias is refused: either reading would surprise.
    const int own_in = variable_index(d.inputs, var), own_out = variable_index(d.outputs, var);
    const int alias_in = variable_index(d.inputs, var, &input_aliases),
              alias_out = variable_index(d.outputs, var, &output_aliases);
    const bool own = own_in >= 0 || own_out >= 0;
    const bool output = own ? own_in < 0 : alias_in < 0;
    const int v = own ? (own_in >= 0 ? own_in : own_out) : (alias_in >= 0 ? alias_in : alias_out);
    if (v < 0) return "'" + n + "': the system has no variable '" + var + "'";
    const int other = alias_in >= 0 ? alias_in : alias_out;
    const bool other_output = alias_in < 0;
    if (own && other >= 0 && (other != v || other_output != output))
      return "'" + n + "': '" + var + "' is the name of " + (output ? "output " : "input ") +
             std::to_string(v + 1) + " and the alias of " + (other_output ? "output " : "input ") +
             std::to_string(other + 1) + ": name it by its other name";
    const FuzzyVariable& fv = output ? d.outputs[size_t(v)] : d.inputs[size_t(v)];
    if (set == "*") {
      add_all(output, v);
      continue;
    }
    const auto it = std::find_if(fv.sets.begin(), fv.sets.end(),
                                 [&](const FuzzySet& s) { return s.name == set; });
    if (it == fv.sets.end())
      return "'" + n + "': variable '" + fv.name + "' has no set '" + set + "'";
    chosen.push_back({output, v, int(it - fv.sets.begin())});
  }
  // The description's order, each set once.
  auto key = [](const SetRef& r) { return std::make_tuple(r.output, r.variable, r.set); };
  std::sort(chosen.begin(), chosen.end(),
            [&](const SetRef& a, const SetRef& b) { return key(a) < key(b); });
  chosen.erase(std::unique(chosen.begin(), chosen.end()), chosen.end());
  sets = chosen;
  return "";
}

std::vector<MfGene> mf_genes(const FisDescription& d, const std::vector<SetRef>& sets) {
  std::vector<MfGene> genes;
  const int inputs = int(d.inputs.size());
  for (const SetRef& r : sets) {
    const FuzzyVariable& v = variable_of(d, r);
    const FuzzySet& s = v.sets[size_t(r.set)];
    const double W = v.hi - v.lo, hw = half_width(v);
    const auto [lo, hi] = position_bounds(v, inputs);
    const double hw_u = 0.5 * (hi - lo);
    const std::string role = roles(s.type, inputs);
    const std::string set_part = set_parts(v)[size_t(r.set)];
    for (int k = 0; k < int(role.size()); ++k) {
      const double p0 = s.p[size_t(k)];
      MfGene g{r,
               k,
               MfScale::Position,
               1.0,
               0.0,
               0.0,
               std::string(r.output ? "mf_out" : "mf_in") + std::to_string(r.variable + 1) + "_" +
                   set_part + "_" + std::to_string(k + 1)};
      const char c = role[size_t(k)];
      if (c == 'P' || c == 'C') {
        // A Sugeno slope within +-hw_u / hw_input, displaced in those units.
        const double unit =
            c == 'C' ? hw_u / half_width(d.inputs[size_t(k)]) : (hw > 0 ? hw : hw_u);
        const double a = c == 'C' ? -unit : lo, b = c == 'C' ? unit : hi;
        if (!(unit > 0.0)) continue;
        g.unit = unit;
        g.lower = (a - p0) / unit, g.upper = (b - p0) / unit;
      } else if (c == 'E') {
        if (!(p0 != 0.0)) continue;
        g.scale = MfScale::Width;
        g.lower = -kExponentOctaves, g.upper = kExponentOctaves;
      } else {
        const double w0 = c == 'W' ? std::abs(p0) : 1.0 / std::abs(p0);
        if (!(w0 > 0.0) || !std::isfinite(w0) || !(W > 0.0)) continue;
        g.scale = c == 'W' ? MfScale::Width : MfScale::Slope;
        g.lower = std::log2(kLeastWidthFraction * W / w0), g.upper = std::log2(W / w0);
      }
      // The start is always inside (g = 0), also when it lies beyond the bounds.
      g.lower = std::min(g.lower, 0.0), g.upper = std::max(g.upper, 0.0);
      if (g.lower == g.upper) continue;
      genes.push_back(g);
    }
  }
  return genes;
}

std::vector<ga::LinearConstraint> mf_constraints(const FisDescription& d,
                                                 const std::vector<MfGene>& genes, size_t offset,
                                                 size_t n) {
  // Each position parameter as start + coefficient * gene (no gene: the start alone).
  std::map<std::tuple<bool, int, int, int>, size_t> gene_at;
  for (size_t k = 0; k < genes.size(); ++k)
    if (genes[k].scale == MfScale::Position)
      gene_at[{genes[k].set.output, genes[k].set.variable, genes[k].set.set, genes[k].parameter}] =
          k;
  std::vector<ga::LinearConstraint> out;
  // sum_i w_i p_i(x) <= bound, with p_i = p_0 + unit g: a x <= bound - sum_i w_i p_0.
  struct Term {
    SetRef set;
    int parameter;
    double weight;
  };
  auto constraint = [&](const std::vector<Term>& terms, double bound) {
    ga::LinearConstraint c{std::vector<double>(n, 0.0), bound};
    bool moves = false;
    for (const Term& t : terms) {
      const FuzzySet& s = variable_of(d, t.set).sets[size_t(t.set.set)];
      c.b -= t.weight * s.p[size_t(t.parameter)];
      const auto it = gene_at.find({t.set.output, t.set.variable, t.set.set, t.parameter});
      if (it == gene_at.end()) continue;
      c.a[offset + it->second] += t.weight * genes[it->second].unit;
      moves = true;
    }
    if (moves) out.push_back(c);
  };
  std::vector<SetRef> tuned;
  for (const MfGene& g : genes)
    if (tuned.empty() || !(tuned.back() == g.set)) tuned.push_back(g.set);
  // Inside a set: p_k + d_k <= p_(k+1), d_k = min(d, the start's gap).
  for (const SetRef& r : tuned) {
    const FuzzyVariable& v = variable_of(d, r);
    const FuzzySet& s = v.sets[size_t(r.set)];
    if (!ordered_positions(s.type)) continue;
    const double d_least = kLeastGapFraction * (v.hi - v.lo);
    for (int k = 0; k + 1 < parameter_count(s.type); ++k) {
      const double gap = s.p[size_t(k + 1)] - s.p[size_t(k)];
      if (gap < 0.0) continue;  // a set that is out of order in the start stays free
      constraint({{r, k, 1.0}, {r, k + 1, -1.0}}, -std::min(d_least, gap));
    }
  }
  // The centres of each variable's sets non-decreasing in the start's order.
  auto order_centres = [&](bool output, const std::vector<FuzzyVariable>& vs) {
    for (size_t v = 0; v < vs.size(); ++v) {
      const std::vector<FuzzySet>& sets = vs[v].sets;
      auto centre = [&](size_t k) {
        double c = 0.0;
        for (const auto& [p, w] : centre_weights(sets[k].type)) c += w * sets[k].p[size_t(p)];
        return c;
      };
      std::vector<size_t> order(sets.size());
      std::iota(order.begin(), order.end(), 0);
      std::stable_sort(order.begin(), order.end(),
                       [&](size_t a, size_t b) { return centre(a) < centre(b); });
      for (size_t k = 0; k + 1 < order.size(); ++k) {
        std::vector<Term> terms;
        const SetRef a{output, int(v), int(order[k])}, b{output, int(v), int(order[k + 1])};
        for (const auto& [p, w] : centre_weights(sets[order[k]].type)) terms.push_back({a, p, w});
        for (const auto& [p, w] : centre_weights(sets[order[k + 1]].type))
          terms.push_back({b, p, -w});
        if (!terms.empty()) constraint(terms, 0.0);
      }
    }
  };
  order_centres(false, d.inputs);
  order_centres(true, d.outputs);
  return out;
}

void apply_mf_genes(FisDescription& d, const std::vector<MfGene>& genes, const double* g) {
  for (size_t k = 0; k < genes.size(); ++k) {
    const MfGene& m = genes[k];
    FuzzyVariable& v =
        m.set.output ? d.outputs[size_t(m.set.variable)] : d.inputs[size_t(m.set.variable)];
    double& p = v.sets[size_t(m.set.set)].p[size_t(m.parameter)];
    // exp2 of an integer is exact: a gene on the grid doubles or halves exactly.
    switch (m.scale) {
      case MfScale::Position:
        p += g[k] * m.unit;
        break;
      case MfScale::Width:
        p *= std::exp2(g[k]);
        break;
      case MfScale::Slope:
        p *= std::exp2(-g[k]);
        break;
    }
  }
}

}  // namespace rrr
