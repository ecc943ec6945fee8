// SPDX-License-Identifier: BSD-3-Clause
#include "rrr/io/output_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>

#include "rrr/io/config.hpp"
#include "rrr/io/output_files.hpp"

namespace rrr {
namespace fs = std::filesystem;

namespace {

/// The manifest's first line: its format and version (docs/files.md).
constexpr const char* kManifestHeader = "rrr-sim manifest 1";

/// Longest file name and path the kernel takes (Linux NAME_MAX and PATH_MAX); checked before
/// any work so that a long name fails at once, not after the simulation.
constexpr size_t kMaxPathBytes = 4095;
/// The suffix of a temporary file: ".tmp-" and a process id of up to 10 digits.
constexpr size_t kTemporarySuffixBytes = 15;

/// What the manifest says: the command and every entry, relative to the folder, a folder's
/// with a trailing '/'.
struct Manifest {
  std::string command;
  /// The processes that wrote into the folder since its last acceptance ("writer PID"
  /// lines): a NAME.tmp-PID is a killed writer's temporary only if PID is one of them, so
  /// that a user's file of that shape is never taken for one.
  std::set<std::string> writers;
  std::set<std::string> entries;
};

constexpr const char* kWriterPrefix = "writer ";

std::string manifest_text(const Manifest& m) {
  std::string text = std::string(kManifestHeader) + "\ncommand " + m.command + "\n";
  for (const std::string& w : m.writers) text += kWriterPrefix + w + "\n";
  for (const std::string& e : m.entries) text += e + "\n";
  return text;
}

bool all_digits(const std::string& s) {
  return !s.empty() && s.size() <= 10 && s.find_first_not_of("0123456789") == std::string::npos;
}

/// A listed entry must be a plain relative path inside the folder.
bool valid_entry(const std::string& e) {
  if (e.empty() || e.front() == '/' || e == kManifestName) return false;
  const std::string body = e.back() == '/' ? e.substr(0, e.size() - 1) : e;
  std::stringstream parts(body);
  std::string part;
  int count = 0;
  while (std::getline(parts, part, '/')) {
    if (part.empty() || part == "." || part == "..") return false;
    ++count;
  }
  return count > 0;
}

/// Reads dir's manifest; false when there is none. A manifest that is not a regular file or
/// does not parse is refused (the folder is then not accepted).
bool read_manifest_file(const std::string& path, const std::string& dir, Manifest& m);

bool read_manifest(const std::string& dir, Manifest& m) {
  return read_manifest_file(dir + "/" + kManifestName, dir, m);
}

/// The same for the manifest at path (dir: the folder it describes, for messages).
bool read_manifest_file(const std::string& path, const std::string& dir, Manifest& m) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) {
    if (errno == ENOENT) return false;
    throw OutputError(path + ": cannot read the manifest (" + std::strerror(errno) + ")");
  }
  if (!S_ISREG(st.st_mode))
    throw OutputError(dir + ": the output folder holds " + kManifestName +
                      ", which is not a manifest rrr-sim wrote (not a regular file); delete it or "
                      "choose another -o");
  std::ifstream in(path);
  std::string line;
  int n = 0;
  auto fail = [&](const std::string& why) {
    throw OutputError(path + ":" + std::to_string(n) + ": " + why +
                      "; this is not a manifest rrr-sim wrote: delete the folder or choose "
                      "another -o");
  };
  while (std::getline(in, line)) {
    ++n;
    if (n == 1) {
      if (line != kManifestHeader) fail("expected '" + std::string(kManifestHeader) + "'");
    } else if (n == 2) {
      if (line.rfind("command ", 0) != 0) fail("expected 'command run|tune|pareto|plot|sweep'");
      m.command = line.substr(8);
      // plot and sweep: the folders of scripts/plot.py --out and scripts/sweep.sh, refused
      // by every command of rrr-sim as another command's (docs/files.md).
      if (m.command != "run" && m.command != "tune" && m.command != "pareto" &&
          m.command != "plot" && m.command != "sweep")
        fail("unknown command '" + echo(m.command) + "'");
    } else if (line.rfind(kWriterPrefix, 0) == 0) {
      // Anywhere after the command: plot.py keeps these lines among the entries it sorts.
      const std::string pid = line.substr(std::strlen(kWriterPrefix));
      if (!all_digits(pid)) fail("not a process id: '" + echo(line) + "'");
      m.writers.insert(pid);
    } else {
      if (!valid_entry(line)) fail("not a relative path inside the folder: '" + echo(line) + "'");
      m.entries.insert(line);
    }
  }
  if (in.bad()) throw OutputError(path + ": cannot read the manifest");
  if (n < 2) fail("the manifest ends before its command");
  return true;
}

