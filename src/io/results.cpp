// SPDX-License-Identifier: BSD-3-Clause
#include "rrr/io/results.hpp"

#include <algorithm>
#include <filesystem>

#include "rrr/io/csv.hpp"

namespace rrr {
namespace fs = std::filesystem;

namespace {

/// Most numbers in a row of either table: trajectory.csv with sensing has 28. A longer row
/// would be handed to the sink in pieces.
constexpr size_t kRowNumbers = 32;

/// Appends comma-separated numbers, each as write_number (csv.hpp) writes it, and the row's
/// end. The row is collected in a stack buffer and handed to the sink in one call: a sink
/// call per number cost more than formatting into the buffer.
class Row {
 public:
  explicit Row(TextSink& out) : out_(out) {}
  Row(const Row&) = delete;
  Row& operator=(const Row&) = delete;
  ~Row() {
    *end_++ = '\n';
    out_.append(buf_, size_t(end_ - buf_));
  }
  void operator()(double v) {
    if (size_t(buf_ + sizeof buf_ - end_) < kNumberChars + 2) {  // ',' number '\n'
      out_.append(buf_, size_t(end_ - buf_));
      end_ = buf_;
    }
    if (!first_) *end_++ = ',';
    end_ = write_number(end_, v);
    first_ = false;
  }
  void vec(const Vec3& v) {
    for (int i = 0; i < 3; ++i) (*this)(v(i));
  }
  /// An empty cell: a value the row's controller does not have.
  void empty() {
    if (!first_) *end_++ = ',';
    first_ = false;
  }

