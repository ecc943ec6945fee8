// SPDX-License-Identifier: BSD-3-Clause
// The C text `fis export --format c` assembles (c_export.cpp): the inference system's
// membership functions, rules, centroids and entry points, each with @KEY@ placeholders that
// c_controller fills in. The C repeats src/control/inference_system.cpp and its
// defuzzifiers (membership.cpp, exact_centroid.cpp, sampled_defuzzifier.cpp) step for step,
// the same operations in the same order, so that without value-changing optimisations it
// gives the same doubles as rrr-sim. min, max and clamp are written as libstdc++ defines
// std::min, std::max and std::clamp, which fixes what they return for equal arguments.
#pragma once

namespace rrr::c_code {

// The helpers, each emitted only when the code above uses it (c_export.cpp looks for the name).
inline constexpr const char* kMin2 =
    "static double min2(double a, double b) { return b < a ? b : a; }\n";
inline constexpr const char* kMax2 =
    "static double max2(double a, double b) { return a < b ? b : a; }\n";
inline constexpr const char* kClamp = R"(static double clamp(double v, double lo, double hi) {
  const double x = v < lo ? lo : v;
  return hi < x ? hi : x;
}
)";
inline constexpr const char* kSigmoid =
    "static double sigmoid(double a, double c, double x) { return 1.0 / (1.0 + exp(-a * (x - "
    "c))); }\n";
inline constexpr const char* kGauss = R"(static double gauss(double sigma, double c, double x) {
  const double d = x - c;
  return exp(-(d * d) / (2.0 * sigma * sigma));
}
)";
inline constexpr const char* kShapes = R"(static double s_shape(double a, double b, double x) {
  double r, q;
  if (x <= a) return 0.0;
  if (x >= b) return 1.0;
  r = (x - a) / (b - a);
  q = (x - b) / (b - a);
  return x <= 0.5 * (a + b) ? 2.0 * r * r : 1.0 - 2.0 * q * q;
}
static double z_shape(double a, double b, double x) {
  double r, q;
  if (x <= a) return 1.0;
  if (x >= b) return 0.0;
  r = (x - a) / (b - a);
  q = (x - b) / (b - a);
  return x <= 0.5 * (a + b) ? 1.0 - 2.0 * r * r : 2.0 * q * q;
}
)";

// One case of membership() per set type; c_export.cpp emits those the system uses.
inline constexpr const char* kCaseTri = R"(    case TRIMF:
      if (x < p[1]) return x <= p[0] ? 0.0 : (x - p[0]) / (p[1] - p[0]);
      if (x > p[1]) return x >= p[2] ? 0.0 : (p[2] - x) / (p[2] - p[1]);
      return 1.0;
)";
inline constexpr const char* kCaseTrap = R"(    case TRAPMF: {
      const double up = x < p[1] ? (x <= p[0] ? 0.0 : (x - p[0]) / (p[1] - p[0])) : 1.0;
      const double down = x > p[2] ? (x >= p[3] ? 0.0 : (p[3] - x) / (p[3] - p[2])) : 1.0;
      return min2(up, down);
    }
)";
inline constexpr const char* kCaseOthers[] = {
    "    case GAUSSMF: return gauss(p[0], p[1], x);\n",
    "    case GAUSS2MF:\n      return (x <= p[1] ? gauss(p[0], p[1], x) : 1.0) * (x >= p[3] ? "
    "gauss(p[2], p[3], x) : 1.0);\n",
    "    case GBELLMF: return 1.0 / (1.0 + pow(fabs((x - p[2]) / p[0]), 2.0 * p[1]));\n",
    "    case SIGMF: return sigmoid(p[0], p[1], x);\n",
    "    case DSIGMF: return fabs(sigmoid(p[0], p[1], x) - sigmoid(p[2], p[3], x));\n",
    "    case PSIGMF: return sigmoid(p[0], p[1], x) * sigmoid(p[2], p[3], x);\n",
    "    case SMF: return s_shape(p[0], p[1], x);\n",
    "    case ZMF: return z_shape(p[0], p[1], x);\n",
    "    case PIMF: return s_shape(p[0], p[1], x) * z_shape(p[2], p[3], x);\n"};

inline constexpr const char* kMembershipHead = R"(
/* A membership function of MATLAB's toolbox, parameters p in MATLAB's order. */
static double membership(int type, const double p[4], double x) {
  switch (type) {
)";
inline constexpr const char* kMembershipTail = R"(    default: return 0.0;
  }
}
)";

// fuzzylite's hedges (src/control/hedge.cpp), emitted when a rule has them.
inline constexpr const char* kHedge = R"(
/* fuzzylite's hedges (model.md 5c): any 1, not 1 - mu, seldom, somewhat sqrt(mu), very mu^2,
   extremely; a proposition's chain applied from the term outwards. */
enum { HEDGE_ANY, HEDGE_NOT, HEDGE_SELDOM, HEDGE_SOMEWHAT, HEDGE_VERY, HEDGE_EXTREMELY };
static double hedge(int h, double mu) {
  switch (h) {
    case HEDGE_ANY: return 1.0;
    case HEDGE_NOT: return 1.0 - mu;
    case HEDGE_SELDOM: return mu <= 0.5 ? sqrt(0.5 * mu) : 1.0 - sqrt(0.5 * (1.0 - mu));
    case HEDGE_SOMEWHAT: return sqrt(mu);
    case HEDGE_VERY: return mu * mu;
    default: return mu <= 0.5 ? 2.0 * mu * mu : 1.0 - 2.0 * (1.0 - mu) * (1.0 - mu);
  }
}