/// A killed rrr-sim's temporary: NAME.tmp-PID of a listed NAME written by one of the
/// manifest's writers, or a manifest's own temporary that holds a whole manifest (written
/// before its writer is recorded: its content is the proof). Anything else is the user's.
bool own_temporary(const std::string& dir, const std::string& rel, const Manifest& m) {
  const size_t at = rel.rfind(".tmp-");
  if (at == std::string::npos || !all_digits(rel.substr(at + 5))) return false;
  const std::string of = rel.substr(0, at);
  if (of != kManifestName) return m.entries.count(of) > 0 && m.writers.count(rel.substr(at + 5));
  Manifest written;
  try {
    return read_manifest_file(dir + "/" + rel, dir, written);
  } catch (const OutputError&) {
    return false;
  }
}

/// What the folder holds that the manifest does not list, as the message of the refusal
/// ("" when everything is listed); rrr-sim's own temporaries are collected into stale.
std::string first_foreign(const std::string& dir, const std::string& rel_dir, const Manifest& m,
                          bool have_manifest, std::vector<std::string>& stale) {
  std::error_code ec;
  std::vector<fs::directory_entry> children;
  for (const auto& e : fs::directory_iterator(rel_dir.empty() ? dir : dir + "/" + rel_dir, ec))
    children.push_back(e);
  if (ec)
    throw OutputError(dir + "/" + rel_dir + ": cannot list the output folder (" + ec.message() +
                      ")");
  std::sort(children.begin(), children.end());
  for (const auto& e : children) {
    const std::string name = e.path().filename().string();
    const std::string rel = rel_dir.empty() ? name : rel_dir + "/" + name;
    if (rel == kManifestName) continue;  // read and checked already
    const fs::file_status st = e.symlink_status(ec);
    const bool folder = fs::is_directory(st), file = fs::is_regular_file(st);
    if (file && own_temporary(dir, rel, m)) {
      // Whoever writes a temporary here holds the folder's lock while it does (rrr-sim, and
      // plot.py for the manifest), and this process holds it now: the temporary is a killed
      // writer's, whatever process its PID names today (PIDs are reused).
      stale.push_back(rel);
      continue;
    }
    const bool listed = (folder && m.entries.count(rel + "/")) || (file && m.entries.count(rel));
    if (!listed) {
      const std::string what = fs::is_symlink(st) ? " (a symbolic link)" : "";
      if (!have_manifest)
        return dir + ": the output folder holds " + echo(rel) + what +
               " and no rrr-sim manifest (.rrr-sim): rrr-sim did not write it, or a version "
               "before the manifest did; choose another -o (delete the folder only if an "
               "older rrr-sim wrote it)";
      return dir + ": the output folder holds " + echo(rel) + what +
             ", which rrr-sim did not write (its .rrr-sim manifest does not list it); move it "
             "away or choose another -o";
    }
    if (folder) {
      const std::string inner = first_foreign(dir, rel, m, have_manifest, stale);
      if (!inner.empty()) return inner;
    }
  }
  return "";
}

