// SPDX-License-Identifier: BSD-3-Clause
// The genes of a controller with one FIS per actuator (model.md 5c, "Round-4 decisions": genes
// are per file): each actuator's layout, laid out one after another, actuator 1's first (with
// the controller's own gains, which are one for all three actuators).
#include <stdexcept>

#include "rrr/tuning/grid.hpp"
#include "rrr/tuning/tuned_genes.hpp"

namespace rrr {
namespace {

/// The genes of each actuator in x: [begin, end) of actuator i.
std::vector<size_t> starts(const GeneLayout& l) {
  std::vector<size_t> s{0};
  for (const GeneLayout& a : l.actuators) s.push_back(s.back() + a.dimension());
  return s;
}

ga::Genes part(const ga::Genes& x, const std::vector<size_t>& s, size_t i) {
  return ga::Genes(x.begin() + long(s[i]), x.begin() + long(s[i + 1]));
}

}  // namespace

size_t actuator_count(const GeneLayout& l, GeneGroup g) {
  size_t n = 0;
  for (const GeneLayout& a : l.actuators) n += a.count(g);
  return n;
}

std::vector<std::string> actuator_names(const GeneLayout& l) {
  std::vector<std::string> n;
  for (size_t i = 0; i < l.actuators.size(); ++i) {
    const GeneLayout& a = l.actuators[i];
    const std::vector<std::string> own = a.names();
    const size_t gains = a.offset(GeneGroup::Gains), end = gains + a.count(GeneGroup::Gains);
    for (size_t k = 0; k < own.size(); ++k)
      n.push_back(k >= gains && k < end ? own[k] : "a" + std::to_string(i + 1) + "_" + own[k]);
  }
  return n;
}

Candidate actuator_decode(const GeneLayout& l, const ga::Genes& x) {
  const std::vector<size_t> s = starts(l);
  if (x.size() != s.back())
    throw std::logic_error("actuator_decode: " + std::to_string(x.size()) + " genes, not " +
                           std::to_string(s.back()));
  std::vector<Candidate> each;
  for (size_t i = 0; i < l.actuators.size(); ++i)
    each.push_back(l.actuators[i].decode(part(x, s, i)));
  Candidate c = each.front();
  c.actuators = std::move(each);
  return c;
}

ga::Genes actuator_start(const GeneLayout& l) {
  ga::Genes x;
  for (const GeneLayout& a : l.actuators) {
    const ga::Genes own = a.start();
    x.insert(x.end(), own.begin(), own.end());
  }
  return x;
}

ga::Problem actuator_search_space(const GeneLayout& l, int bits) {
  const std::vector<size_t> s = starts(l);
  const size_t n = s.back();
  std::vector<ga::Problem> each;
  for (const GeneLayout& a : l.actuators) each.push_back(a.search_space(bits));
  ga::Problem p;
  bool centred = false;
  for (const ga::Problem& q : each) centred = centred || !q.creation_centre.empty();
  for (size_t i = 0; i < each.size(); ++i) {
    const ga::Problem& q = each[i];
    p.lower.insert(p.lower.end(), q.lower.begin(), q.lower.end());
    p.upper.insert(p.upper.end(), q.upper.begin(), q.upper.end());
    // Each actuator's constraints on its own genes.
    for (const ga::LinearConstraint& c : q.linear) {
      ga::LinearConstraint shifted{std::vector<double>(n, 0.0), c.b};
      std::copy(c.a.begin(), c.a.end(), shifted.a.begin() + long(s[i]));
      p.linear.push_back(shifted);
    }
    // Where the draws shrink to: each actuator's centre, or its start (feasible: g = 0).
    if (centred) {
      const ga::Genes own =
          q.creation_centre.empty() ? ga::on_grid(l.actuators[i].start(), bits) : q.creation_centre;
      p.creation_centre.insert(p.creation_centre.end(), own.begin(), own.end());
    }
  }
  // The unit box of each actuator mapped by its own map.
  auto join = [each, s](bool from) {
    return [each, s, from](const ga::Genes& u) {
      ga::Genes x;
      for (size_t i = 0; i < each.size(); ++i) {
        const ga::Genes own =
            from ? each[i].from_unit_box(part(u, s, i)) : each[i].to_unit_box(part(u, s, i));
        x.insert(x.end(), own.begin(), own.end());
      }
      return x;
    };
  };
  p.from_unit_box = join(true);
  p.to_unit_box = join(false);
  return p;
}

}  // namespace rrr