/* Rule r's antecedent w from its term's membership mu (rule_hedges[r][w]: the chain's length,
   then its hedges as written). */
static double hedged(int r, int w, double mu) {
  int k;
  for (k = rule_hedges[r][w][0]; k >= 1; --k) mu = hedge(rule_hedges[r][w][k], mu);
  return mu;
}
)";

// The rules: their strengths from the inputs' memberships, in the rules' order.
inline constexpr const char* kFire = R"(
/* The rules that fire, in order: their indices and strengths (the antecedents' memberships,
   1 - mu for NOT@HEDGED@, combined left to right by AND or OR, times the weight). */
static int fire(const double x[NI], int fired[NR], double strength[NR]) {
  double mu[NI][NS];
  int w, k, r, count = 0;
  for (w = 0; w < NI; ++w)
    for (k = 0; k < input_sets[w]; ++k)
      mu[w][k] = membership(input_type[w][k], input_set[w][k], x[w]);
  for (r = 0; r < NR; ++r) {
    double m[NI] = {0.0}, s;
    int terms = 0;
    for (w = 0; w < NI; ++w) {
      const int a = rule_antecedent[r][w];
      if (a > 0) m[terms++] = @TERM@;
      if (a < 0) m[terms++] = 1.0 - mu[w][-a - 1];
    }
    s = m[0];
    for (k = 1; k < terms; ++k) s = @CONNECT@;
    s *= rule_weight[r];
    if (!(s > 0.0)) continue;
    fired[count] = r;
    strength[count++] = s;
  }
  return count;
}
)";

inline constexpr const char* kSugeno = R"(
/* A Sugeno output's value: its constant, or sum_j p_j x_j + r. */
static double sugeno_value(int type, const double p[4], const double x[NI]) {
  double z;
  int j;
  if (type == CONSTANT) return p[0];
  z = p[0] * x[0];
  for (j = 1; j < NI; ++j) z += p[j] * x[j];
  return z + p[NI];
}

/* Output o: MATLAB's weighted @WHAT@ over the rules that fire. */
static double output_value(int o, const double x[NI], const int fired[], const double strength[],
                           int count) {
  double num = 0.0, den = 0.0;
  int i;
  for (i = 0; i < count; ++i) {
    const int k = rule_consequent[fired[i]][o];
    if (k < 0) continue;
    num += strength[i] * sugeno_value(output_type[o][k], output_set[o][k], x);
    den += strength[i];
  }
  if (!(den > 0.0)) return 0.5 * (output_lo[o] + output_hi[o]);
  return @RESULT@;
}
)";

inline constexpr const char* kFiredSets = R"(
/* The output sets that fire and their strengths (@MERGED@). */
struct fired_sets {
  int count;
  int set[NR];
  double strength[NR];
};
)";
inline constexpr const char* kMamdani = R"(
/* Output o: the fired rules' consequents aggregated and defuzzified. */
static double output_value(int o, const double x[NI], const int fired[], const double strength[],
                           int count) {
  struct fired_sets f;
  int i;
  (void)x;
  f.count = 0;
  for (i = 0; i < count; ++i) {
    const int k = rule_consequent[fired[i]][o];
    if (k < 0) continue;
@COLLECT@  }
  if (f.count == 0) return 0.5 * (output_lo[o] + output_hi[o]); /* no rule fires */
  return @DEFUZZIFY@(o, &f);
}
)";
inline constexpr const char* kMerge = R"(    {
      int j = 0;
      while (j < f.count && f.set[j] != k) ++j;
      if (j == f.count) {
        f.set[f.count] = k;
        f.strength[f.count++] = 0.0;
      }
      f.strength[j] = @MERGE@;
    }
)";
inline constexpr const char* kAppend = R"(    f.set[f.count] = k;
    f.strength[f.count++] = strength[i];
)";

inline constexpr const char* kEntryOne = R"(
double @NAME@_u_hat(@PARAMS@) {
  const double x[NI] = {@CLAMPED@};
  int fired[NR];
  double strength[NR];
  const int count = fire(x, fired, strength);
  return output_value(0, x, fired, strength, count);
}
)";
inline constexpr const char* kEntryAll = R"(
void @NAME@_outputs(const double in[NI], double u[NU]) {
  double x[NI];
  int fired[NR], w, o, count;
  double strength[NR];
  for (w = 0; w < NI; ++w) x[w] = clamp(in[w], input_lo[w], input_hi[w]);
  count = fire(x, fired, strength);
  for (o = 0; o < NU; ++o) u[o] = output_value(o, x, fired, strength, count);
}
)";
inline constexpr const char* kEntryTau = R"(
double @NAME@_tau(double e, double de) {
  const double x[NI] = {clamp(s_e * e, input_lo[0], input_hi[0]),
                        clamp(s_ce * de, input_lo[1], input_hi[1])};
  int fired[NR];
  double strength[NR];
  const int count = fire(x, fired, strength);
  const double tau = s_u * output_value(0, x, fired, strength, count);
  return @LIMIT@;
}
)";

// A fused multiply-add rounds once where rrr-sim rounds twice: C99's pragma forbids the
// contraction. GCC in ISO mode (-std=c99) does not contract and warns on the pragma, so only
// clang, which contracts by default (-ffp-contract=on), is given it.
inline constexpr const char* kNoContraction =
    "#if defined(__clang__)\n#pragma STDC FP_CONTRACT OFF /* the same doubles as rrr-sim */\n"
    "#endif\n";

}  // namespace rrr::c_code