/// The process holding a flock on the file open as fd, from /proc/locks (0 if unknown).
long lock_holder(int fd) {
  struct stat st {};
  if (::fstat(fd, &st) != 0) return 0;
  char id[64];
  std::snprintf(id, sizeof id, "%02x:%02x:%lu", major(st.st_dev), minor(st.st_dev),
                static_cast<unsigned long>(st.st_ino));
  std::ifstream locks("/proc/locks");
  std::string line;
  while (std::getline(locks, line)) {
    std::istringstream words(line);
    std::string number, kind, mode, access, pid, file;
    words >> number >> kind;
    if (kind == "->")
      words >> kind;  // a waiter, not the holder
    else if (kind == "FLOCK" && words >> mode >> access >> pid >> file && file == id)
      return std::atol(pid.c_str());
  }
  return 0;
}

/// path relative to base if it lies strictly inside it, else "".
std::string inside(const fs::path& path, const fs::path& base) {
  const fs::path rel = path.lexically_relative(base);
  if (rel.empty() || *rel.begin() == ".." || rel == ".") return "";
  return rel.generic_string();
}

fs::path normal(const std::string& p) {
  std::error_code ec;
  fs::path a = fs::absolute(p, ec).lexically_normal();
  if (!a.empty() && a.filename().empty()) a = a.parent_path();  // "dir/" as "dir"
  return a;
}

/// p resolved as the kernel resolves it: a symbolic link before a ".." is followed first
/// ("L/../R" with L -> deep/sub is deep/R, not R), the missing rest of the path appended.
/// Throws when a ".." follows a component that does not exist or is not a folder: the kernel
/// cannot resolve such a path (ENOENT, ENOTDIR), whatever its lexical form says.
fs::path resolved(const std::string& p) {
  std::error_code ec;
  fs::path prefix;  // as p names it: relative ones from the working folder, as the kernel
  for (const fs::path& part : fs::path(p)) {
    if (part == ".." && !fs::is_directory(prefix.empty() ? fs::path(".") : prefix, ec)) {
      const bool exists = fs::exists(fs::symlink_status(prefix, ec));
      throw OutputError(p + ": cannot be resolved: " + prefix.string() +
                        (exists ? " is not a folder, so the '..' after it leads nowhere"
                                : " does not exist, so the '..' after it leads nowhere"));
    }
    prefix /= part;
  }
  const fs::path a = fs::absolute(p, ec);
  fs::path r = ec ? fs::path() : fs::weakly_canonical(a, ec);
  if (ec) throw OutputError(p + ": cannot be resolved (" + ec.message() + ")");
  if (!r.empty() && r.filename().empty()) r = r.parent_path();  // "dir/" as "dir"
  return r;
}

std::string errno_text() {
  return std::strerror(errno);
}

}  // namespace

/// A held folder: its lock, its manifest, and the entries to remove before the first write.
struct OutputFolder::State {
  std::string dir;  ///< as given (messages, paths)
  fs::path where;   ///< absolute, normalised (to match the paths written)
  int fd = -1;      ///< the folder, flock'ed; -1 for a subfolder of a held folder
  Manifest manifest;
  bool clear_pending = false;         ///< remove every listed entry at the first write
  std::vector<std::string> stale;     ///< killed runs' temporaries, removed at the first write
  bool forget_writers = false;        ///< the first write replaces the writers by this process
  std::vector<std::string> reserved;  ///< entries checked by lock_to_read, for add_reserved
  std::mutex mutex;
};

