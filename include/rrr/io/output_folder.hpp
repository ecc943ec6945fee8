// SPDX-License-Identifier: BSD-3-Clause
// The output folder of run, tune and tune --pareto, and the rule that keeps a user's files
// safe in it (docs/files.md, "The output folder's manifest"). Every folder rrr-sim writes
// carries DIR/.rrr-sim, a manifest naming the command that wrote it and every file and folder
// it wrote there (at any depth). rrr-sim writes into DIR only when DIR is missing or empty,
// or holds a manifest of the same command and nothing the manifest does not list; anything
// else is refused before anything is touched. While a command writes DIR it holds a lock on
// DIR (flock of the folder itself, so that a refused folder gets no lock file); a second
// command on DIR is refused, naming the process that holds it.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace rrr {

/// The manifest's file name inside an output folder.
inline constexpr const char* kManifestName = ".rrr-sim";

/// An output folder accepted by the rule and locked for writing. While it lives, every file
/// and folder written under it (write_temporary, make_output_folder) is added to its manifest
/// before it is created, so that a run killed at any point leaves a folder the next run
/// accepts. Destroying it releases the lock.
class OutputFolder {
 public:
  OutputFolder();
  OutputFolder(OutputFolder&&) noexcept;
  OutputFolder& operator=(OutputFolder&&) noexcept;
  ~OutputFolder();
  /// Adds the entries lock_to_read checked to the manifest (nothing if none).
  void add_reserved();
  struct State;

 private:
  friend OutputFolder prepare_output_dir(const std::string&, const std::string&, bool,
                                         const std::vector<std::string>&,
                                         const std::vector<std::string>&);
  friend OutputFolder lock_to_read(const std::string&, const std::vector<std::string>&,
                                   const std::string&);
  std::unique_ptr<State> state_;
};

/// Accepts dir for `command` ("run", "tune" or "pareto") or throws OutputError (exit 2) with
/// nothing touched: dir must be missing (it is created), empty, or hold a manifest of the same
/// command and nothing it does not list; no input file (`inputs`: the config, CSV files) may
/// lie inside it; no other process may be writing it. Refuses a path too long for the files
/// to come (`names`: the controller folders). Unless keep_earlier (tune --resume), the listed
/// entries are removed when the command writes its first file (the folder then describes this
/// command's results only); rrr-sim's own stale temporaries (a listed file's NAME.tmp-PID)
/// are removed in both cases. Inside a folder this process already holds (a --pareto point's
/// pareto/<k>), nothing is locked again and only that subfolder's listed entries are
/// concerned.
OutputFolder prepare_output_dir(const std::string& dir, const std::string& command,
                                bool keep_earlier = false,
                                const std::vector<std::string>& names = {},
                                const std::vector<std::string>& inputs = {});

/// For --resume, before prepare_output_dir: throws OutputError when dir is missing or an empty
/// folder, which no tune left (a killed tune leaves at least its manifest, or the manifest's
/// temporary): there is nothing to resume, and a fresh tune would pass for a resumed one.
void check_resumable(const std::string& dir);

/// The nearest folder at or above `path` (resolved as the kernel resolves it, links followed)
/// that holds an rrr-sim manifest, the result folder a file written at path would lie in; ""
/// when there is none.
std::string result_folder_around(const std::string& path);

/// For a later writer into a finished folder (scripts/plot.py's plots/, `rrr-sim report`'s
/// report.html): locks dir and adds `entries` (paths relative to dir, a folder's with its
/// files) to its manifest, or throws OutputError when dir has no manifest, another process
/// holds it, or an entry (or a folder on its path) exists without being listed: a file of the
/// user's is never replaced. Write the files while the returned folder lives.
OutputFolder add_to_manifest(const std::string& dir, const std::vector<std::string>& entries);

/// For a reader of a finished folder (`rrr-sim report`): locks dir, so that no command writes
/// it while it is read (a --pareto point's P/pareto/k, which has no manifest of its own: P's
/// lock, which the Pareto run holds while it writes the point), or throws OutputError when
/// another process holds it. With entries to add later, checks them as add_to_manifest does
/// (a folder an enclosing manifest lists is refused with enclosed_advice: its files are that
/// folder's) and writes nothing: add_reserved() lists them, once the reading is done, so that a
/// refused reader has touched nothing.
OutputFolder lock_to_read(const std::string& dir, const std::vector<std::string>& entries = {},
                          const std::string& enclosed_advice = "");

/// Adds path (and the folders on its way) to the manifest of the folder this process holds
/// that contains it, before path is created; nothing when no held folder contains it (a
/// single-file output). write_temporary and make_output_folder call it.
void declare_output(const std::string& path);

/// declare_output for many files and folders at once (one rewrite of the manifest), for a
/// writer that knows its files up front (write_run_files).
void declare_outputs(const std::vector<std::string>& files,
                     const std::vector<std::string>& folders = {});

/// declare_output of a folder, then creates it (and its parents).
void make_output_folder(const std::string& path);

}  // namespace rrr