 private:
  TextSink& out_;
  char buf_[kRowNumbers * (kNumberChars + 1) + 1];
  char* end_ = buf_;
  bool first_ = true;
};

/// With sensing, both tables end with what the controller saw.
const char* sensed_header(const SimulationResult& r) {
  return r.sensed ? ",q_m1,q_m2,q_m3,dq_m1,dq_m2,dq_m3" : "";
}
void sensed_columns(const SimulationResult& r, const Sample& x, Row& row) {
  if (!r.sensed) return;
  row.vec(x.q_m);
  row.vec(x.dq_m);
}

/// A string of a sink's text (the tests read the tables back).
std::string to_string(const TextWriter& write) {
  std::string s;
  StringSink sink(s);
  write(sink);
  return s;
}

}  // namespace

void write_trajectory_csv(TextSink& out, const SimulationResult& r) {
  out.append(
      "t,x_d,y_d,phi_d,x,y,phi,e_xy,q1_d,q2_d,q3_d,q1,q2,q3,dq1,dq2,dq3,tau1,tau2,tau3,"
      "kinetic_energy,potential_energy");
  out.append(sensed_header(r));
  // A controller with an integral: its state z (model.md 5c) last.
  if (r.integral)
    for (const char* k : {"1", "2", "3"}) out.append(std::string(",") + r.integral_symbol + k);
  out.append("\n");
  for (const Sample& x : r.samples) {
    Row row(out);
    row(x.t);
    row.vec(x.p_d);
    row.vec(x.p);
    row((x.p_d.head<2>() - x.p.head<2>()).norm());
    row.vec(x.q_d);
    row.vec(x.q);
    row.vec(x.dq);
    row.vec(x.control.tau);
    row(x.kinetic_energy);
    row(x.potential_energy);
    sensed_columns(r, x, row);
    if (r.integral) row.vec(x.control.z);
  }
}

void write_torques_csv(TextSink& out, const SimulationResult& r, const FuzzyColumns& fuzzy) {
  // Each group of three columns: its header and its value at actuator i of a sample, or no
  // value (an empty cell) for a signal the FIS does not read.
  struct Group {
    const char* name;
    bool shown, has_value;
    double FuzzyTrace::*value;
  };
  const Group groups[] = {
      {"e_hat", fuzzy.any && (fuzzy.error || !fuzzy.gains), fuzzy.error, &FuzzyTrace::e_hat},
      {"de_hat", fuzzy.any && (fuzzy.rate || !fuzzy.gains), fuzzy.rate, &FuzzyTrace::de_hat},
      {"u_hat", fuzzy.any && fuzzy.output, true, &FuzzyTrace::u_hat},
      {"z_hat", fuzzy.any && fuzzy.integral, true, &FuzzyTrace::z_hat},
      {"kp_eff", fuzzy.gains, true, &FuzzyTrace::kp_eff},
      {"ki_eff", fuzzy.gains, true, &FuzzyTrace::ki_eff},
      {"kd_eff", fuzzy.gains, true, &FuzzyTrace::kd_eff}};
  out.append("t,tau1,tau2,tau3,e1,e2,e3,de1,de2,de3");
  for (const Group& g : groups)
    if (g.shown)
      for (const char* k : {"1", "2", "3"}) out.append(std::string(",") + g.name + k);
  out.append(sensed_header(r));
  out.append("\n");
  for (const Sample& x : r.samples) {
    Row row(out);
    row(x.t);
    row.vec(x.control.tau);
    row.vec(x.control.e);
    row.vec(x.control.de);
    for (const Group& g : groups)
      if (g.shown)
        for (const FuzzyTrace& f : x.control.fuzzy) g.has_value ? row(f.*g.value) : row.empty();
    sensed_columns(r, x, row);
  }
}

FuzzyColumns fuzzy_columns(const Config& resolved, const std::string& run_name) {
  FuzzyColumns columns;  // the controller of "name" or "name@scenario"
  for (const auto& k : resolved.controllers) {
    if (k.name != run_name.substr(0, run_name.find('@'))) continue;
    switch (k.type) {
      case ControllerType::FuzzyPd:  // its inputs by default: the paper's nine columns
      case ControllerType::Fis: {
        const FisInputs in = fis_inputs(k);
        columns = {true,
                   in.reads(FisSignal::Error),
                   in.reads(FisSignal::Rate),
                   in.reads(FisSignal::Integral),
                   true,
                   false};
        break;
      }
      case ControllerType::FisPid:
        columns = {true, true, true, false, false, true};
        break;
      default:
        break;
    }
  }
  return columns;
}

std::string trajectory_csv(const SimulationResult& r) {
  return to_string([&](TextSink& out) { write_trajectory_csv(out, r); });
}

std::string torques_csv(const SimulationResult& r, const FuzzyColumns& fuzzy) {
  return to_string([&](TextSink& out) { write_torques_csv(out, r, fuzzy); });
}

std::string summary_csv(const std::vector<ControllerRun>& runs) {
  std::string s =
      "controller,max_e_xy,rms_e_xy,max_abs_e_q1,max_abs_e_q2,max_abs_e_q3,max_abs_tau1,"
      "max_abs_tau2,max_abs_tau3,max_abs_tau,rhs_evals,wall_s,status,steps,rejected_steps,"
      "iae_xy,ise_xy,itae_xy,torque_variation\n";
  for (const ControllerRun& c : runs) {
    const RunMetrics& m = c.result.metrics;
    s += csv_field(c.name);
    for (double v : {m.max_e_xy, m.rms_e_xy, m.max_abs_e_q(0), m.max_abs_e_q(1), m.max_abs_e_q(2),
                     m.max_abs_tau(0), m.max_abs_tau(1), m.max_abs_tau(2), m.max_abs_tau_all})
      s += "," + format_number(v);
    s += "," + std::to_string(c.result.rhs_evals) + "," + format_number(c.result.wall_s) + "," +
         csv_field(c.result.status) + "," + std::to_string(c.result.steps) + "," +
         std::to_string(c.result.rejected_steps);
    for (double v : {m.iae_xy, m.ise_xy, m.itae_xy, m.torque_variation})
      s += "," + format_number(v);
    s += "\n";
  }
  return s;
}

void write_run_files(const std::string& dir, const Config& resolved,
                     const std::vector<ControllerRun>& runs) {
  // Every file is written under a temporary name first and all are renamed at the end, so
  // that an existing result folder changes from old to new files within a few renames.
  std::vector<std::pair<std::string, std::string>> staged;  // temporary, final
  // content: a string, or a TextWriter streaming the file.
  auto stage = [&](const std::string& path, const auto& content) {
    try {
      staged.emplace_back(write_temporary(path, content), path);
    } catch (...) {  // a full disk: leave no temporary files behind
      for (const auto& done : staged) discard_temporary(done.first);
      throw;
    }
  };
  // Every file and folder in the folder's manifest first, in one rewrite (output_folder.hpp).
  std::vector<std::string> files{dir + "/config.yaml", dir + "/summary.json", dir + "/summary.csv"},
      subfolders;
  for (const ControllerRun& c : runs) {
    subfolders.push_back(dir + "/" + c.name);
    files.push_back(subfolders.back() + "/trajectory.csv");
    files.push_back(subfolders.back() + "/torques.csv");
  }
  declare_outputs(files, subfolders);
  for (const ControllerRun& c : runs) {
    const std::string sub = dir + "/" + c.name;
    try {
      make_output_folder(sub);  // in the manifest first (output_folder.hpp)
    } catch (...) {             // remove the temporaries staged for the controllers before this one
      for (const auto& [tmp, final_path] : staged) discard_temporary(tmp);
      throw;
    }
    const FuzzyColumns fuzzy = fuzzy_columns(resolved, c.name);
    // The two large tables stream into their temporaries; the small files are strings.
    stage(sub + "/trajectory.csv", [&](TextSink& out) { write_trajectory_csv(out, c.result); });
    stage(sub + "/torques.csv", [&](TextSink& out) { write_torques_csv(out, c.result, fuzzy); });
  }
  const std::string yaml = resolved_config_yaml(resolved);
  stage(dir + "/config.yaml", yaml);
  stage(dir + "/summary.json", summary_json(runs, yaml));
  stage(dir + "/summary.csv", summary_csv(runs));
  for (size_t k = 0; k < staged.size(); ++k) {
    try {
      rename_into_place(staged[k].first, staged[k].second);
    } catch (...) {  // remove the temporaries not yet renamed
      for (size_t j = k + 1; j < staged.size(); ++j) discard_temporary(staged[j].first);
      throw;
    }
  }
  // Every folder a file was renamed into: the controllers' and the run's own.
  std::vector<std::string> folders;
  for (const auto& [tmp, final_path] : staged) {
    const std::string folder = fs::path(final_path).parent_path().string();
    if (std::find(folders.begin(), folders.end(), folder) == folders.end()) {
      folders.push_back(folder);
      sync_folder(final_path);
    }
  }
}

}  // namespace rrr