namespace {

std::mutex g_held_mutex;
std::vector<OutputFolder::State*> g_held;  // the top-level folders this process holds

void write_manifest(OutputFolder::State& s) {
  const std::string path = s.dir + "/" + kManifestName;
  // This process's temporaries come after this write: recorded as a writer first. At the
  // first write after the folder was accepted, the earlier writers' temporaries are gone
  // (remove_stale), and so is their record.
  if (s.forget_writers) {
    s.manifest.writers.clear();
    s.forget_writers = false;
  }
  s.manifest.writers.insert(std::to_string(::getpid()));
  rename_into_place(write_temporary(path, manifest_text(s.manifest)), path);
  sync_folder(path);
}

/// Every folder on rel's way inside dir ("a/b/c.csv": a, a/b) is a folder, not a link to one:
/// lstat of each, so that a path is never resolved through a link put there after the check.
bool real_folders_on_way(const std::string& dir, const std::string& rel) {
  const size_t end = rel.back() == '/' ? rel.size() - 1 : rel.size();
  for (size_t at = rel.find('/'); at != std::string::npos && at < end; at = rel.find('/', at + 1)) {
    struct stat st {};
    if (::lstat((dir + "/" + rel.substr(0, at)).c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
      return false;
  }
  return true;
}

/// Removes the listed entries under prefix ("" : all), deepest first, never following a link:
/// a file only while it is a regular file, a folder only while it is empty (something put in
/// it since stays, and the folder with it).
void remove_listed(OutputFolder::State& s, const std::string& prefix) {
  std::vector<std::string> gone;
  for (auto it = s.manifest.entries.rbegin(); it != s.manifest.entries.rend(); ++it) {
    const std::string& e = *it;
    if (!prefix.empty() && e.rfind(prefix, 0) != 0) continue;
    const bool folder = e.back() == '/';
    // A folder's path without its '/': lstat of "pd/" would follow a link named pd.
    const std::string path = s.dir + "/" + (folder ? e.substr(0, e.size() - 1) : e);
    struct stat st {};
    bool removed = true;
    if (!real_folders_on_way(s.dir, e)) {
      // A folder on its way is now a link (or a file): what lies behind it is not rrr-sim's.
      removed = false;
    } else if (::lstat(path.c_str(), &st) == 0) {
      int rc = 0;
      if (folder && S_ISDIR(st.st_mode))
        rc = ::rmdir(path.c_str());
      else if (!folder && S_ISREG(st.st_mode))
        rc = ::unlink(path.c_str());
      else
        removed = false;  // no longer what rrr-sim wrote: keep it
      if (rc != 0 && (errno == ENOTEMPTY || errno == EEXIST))
        removed = false;
      else if (rc != 0 && errno != ENOENT)
        throw OutputError(path + ": cannot remove an earlier run's file (" + errno_text() + ")");
    }
    if (removed) gone.push_back(e);
  }
  for (const auto& e : gone) s.manifest.entries.erase(e);
}

/// Removes the killed runs' temporaries found when the folder was accepted: each only while
/// it is still a regular file (lstat; never through a link put in its place).
void remove_stale(OutputFolder::State& s) {
  for (const auto& rel : s.stale) {
    const std::string path = s.dir + "/" + rel;
    struct stat st {};
    if (real_folders_on_way(s.dir, rel) && ::lstat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode))
      ::unlink(path.c_str());
  }
  s.stale.clear();
}

/// The entries of rel ("a/b/c.csv": "a/", "a/b/", and itself, a folder's with '/').
std::vector<std::string> entries_of(const std::string& rel, bool folder) {
  std::vector<std::string> out;
  for (size_t at = rel.find('/'); at != std::string::npos; at = rel.find('/', at + 1))
    out.push_back(rel.substr(0, at + 1));
  out.push_back(folder ? rel + "/" : rel);
  return out;
}

/// The folder whose manifest lists dir, a folder without a manifest of its own (a --pareto
/// point's P/pareto/k is P's), as dir names it ("P" of "P/pareto/k"), and its command; "" when
/// dir has a manifest or the nearest enclosing manifest does not list it. With within, also
/// a path inside such a listed folder ("R/pd/x" of R's "pd/"), missing or not, of a folder of
/// rrr-sim's own (run, tune, pareto, plot: not a sweep's, whose listed folders are the runs').
/// entry: the listed folder found (its manifest's line), when wanted.
std::pair<std::string, std::string> enclosing_folder(const std::string& dir, bool within = false,
                                                     std::string* entry = nullptr) {
  if (fs::exists(fs::symlink_status(dir + "/" + kManifestName))) return {};
  const fs::path where = resolved(dir);
  for (fs::path up = where.parent_path(); !up.empty(); up = up.parent_path()) {
    Manifest m;
    try {
      if (!read_manifest(up.string(), m)) {
        if (up == up.root_path()) break;
        continue;
      }
    } catch (const OutputError&) {
      break;
    }
    // A sweep's listed folders are its runs' (scripts/sweep.sh runs rrr-sim into each).
    if (within && m.command == "sweep") break;
    const std::string rel = inside(where, up);
    std::string listed = !rel.empty() && m.entries.count(rel + "/") ? rel + "/" : "";
    if (within && listed.empty() && !rel.empty())
      for (const std::string& e : entries_of(rel, true))
        if (listed.empty() && m.entries.count(e)) listed = e;
    if (listed.empty()) break;
    if (entry) *entry = listed;
    // The enclosing folder as dir names it: dir without rel's components.
    std::string given = fs::path(dir).lexically_normal().generic_string();
    while (given.size() > 1 && given.back() == '/') given.pop_back();
    std::string named = up.string();
    if (given == rel)
      named = ".";
    else if (given.size() > rel.size() &&
             given.compare(given.size() - rel.size() - 1, std::string::npos, "/" + rel) == 0)
      named = given.substr(0, given.size() - rel.size() - 1);
    return {named.empty() ? "/" : named, m.command};
  }
  return {};
}

/// Adds the entries to s's manifest (after the pending removal); rewrites it if any is new.
void add_entries(OutputFolder::State& s, const std::vector<std::string>& entries) {
  const std::lock_guard<std::mutex> lock(s.mutex);
  // The first write: until then a command refused after accepting the folder (a --resume
  // whose checkpoint does not fit) has changed nothing in it.
  remove_stale(s);
  if (s.clear_pending) {
    remove_listed(s, "");
    s.clear_pending = false;
  }
  // This process recorded as a writer before its first temporary, new entries or not.
  bool changed = !fs::exists(fs::symlink_status(s.dir + "/" + kManifestName)) || s.forget_writers ||
                 !s.manifest.writers.count(std::to_string(::getpid()));
  for (const auto& e : entries) changed = s.manifest.entries.insert(e).second || changed;
  if (changed) write_manifest(s);
}

/// Opens and locks dir, or refuses naming the process that holds it (advice: what to do).
int lock_folder(const std::string& dir,
                const std::string& advice = "wait for it to end or choose another -o") {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) throw OutputError(dir + ": cannot open the output folder (" + errno_text() + ")");
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int why = errno;
    const long holder = why == EWOULDBLOCK ? lock_holder(fd) : 0;
    ::close(fd);
    if (why != EWOULDBLOCK)
      throw OutputError(dir + ": cannot lock the output folder (" + std::strerror(why) + ")");
    throw OutputError(dir + ": another rrr-sim" +
                      (holder > 0 ? " (process " + std::to_string(holder) + ")" : std::string()) +
                      " is writing this folder; " + advice);
  }
  return fd;
}

