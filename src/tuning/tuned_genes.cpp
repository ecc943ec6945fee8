// SPDX-License-Identifier: BSD-3-Clause
#include "rrr/tuning/tuned_genes.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "rrr/tuning/grid.hpp"

namespace rrr {

namespace {

/// The breakpoints' unit-box map, one pair (S1, S2) from (u, t) at u[k], u[k + 1].
void pair_from_unit_box(double delta, const ga::Genes& u, ga::Genes& x, size_t k) {
  // S2 = S1 + delta + (1 - 2 delta - S1) t: at t = 0 the least gap, at t = 1 the upper bound.
  // Clamped: the rounding of the sums must not step over the upper bound.
  x[k] = std::min(1.0 - 2.0 * delta, delta + (1.0 - 3.0 * delta) * u[k]);
  x[k + 1] = std::min(1.0 - delta, x[k] + delta + (1.0 - 2.0 * delta - x[k]) * u[k + 1]);
}

void pair_to_unit_box(double delta, const ga::Genes& x, ga::Genes& u, size_t k) {
  u[k] = std::clamp((x[k] - delta) / (1.0 - 3.0 * delta), 0.0, 1.0);
  const double room = 1.0 - 2.0 * delta - x[k];
  u[k + 1] = room > 0.0 ? std::clamp((x[k + 1] - x[k] - delta) / room, 0.0, 1.0) : 0.0;
}

}  // namespace

GeneGroups canonical(GeneGroups groups) {
  std::sort(groups.begin(), groups.end());
  groups.erase(std::unique(groups.begin(), groups.end()), groups.end());
  return groups;
}

std::string genes_text(const GeneGroups& groups) {
  if (groups.size() == 1) return enum_name(groups.front());
  std::string s;
  for (GeneGroup g : groups) s += (s.empty() ? "" : ", ") + std::string(enum_name(g));
  return "[" + s + "]";
}

FuzzyScaling scaled(const FuzzyScaling& level1, double g_se, double g_sce, double g_su) {
  // exp2 of an integer is exact (a power of two), so g = 0 and g = 1 give the reference's
  // factor and twice it bit for bit.
  // S_i (a FIS reading the integral) is no gene: kept.
  FuzzyScaling s = level1;
  s.se *= std::exp2(g_se);
  s.sce *= std::exp2(g_sce);
  s.su *= std::exp2(g_su);
  return s;
}

bool tunes_system(const GeneGroups& groups) {
  for (GeneGroup g : groups)
    if (g == GeneGroup::Mf || g == GeneGroup::Rules || g == GeneGroup::Weights) return true;
  return false;
}

bool GeneLayout::tunes(GeneGroup g) const {
  return std::find(groups.begin(), groups.end(), g) != groups.end();
}

size_t GeneLayout::count(GeneGroup g) const {
  if (!actuators.empty()) return actuator_count(*this, g);
  if (!tunes(g)) return 0;
  switch (g) {
    case GeneGroup::Breakpoints:
      return 4;
    case GeneGroup::Scaling:
      return scales_output ? 3 : 2;
    case GeneGroup::Gains:
      return gains.size();
    case GeneGroup::Mf:
      return mf.size();
    case GeneGroup::Rules:
      return rules.size();
    case GeneGroup::Weights:
      return system ? system->rules.size() : 0;
  }
  return 0;
}

size_t GeneLayout::offset(GeneGroup g) const {
  if (!actuators.empty()) return actuators.front().offset(g);
  size_t k = 0;
  for (const auto& [group, name] : EnumNames<GeneGroup>::table) {
    if (group == g) break;
    k += count(group);
  }
  return k;
}

size_t GeneLayout::dimension() const {
  size_t n = 0;
  for (const auto& entry : EnumNames<GeneGroup>::table) n += count(entry.first);
  return n;
}

std::vector<std::string> GeneLayout::names() const {
  if (!actuators.empty()) return actuator_names(*this);
  std::vector<std::string> n;
  if (tunes_breakpoints()) n = {"s1_error", "s2_error", "s1_rate", "s2_rate"};
  if (tunes_scaling()) n.insert(n.end(), {"g_se", "g_sce"});
  if (tunes_scaling() && scales_output) n.push_back("g_su");
  if (tunes_gains())
    for (const TunedGain& k : gains) n.push_back("g_" + k.name);
  if (tunes(GeneGroup::Mf))
    for (const MfGene& g : mf) n.push_back(g.name);
  if (tunes(GeneGroup::Rules))
    for (const RuleGene& g : rules) n.push_back(g.name);
  if (tunes(GeneGroup::Weights) && system) {
    const std::vector<std::string> w = weight_gene_names(*system);
    n.insert(n.end(), w.begin(), w.end());
  }
  return n;
}

Candidate GeneLayout::decode(const ga::Genes& x) const {
  if (!actuators.empty()) return actuator_decode(*this, x);
  if (x.size() != dimension())
    throw std::logic_error("GeneLayout::decode: " + std::to_string(x.size()) + " genes, not " +
                           std::to_string(dimension()));
  Candidate c{level1, error, rate, {}, nullptr};
  for (const TunedGain& k : gains) c.gains.push_back(k.reference);
  if (tunes_breakpoints()) {
    const size_t b = offset(GeneGroup::Breakpoints);
    c.error = {x[b], x[b + 1]};
    c.rate = {x[b + 2], x[b + 3]};
  }
  if (tunes_scaling()) {
    const size_t s = offset(GeneGroup::Scaling);
    c.scaling = scaled(level1, x[s], x[s + 1], scales_output ? x[s + 2] : 0.0);
  }
  if (tunes_gains()) {
    // K = K_ref 2^g (model.md 6c): exact at integer g, as the scaling.
    const size_t first = offset(GeneGroup::Gains);
    for (size_t k = 0; k < gains.size(); ++k)
      c.gains[k] = gains[k].reference * std::exp2(x[first + k]);
  }
  if (tunes_system(groups) && system) {
    auto d = std::make_shared<FisDescription>(*system);
    if (tunes(GeneGroup::Mf)) apply_mf_genes(*d, mf, x.data() + offset(GeneGroup::Mf));
    if (tunes(GeneGroup::Rules)) apply_rule_genes(*d, rules, x.data() + offset(GeneGroup::Rules));
    if (tunes(GeneGroup::Weights)) apply_weight_genes(*d, x.data() + offset(GeneGroup::Weights));
    c.system = std::move(d);
  }
  return c;
}

ga::Genes GeneLayout::start() const {
  if (!actuators.empty()) return actuator_start(*this);
  ga::Genes x;
  if (tunes_breakpoints()) x = {error.s1, error.s2, rate.s1, rate.s2};
  x.resize(dimension(), 0.0);  // every log-scaled gene and `mf` gene at its reference
  if (tunes(GeneGroup::Rules))
    for (size_t k = 0; k < rules.size(); ++k)
      x[offset(GeneGroup::Rules) + k] =
          system->rules[size_t(rules[k].rule)].consequent[size_t(rules[k].output)];
  if (tunes(GeneGroup::Weights) && system)
    for (size_t k = 0; k < system->rules.size(); ++k)
      x[offset(GeneGroup::Weights) + k] = system->rules[k].weight;
  return x;
}

ga::Problem GeneLayout::search_space(int bits) const {
  if (!actuators.empty()) return actuator_search_space(*this, bits);
  const double delta = bits > 0 ? std::ldexp(1.0, -bits) : 1e-3;
  const size_t n = dimension();
  ga::Problem p;
  // Each log-scaled gene's half-range: the scaling's, then the gains'.
  std::vector<double> half(n, 0.0);
  for (size_t k = 0; k < count(GeneGroup::Scaling); ++k)
    half[offset(GeneGroup::Scaling) + k] = kScalingGeneBound;
  for (size_t k = 0; k < count(GeneGroup::Gains); ++k)
    half[offset(GeneGroup::Gains) + k] = gain_octaves;
  for (size_t k = 0; k < n; ++k) {
    p.lower.push_back(-half[k]);
    p.upper.push_back(half[k]);
  }
  // The system's genes: `mf` within their bounds rounded inwards to the grid (0, the start,
  // stays inside), the consequents' set indices, the weights.
  const double q = bits > 0 ? std::ldexp(1.0, bits) : 0.0;
  for (size_t k = 0; k < count(GeneGroup::Mf); ++k) {
    const size_t i = offset(GeneGroup::Mf) + k;
    p.lower[i] = q > 0.0 ? std::ceil(mf[k].lower * q) / q : mf[k].lower;
    p.upper[i] = q > 0.0 ? std::floor(mf[k].upper * q) / q : mf[k].upper;
  }
  for (size_t k = 0; k < count(GeneGroup::Rules); ++k)
    p.lower[offset(GeneGroup::Rules) + k] = 0.0,
                                       p.upper[offset(GeneGroup::Rules) + k] = rules[k].sets - 1;
  for (size_t k = 0; k < count(GeneGroup::Weights); ++k)
    p.lower[offset(GeneGroup::Weights) + k] = 0.0, p.upper[offset(GeneGroup::Weights) + k] = 1.0;
  const std::vector<double> lower = p.lower, upper = p.upper;
  const bool breakpoints = tunes_breakpoints();
  const size_t b = offset(GeneGroup::Breakpoints);
  if (breakpoints) {
    std::fill_n(p.lower.begin() + long(b), 4, delta);
    std::fill_n(p.upper.begin() + long(b), 4, 1.0 - delta);
    std::vector<double> error_order(n, 0.0), rate_order(n, 0.0);
    error_order[b] = 1.0, error_order[b + 1] = -1.0;    // S1_error - S2_error <= -delta
    rate_order[b + 2] = 1.0, rate_order[b + 3] = -1.0;  // S1_rate - S2_rate <= -delta
    p.linear.push_back({error_order, -delta});
    p.linear.push_back({rate_order, -delta});
  }
  if (tunes(GeneGroup::Mf)) {
    const std::vector<ga::LinearConstraint> valid =
        mf_constraints(*system, mf, offset(GeneGroup::Mf), n);
    p.linear.insert(p.linear.end(), valid.begin(), valid.end());
    p.creation_centre = ga::on_grid(start(), bits);
  }
  // The box's point, shrunk towards the start when linear constraints order the `mf` genes.
  const ga::Problem held = p;
  p.from_unit_box = [=](const ga::Genes& u) {
    ga::Genes x(n);
    for (size_t k = 0; k < n; ++k)
      x[k] = std::clamp(lower[k] + (upper[k] - lower[k]) * u[k], lower[k], upper[k]);
    if (breakpoints)
      for (size_t w = b; w < b + 4; w += 2) pair_from_unit_box(delta, u, x, w);
    if (!held.creation_centre.empty()) x = ga::shrink_to_feasible(held, held.creation_centre, x, 0);
    return x;
  };
  p.to_unit_box = [=](const ga::Genes& x) {
    ga::Genes u(n);
    for (size_t k = 0; k < n; ++k)
      u[k] = upper[k] > lower[k] ? std::clamp((x[k] - lower[k]) / (upper[k] - lower[k]), 0.0, 1.0)
                                 : 0.0;
    if (breakpoints)
      for (size_t w = b; w < b + 4; w += 2) pair_to_unit_box(delta, x, u, w);
    return u;
  };
  return p;
}

}  // namespace rrr
