// SPDX-License-Identifier: BSD-3-Clause
// `fis export --format c`: any inference system (the paper's fuzzy PD or an imported one, 1
// to 3 inputs, one or more outputs) as C99 with its sets and rules as static tables and only
// the code its operators and defuzzifier need (c_export_code.hpp, c_export_centroid_code.hpp).
#include "rrr/io/c_export.hpp"

#include <array>
#include <filesystem>
#include <stdexcept>

#include "c_export_centroid_code.hpp"
#include "c_export_code.hpp"
#include "c_export_header.hpp"
#include "rrr/io/csv.hpp"
#include "rrr/io/results.hpp"

namespace rrr {

namespace {

using c_code::literal;
using c_code::replace_all;
using c_code::upper;

/// C99's keywords (ISO/IEC 9899:1999 6.4.1): not usable as a name.
constexpr std::array<const char*, 37> kC99Keywords = {
    "auto",     "break",  "case",   "char",     "const",     "continue", "default",  "do",
    "double",   "else",   "enum",   "extern",   "float",     "for",      "goto",     "if",
    "inline",   "int",    "long",   "register", "restrict",  "return",   "short",    "signed",
    "sizeof",   "static", "struct", "switch",   "typedef",   "union",    "unsigned", "void",
    "volatile", "while",  "_Bool",  "_Complex", "_Imaginary"};

bool uses(const std::string& code, const std::string& name) {
  return code.find(name) != std::string::npos;
}

/// "{a, b, c}" of a list.
template <typename T, typename F>
std::string braces(const std::vector<T>& v, F item) {
  std::string s = "{";
  for (size_t k = 0; k < v.size(); ++k) s += (k ? ", " : "") + item(v[k]);
  return s + "}";
}

/// The static tables of the variables `vars` (input or output): ranges, set counts, types and
/// parameters (padded to the largest count; the padding is never read).
std::string variable_tables(const std::string& kind, const std::vector<FuzzyVariable>& vars,
                            const char* n, const char* sets, const std::string& code) {
  auto num = [](double x) { return literal(x); };
  std::vector<double> lo, hi;
  std::vector<int> count;
  for (const FuzzyVariable& v : vars) lo.push_back(v.lo), hi.push_back(v.hi);
  for (const FuzzyVariable& v : vars) count.push_back(int(v.sets.size()));
  std::string s = "static const double " + kind + "_lo[" + n + "] = " + braces(lo, num) + ", " +
                  kind + "_hi[" + n + "] = " + braces(hi, num) + ";\n";
  if (uses(code, kind + "_sets["))
    s += "static const int " + kind + "_sets[" + n +
         "] = " + braces(count, [](int c) { return std::to_string(c); }) + ";\n";
  if (uses(code, kind + "_type["))
    s += "static const int " + kind + "_type[" + n + "][" + sets + "] = " +
         braces(vars,
                [](const FuzzyVariable& v) {
                  return braces(v.sets, [](const FuzzySet& f) { return upper(enum_name(f.type)); });
                }) +
         ";\n";
  s += "static const double " + kind + "_set[" + n + "][" + sets + "][4] = {\n";
  for (const FuzzyVariable& v : vars) {
    s += "  { /* " + v.name + " */\n";
    for (const FuzzySet& f : v.sets)
      s += "    {" + literal(f.p[0]) + ", " + literal(f.p[1]) + ", " + literal(f.p[2]) + ", " +
           literal(f.p[3]) + "}, /* " + f.name + " */\n";
    s += "  },\n";
  }
  return s + "};\n";
}

/// membership() with a case for each set type the system uses.
std::string membership_code(const InferenceSystem::Description& d) {
  std::array<bool, 13> used{};
  for (const auto* list : {&d.inputs, &d.outputs})
    for (const FuzzyVariable& v : *list)
      for (const FuzzySet& f : v.sets) used[size_t(f.type)] = true;
  std::string s = c_code::kMembershipHead;
  if (used[size_t(SetType::Tri)]) s += c_code::kCaseTri;
  if (used[size_t(SetType::Trap)]) s += c_code::kCaseTrap;
  for (size_t t = size_t(SetType::Gauss); t <= size_t(SetType::Pi); ++t)
    if (used[t]) s += c_code::kCaseOthers[t - size_t(SetType::Gauss)];
  return s + c_code::kMembershipTail;
}

/// Whether every set of v is a triangle inside its range (product-sum's closed form applies).
bool whole_triangles(const FuzzyVariable& v) {
  for (const FuzzySet& f : v.sets)
    if (f.type != SetType::Tri || f.p[0] < v.lo || f.p[2] > v.hi) return false;
  return true;
}

/// The exact centroid's dispatch (fuzzy::exact_centroid) and the functions it calls.
std::string exact_code(const InferenceSystem& fis, std::string& tables) {
  const InferenceSystem::Description& d = fis.description();
  const bool minmax = d.imp_method == ImpMethod::Min && d.agg_method == AggMethod::Max;
  const bool prodsum = d.imp_method == ImpMethod::Prod && d.agg_method == AggMethod::Sum;
  bool all_part = minmax, any_part = false, all_whole = prodsum;
  std::vector<int> part;
  for (int o = 0; o < fis.output_count(); ++o) {
    part.push_back(minmax && fis.output_partition(o));
    all_part &= bool(part.back());
    any_part |= bool(part.back());
    all_whole &= whole_triangles(d.outputs[size_t(o)]);
  }
  std::string fns, body;
  if (any_part) fns += c_code::kPartitionCentroid;
  if (all_part) {
    body = "  return partition_centroid(o, f);\n";
  } else {
    if (any_part) {
      tables += "static const int output_partition[NU] = " +
                braces(part, [](int p) { return std::to_string(p); }) + ";\n";
      body += "  if (output_partition[o]) return partition_centroid(o, f);\n";
    }
    if (prodsum) fns += c_code::kProductSumCentroid;
    if (all_whole) {
      body += "  return product_sum_centroid(o, f);\n";
    } else {
      if (prodsum) {
        fns += c_code::kWholeTriangles;
        body += "  if (whole_triangles(o, f)) return product_sum_centroid(o, f);\n";
      }
      std::string p = c_code::kPiecewiseCentroid;
      const bool clip = d.imp_method == ImpMethod::Min, envelope = d.agg_method == AggMethod::Max;
      replace_all(p, "@IMPLICATION@",
                  clip ? "  if (membership(type, p, xm) >= w) {\n    *slope = 0.0;\n"
                         "    *icpt = w;\n  }\n"
                       : "  *slope *= w;\n  *icpt *= w;\n");
      replace_all(p, "@CLIP_POINTS@", clip ? c_code::kClipPoints : "");
      replace_all(p, "@CROSSINGS@", envelope ? c_code::kCrossings : "");
      replace_all(p, "@AGGREGATE@",
                  envelope ? "their upper envelope, with the crossings, is linear between."
                           : "their sum is one line.");
      replace_all(p, "@COMBINE_A@", envelope ? "max2(ya, va)" : "ya + va");
      replace_all(p, "@COMBINE_B@", envelope ? "max2(yb, vb)" : "yb + vb");
      fns += p;
      body += "  return piecewise_centroid(o, f);\n";
    }
  }
  return fns +
         "\n/* The exact centroid of output o's piecewise-linear aggregate. */\n"
         "static double centroid(int o, const struct fired_sets *f) {\n" +
         body + "}\n";
}

/// The sampled defuzzifier (fuzzy::sampled_defuzzify) of the system's method and rule.
std::string sampled_code(const InferenceSystem::Description& d, Defuzzifier z) {
  std::string s = c_code::kSampled;
  replace_all(s, "@IMPLY@",
              d.imp_method == ImpMethod::Min ? "min2(f->strength[r], v)" : "f->strength[r] * v");
  replace_all(s, "@AGGREGATE@",
              d.agg_method == AggMethod::Max   ? "max2(mu, t)"
              : d.agg_method == AggMethod::Sum ? "mu + t"
                                               : "mu + t - mu * t");
  const bool midpoint = z.rule == CentroidRule::Midpoint;
  replace_all(
      s, "@Y_AT@",
      midpoint ? "lo + (s + 0.5) * ((hi - lo) / SAMPLES)" : "lo + (hi - lo) * s / (SAMPLES - 1)");
  const bool areas = d.defuzz == DefuzzMethod::Centroid || d.defuzz == DefuzzMethod::Bisector;
  replace_all(s, "@WEIGHT@",
              z.rule == CentroidRule::Trapezoid && areas
                  ? "(s == 0 || s == SAMPLES - 1 ? 0.5 : 1.0) * "
                  : "");
  replace_all(s, "@METHOD@", std::string("The ") + enum_name(d.defuzz));
  replace_all(s, "@RULE@", enum_name(z.rule));
  std::string body = d.defuzz == DefuzzMethod::Centroid   ? c_code::kCentroidBody
                     : d.defuzz == DefuzzMethod::Bisector ? c_code::kBisectorBody
                                                          : c_code::kMaximaBody;
  replace_all(body, "@PICK@",
              d.defuzz == DefuzzMethod::Som   ? "small"
              : d.defuzz == DefuzzMethod::Lom ? "large"
                                              : "sum / count");
  replace_all(s, "@DEFUZZ_BODY@", body);
  return s;
}

using namespace c_code;

}  // namespace

bool is_c_identifier(const std::string& s) {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  for (const char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_') ||
        static_cast<unsigned char>(c) > 127)
      return false;
  for (const char* k : kC99Keywords)
    if (s == k) return false;
  return true;
}

CController c_controller(const InferenceSystem& fis, const FuzzyScaling& scaling,
                         double torque_limit, const std::string& name) {
  return c_controller(fis, {scaling, torque_limit, FisInputs::defaults(fis.input_count())}, name);
}

CController c_controller(const InferenceSystem& fis, const CExportLaw& law,
                         const std::string& name) {
  if (!is_c_identifier(name)) throw std::invalid_argument("'" + name + "' is not a C identifier");
  if (law.inputs.count != fis.input_count())
    throw std::invalid_argument("the law's inputs are not the FIS's");
  const FuzzyScaling& scaling = law.scaling;
  const double torque_limit = law.torque_limit;
  const InferenceSystem::Description& d = fis.description();
  const Defuzzifier z = fis.defuzzifier();
  const bool sugeno = d.kind == SystemKind::Sugeno, exact = z.rule == CentroidRule::Exact;
  const int ni = fis.input_count(), nu = fis.output_count();
  size_t ns = 0, nso = 0;
  for (const FuzzyVariable& v : d.inputs) ns = std::max(ns, v.sets.size());
  for (const FuzzyVariable& v : d.outputs) nso = std::max(nso, v.sets.size());

  // The code first: the tables and helpers it names follow from it.
  std::string tables, code = membership_code(d);
  bool any_or = false, any_hedge = false;
  for (const FuzzyRule& r : d.rules) {
    any_or |= r.is_or;
    for (const HedgeChain& h : r.hedges) any_hedge |= !h.empty();
  }
  const bool prod_and = d.and_method == AndMethod::Prod;
  const std::string and_op = prod_and ? "s * m[k]" : "min2(s, m[k])";
  const std::string or_op = d.or_method == OrMethod::Max ? "max2(s, m[k])" : "s + m[k] - s * m[k]";
  std::string fire = any_hedge ? std::string(kHedge) + kFire : std::string(kFire);
  replace_all(fire, "@TERM@", any_hedge ? "hedged(r, w, mu[w][a - 1])" : "mu[w][a - 1]");
  replace_all(fire, "@HEDGED@", any_hedge ? ", the hedges" : "");
  replace_all(fire, "@CONNECT@", any_or ? "rule_or[r] ? " + or_op + " : " + and_op : and_op);
  code += fire;
  if (sugeno) {
    std::string s = kSugeno;
    const bool wtsum = d.defuzz == DefuzzMethod::Wtsum;
    replace_all(s, "@WHAT@", wtsum ? "sum" : "average");
    replace_all(s, "@RESULT@", wtsum ? "num" : "num / den");
    code += s;
  } else {
    const bool sum_merge = d.imp_method == ImpMethod::Prod && d.agg_method == AggMethod::Sum;
    const bool max_merge = d.agg_method == AggMethod::Max;
    std::string m = kMamdani, merge = kMerge, fired_sets = kFiredSets;
    replace_all(merge, "@MERGE@",
                sum_merge ? "f.strength[j] + strength[i]" : "max2(f.strength[j], strength[i])");
    replace_all(m, "@COLLECT@", sum_merge || max_merge ? merge : kAppend);
    replace_all(fired_sets, "@MERGED@", sum_merge || max_merge ? "each set once" : "one per rule");
    replace_all(m, "@DEFUZZIFY@", exact ? "centroid" : "defuzzify");
    code += fired_sets + (exact ? exact_code(fis, tables) : sampled_code(d, z)) + m;
  }
  // NAME_tau: a direct-action controller reading (e, de); its inputs then are e_hat, de_hat.
  const bool hats = ni == 2 && law.inputs.signal[0] == FisSignal::Error &&
                    law.inputs.signal[1] == FisSignal::Rate;
  const bool tau = hats && !law.schedule && law.ki == 0.0 && law.c0 == 0.0;
  std::string params, clamped;
  for (int w = 0; w < ni; ++w) {
    const std::string x = "x" + std::to_string(w + 1), k = std::to_string(w);
    params += (w ? ", double " : "double ") + x;
    clamped += (w ? ", clamp(" : "clamp(") + x + ", input_lo[" + k + "], input_hi[" + k + "])";
  }
  if (hats) params = "double e_hat, double de_hat";
  if (hats)
    clamped = "clamp(e_hat, input_lo[0], input_hi[0]), clamp(de_hat, input_lo[1], input_hi[1])";
  if (nu == 1) code += kEntryOne;
  if (nu > 1) code += kEntryAll;
  if (tau) code += kEntryTau;

  const bool limited = torque_limit > 0.0;
  std::string src = "/* " + name +
                    ".c: generated by rrr-sim " RRR_VERSION
                    " (`rrr-sim fis export --format c`); see " +
                    name + ".h. */\n" + kNoContraction;
  // The helpers the code calls, each once, before it.
  std::string helpers = "\n/* As C++'s std::min, std::max and std::clamp (libstdc++). */\n";
  if (uses(code, "min2(")) helpers += kMin2;
  if (uses(code, "max2(")) helpers += kMax2;
  helpers += kClamp;
  if (uses(code, "sigmoid(")) helpers += kSigmoid;
  if (uses(code, "gauss(")) helpers += kGauss;
  if (uses(code, "s_shape(")) helpers += kShapes;
  code = helpers + code;
  const bool libm =
      uses(code, "exp(") || uses(code, "pow(") || uses(code, "fabs(") || uses(code, "sqrt(");
  if (libm) src += "#include <math.h>\n\n";
  src += "#include \"" + name + ".h\"\n\n";
  src += "enum { NI = " + std::to_string(ni) + ", NU = " + std::to_string(nu) +
         ", NS = " + std::to_string(ns) + ", NSO = " + std::to_string(nso) +
         ", NR = " + std::to_string(d.rules.size());
  if (!sugeno && !exact) src += ", SAMPLES = " + std::to_string(z.samples);
  src += " };\n/* Set types (MATLAB's names). */\nenum { ";
  for (size_t k = 0; k < EnumNames<SetType>::table.size(); ++k)
    src += (k ? ", " : "") + upper(EnumNames<SetType>::table[k].second);
  src += " };\n\n/* The system '" + d.name + "' (model.md 6b): ranges and sets {parameters in " +
         "MATLAB's order}. */\n";
  src += variable_tables("input", d.inputs, "NI", "NS", code);
  src += variable_tables("output", d.outputs, "NU", "NSO", code);
  src += tables;
  src +=
      "/* Rules: antecedent set of each input (1-based; 0 don't care, -k NOT k), consequent of "
      "each output (0-based; -1 none), weight";
  src += any_or ? ", OR. */\n" : ". */\n";
  auto ints = [](int v) { return std::to_string(v); };
  std::vector<std::string> ante, cons, weight, is_or, hedges;
  for (const FuzzyRule& r : d.rules) {
    ante.push_back(braces(std::vector<int>(r.antecedent.begin(), r.antecedent.begin() + ni), ints));
    std::vector<std::vector<int>> chains(size_t(ni), std::vector<int>(HedgeChain::kMax + 1));
    for (int w = 0; w < ni; ++w) {
      const HedgeChain& h = r.hedges[size_t(w)];
      chains[size_t(w)][0] = h.count;
      for (int k = 0; k < h.count; ++k) chains[size_t(w)][size_t(k + 1)] = int(h.hedges[size_t(k)]);
    }
    hedges.push_back(braces(chains, [&](const std::vector<int>& c) { return braces(c, ints); }));
    cons.push_back(braces(r.consequent, ints));
    weight.push_back(literal(r.weight));
    is_or.push_back(r.is_or ? "1" : "0");
  }
  auto same = [](const std::string& v) { return v; };
  src += "static const int rule_antecedent[NR][NI] = " + braces(ante, same) + ";\n";
  src += "static const int rule_consequent[NR][NU] = " + braces(cons, same) + ";\n";
  src += "static const double rule_weight[NR] = " + braces(weight, same) + ";\n";
  if (any_or) src += "static const int rule_or[NR] = " + braces(is_or, same) + ";\n";
  if (any_hedge)
    src += "static const int rule_hedges[NR][NI][" + std::to_string(HedgeChain::kMax + 1) +
           "] = " + braces(hedges, same) + ";\n";
  if (tau) {
    src += "/* Scaling: x1 = S_e e, x2 = S_ce de, tau = S_u u. */\n";
    src += "static const double s_e = " + literal(scaling.se) + ", s_ce = " + literal(scaling.sce) +
           ", s_u = " + literal(scaling.su) + ";\n";
    if (limited)
      src += "static const double torque_limit = " + literal(torque_limit) + "; /* N m */\n";
  }
  src += code;
  replace_all(src, "@LIMIT@", limited ? "clamp(tau, -torque_limit, torque_limit)" : "tau");
  replace_all(src, "@NAME@", name);
  replace_all(src, "@CLAMPED@", clamped);
  replace_all(src, "@PARAMS@", params);

  return {c_code::header_text(fis, law, name, params, tau, libm), src};
}

std::string checked_c_export_header(const std::string& c_path) {
  const std::filesystem::path p(c_path);
  if (p.extension() != ".c")
    throw OutputError("-o " + c_path + ": the C export needs a file name DIR/NAME.c");
  const std::string name = p.stem().string();
  if (!is_c_identifier(name))
    throw OutputError("-o " + c_path + ": NAME '" + name +
                      "' must be a C identifier (letters, digits, _; not a keyword)");
  // The same rule as every single-file output (write_output_file): a symbolic link's target is
  // written and the link stays; both files are checked before either is written. NAME.h is
  // named by NAME.c, not by the user: neither replaces a file rrr-sim did not generate.
  const std::string h_path = std::filesystem::path(p).replace_extension(".h").string();
  for (const std::string& path : {h_path, c_path}) {
    check_output_path(path);
    check_replaces_own_file(path, "generated by rrr-sim");
  }
  return h_path;
}

void write_c_controller(const std::string& c_path, const InferenceSystem& fis,
                        const CExportLaw& law) {
  const std::string h_path = checked_c_export_header(c_path);
  const std::string name = std::filesystem::path(c_path).stem().string();
  const CController c = c_controller(fis, law, name);
  write_output_file(h_path, c.header);
  write_output_file(c_path, c.source);
}

}  // namespace rrr