OutputFolder::State* held_folder_of(const fs::path& p, std::string& rel) {
  for (OutputFolder::State* s : g_held) {
    rel = inside(p, s->where);
    if (!rel.empty()) return s;
  }
  return nullptr;
}

void check_path_lengths(const std::string& dir, const std::vector<std::string>& names) {
  size_t longest = std::string("checkpoint.txt").size();
  for (const auto& n : names)
    longest = std::max(longest, n.size() + std::string("/trajectory.csv").size());
  if (dir.size() + 1 + longest + kTemporarySuffixBytes > kMaxPathBytes)
    throw OutputError(dir + ": the output folder's path is too long for its files (at most " +
                      std::to_string(kMaxPathBytes) + " bytes in all)");
}

}  // namespace

OutputFolder::OutputFolder() = default;
OutputFolder::OutputFolder(OutputFolder&&) noexcept = default;
OutputFolder& OutputFolder::operator=(OutputFolder&& other) noexcept {
  OutputFolder gone(std::move(*this));
  state_ = std::move(other.state_);
  return *this;
}

OutputFolder::~OutputFolder() {
  if (!state_ || state_->fd < 0) return;
  {
    const std::lock_guard<std::mutex> lock(g_held_mutex);
    g_held.erase(std::remove(g_held.begin(), g_held.end(), state_.get()), g_held.end());
  }
  ::close(state_->fd);  // releases the flock
}

std::string result_folder_around(const std::string& path) {
  for (fs::path up = resolved(path); !up.empty(); up = up.parent_path()) {
    if (fs::exists(fs::symlink_status(up / kManifestName))) return up.string();
    if (up == up.root_path()) break;
  }
  return "";
}

void check_resumable(const std::string& dir) {
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (!fs::exists(st))
    throw OutputError("nothing to resume: " + dir + " does not exist; run without --resume");
  if (!fs::is_directory(st)) return;  // prepare_output_dir says what it is
  // An empty folder that another rrr-sim holds is that one's, just begun: name the writer.
  ::close(lock_folder(dir));
  if (fs::is_empty(dir, ec) && !ec)
    throw OutputError("nothing to resume: " + dir + " is an empty folder; run without --resume");
}

OutputFolder prepare_output_dir(const std::string& dir, const std::string& command,
                                bool keep_earlier, const std::vector<std::string>& names,
                                const std::vector<std::string>& inputs) {
  if (dir.empty()) throw OutputError("-o \"\": the output folder name is empty");
  check_path_lengths(dir, names);
  OutputFolder folder;
  folder.state_ = std::make_unique<OutputFolder::State>();
  OutputFolder::State& s = *folder.state_;
  s.dir = dir;
  s.where = normal(dir);
  // A subfolder of a folder this process holds (a --pareto point): the holder's manifest
  // lists its files, and its lock covers it.
  std::string rel;
  OutputFolder::State* parent = nullptr;
  {
    const std::lock_guard<std::mutex> held(g_held_mutex);
    parent = held_folder_of(s.where, rel);
  }
  if (parent) {
    if (!keep_earlier) {
      const std::lock_guard<std::mutex> lock(parent->mutex);
      if (!parent->clear_pending) {
        remove_stale(*parent);  // a write, the first perhaps
        remove_listed(*parent, rel + "/");
        write_manifest(*parent);
      }
    }
    make_output_folder(dir);
    return folder;
  }
  // Where the kernel puts the folder, its links followed (a path it cannot resolve refused).
  const fs::path real_dir = resolved(dir);
  // A folder an rrr-sim folder's manifest lists (a run's controller folder, a Pareto point):
  // its files are that folder's, replaced when it runs again.
  std::string listed;
  const auto [enclosing, by] = enclosing_folder(dir, true, &listed);
  if (!enclosing.empty())
    throw OutputError(dir + ": inside the " + by + " folder " + enclosing + ", whose " +
                      kManifestName + " manifest lists " + echo(listed) + " as its own: " +
                      (keep_earlier ? "resume " + enclosing + " itself, or choose another -o"
                                    : std::string("choose another -o")));
  // An input inside the output folder would be replaced or removed by the command's files.
  std::error_code ec;
  for (const std::string& input : inputs) {
    if (input.empty()) continue;
    const fs::path real = resolved(input);
    const std::string held = inside(real, real_dir);
    if (!held.empty())
      throw OutputError(dir + ": the output folder holds " + echo(held) + ", an input of this " +
                        "command (" + echo(input) + "); keep inputs outside it or choose " +
                        "another -o");
  }
  if (!fs::exists(real_dir, ec)) {
    fs::create_directories(dir, ec);
    if (ec) throw OutputError(dir + ": cannot create the output folder (" + ec.message() + ")");
  }
  if (!fs::is_directory(dir, ec)) throw OutputError(dir + ": is not a folder");
  s.fd = lock_folder(dir);
  try {
    const bool have_manifest = read_manifest(dir, s.manifest);
    if (have_manifest && s.manifest.command != command)
      throw OutputError(dir + ": a " + s.manifest.command + " folder (its .rrr-sim manifest), " +
                        "not a " + command + " folder; rrr-sim replaces only the same " +
                        "command's results: choose another -o");
    const std::string foreign = first_foreign(dir, "", s.manifest, have_manifest, s.stale);
    if (!foreign.empty()) throw OutputError(foreign);
    if (::access(dir.c_str(), W_OK) != 0)
      throw OutputError(dir + ": the output folder is not writable (" + errno_text() + ")");
    // Accepted: from here on the folder is this command's.
    s.manifest.command = command;
    s.clear_pending = !keep_earlier;
    s.forget_writers = true;
  } catch (...) {
    ::close(s.fd);
    throw;
  }
  const std::lock_guard<std::mutex> held(g_held_mutex);
  g_held.push_back(&s);
  return folder;
}

namespace {

void check_new_entries(OutputFolder::State& s, const std::vector<std::string>& entries);

/// The refusal of a later writer into dir, a folder an enclosing folder's manifest lists.
[[noreturn]] void refuse_enclosed(const std::string& dir, const std::string& enclosing,
                                  const std::string& command, const std::string& advice) {
  std::string said = advice;  // "{}" stands for the enclosing folder
  for (size_t at = said.find("{}"); at != std::string::npos; at = said.find("{}", at))
    said.replace(at, 2, enclosing);
  throw OutputError(dir + ": inside the " + command + " folder " + enclosing + " (its " +
                    kManifestName + " manifest lists it; " + dir +
                    " has none of its own): " + said);
}

}  // namespace

OutputFolder lock_to_read(const std::string& dir, const std::vector<std::string>& entries,
                          const std::string& enclosed_advice) {
  OutputFolder folder;
  folder.state_ = std::make_unique<OutputFolder::State>();
  OutputFolder::State& s = *folder.state_;
  s.dir = dir;
  s.where = normal(dir);
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw OutputError(dir + ": is not a folder");
  // A --pareto point is written under its Pareto folder's lock: read it under that lock.
  const auto [enclosing, command] = enclosing_folder(dir);
  if (!enclosing.empty() && !entries.empty())
    refuse_enclosed(dir, enclosing, command, enclosed_advice);
  s.fd = lock_folder(enclosing.empty() ? dir : enclosing, "wait for it to end");
  try {
    if (!read_manifest(dir, s.manifest)) {
      if (!entries.empty())
        throw OutputError(dir + ": not a folder rrr-sim wrote (no .rrr-sim manifest); give a " +
                          "run, tune or pareto folder");
      return folder;  // read only: no manifest to add to (a folder of an older version)
    }
    check_new_entries(s, entries);
  } catch (...) {
    ::close(s.fd);
    throw;
  }
  const std::lock_guard<std::mutex> held(g_held_mutex);
  g_held.push_back(&s);
  return folder;
}

void OutputFolder::add_reserved() {
  if (!state_ || state_->reserved.empty()) return;
  add_entries(*state_, state_->reserved);
  state_->reserved.clear();
}

OutputFolder add_to_manifest(const std::string& dir, const std::vector<std::string>& entries) {
  OutputFolder folder = lock_to_read(dir, entries, "write into {} or outside it");
  folder.add_reserved();
  return folder;
}

namespace {

/// Checks that entries (paths relative to s's folder) can be listed: none exists unlisted
/// (a file of the user's); keeps them in s.reserved for add_reserved.
void check_new_entries(OutputFolder::State& s, const std::vector<std::string>& entries) {
  const std::string& dir = s.dir;
  std::error_code ec;
  std::vector<std::string> added;
  for (const std::string& e : entries) {
    const bool is_folder = !e.empty() && e.back() == '/';
    const std::string rel = is_folder ? e.substr(0, e.size() - 1) : e;
    if (!valid_entry(e)) throw OutputError(dir + ": '" + echo(e) + "' is not a path inside it");
    for (const std::string& step : entries_of(rel, is_folder)) {
      const bool step_folder = step.back() == '/';
      const std::string path = dir + "/" + (step_folder ? step.substr(0, step.size() - 1) : step);
      const fs::file_status st = fs::symlink_status(path, ec);
      const bool fits = step_folder ? fs::is_directory(st) : fs::is_regular_file(st);
      if (fs::exists(st) && !(fits && s.manifest.entries.count(step)))
        throw OutputError(dir + ": the output folder holds " + echo(step) +
                          (fs::is_symlink(st) ? " (a symbolic link)" : "") +
                          ", which rrr-sim did not write (its .rrr-sim manifest does not " +
                          "list it); move it away first");
      added.push_back(step);
    }
  }
  s.reserved = added;
}

/// Adds each path (a folder's when folder[k]) to the manifest of the held folder holding it,
/// one rewrite per folder.
void declare(const std::vector<std::string>& paths, const std::vector<bool>& folder) {
  std::vector<std::pair<OutputFolder::State*, std::vector<std::string>>> adds;
  for (size_t k = 0; k < paths.size(); ++k) {
    std::string rel;
    OutputFolder::State* s = nullptr;
    {
      const std::lock_guard<std::mutex> held(g_held_mutex);
      s = held_folder_of(normal(paths[k]), rel);
    }
    if (!s || rel == kManifestName || rel.rfind(std::string(kManifestName) + ".tmp-", 0) == 0)
      continue;
    auto at = std::find_if(adds.begin(), adds.end(), [&](const auto& a) { return a.first == s; });
    if (at == adds.end()) at = adds.insert(adds.end(), {s, {}});
    for (std::string& e : entries_of(rel, folder[k])) {
      // The folder was checked when accepted; a link (or a file in a folder's place) put in it
      // since would have this write land outside it, over a file of the user's.
      const bool is_folder = e.back() == '/';
      const std::string path = s->dir + "/" + (is_folder ? e.substr(0, e.size() - 1) : e);
      struct stat st {};
      if (::lstat(path.c_str(), &st) == 0 &&
          (S_ISLNK(st.st_mode) || (is_folder && !S_ISDIR(st.st_mode))))
        throw OutputError(path + ": became " +
                          (S_ISLNK(st.st_mode) ? "a symbolic link" : "a file") +
                          " while rrr-sim wrote the output folder; nothing written through it");
      at->second.push_back(std::move(e));
    }
  }
  for (const auto& [s, entries] : adds) add_entries(*s, entries);
}

}  // namespace

void declare_output(const std::string& path) {
  declare({path}, {false});
}

void declare_outputs(const std::vector<std::string>& files,
                     const std::vector<std::string>& folders) {
  std::vector<std::string> paths = folders;
  paths.insert(paths.end(), files.begin(), files.end());
  std::vector<bool> folder(paths.size(), false);
  std::fill(folder.begin(), folder.begin() + long(folders.size()), true);
  declare(paths, folder);
}

void make_output_folder(const std::string& path) {
  declare({path}, {true});
  std::error_code ec;
  fs::create_directories(path, ec);
  if (ec) throw OutputError(path + ": cannot create (" + ec.message() + ")");
}

}  // namespace rrr
