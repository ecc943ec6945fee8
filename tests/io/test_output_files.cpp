// SPDX-License-Identifier: BSD-3-Clause
// The output files as rrr-sim writes them (io/output_files): single files (-o -, links,
// pipes, devices), a folder describing one run, empty names.
#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "rrr/io/output_files.hpp"
#include "support/files.hpp"
#include "support/process.hpp"

namespace fs = std::filesystem;

namespace {

using namespace rrr::test;

std::string tmp(const std::string& name) {
  return rrr::test::scratch_path("output-files", name);
}

std::string first_line(const std::string& s) {
  return s.substr(0, s.find('\n'));
}

}  // namespace

TEST_CASE("Output files: standard output (-o -), links, pipes, folders and empty names", "[cli]") {
  // -o - is standard output, the same bytes as the file.
  const std::string file = tmp("x.fis");
  REQUIRE(rrr_sim("fis export --format fis -o " + file).status == 0);
  Outcome o = rrr_sim("fis export --format fis -o -");
  CHECK(o.status == 0);
  CHECK(o.out == slurp(file));
  // A link stays a link, its target gets the file.
  const std::string target = tmp("target.fis"), link = tmp("link.fis");
  fs::remove(link);
  std::ofstream(target) << "old";
  fs::create_symlink(target, link);
  REQUIRE(rrr_sim("fis export --format fis -o " + link).status == 0);
  CHECK(fs::is_symlink(link));
  CHECK(slurp(target) == slurp(file));
  // The C export follows the same rule: a link to NAME.c (and to NAME.h) stays a link, its
  // target gets the file.
  const std::string c_dir = tmp("c-export");  // NAME of NAME.c must be a C identifier
  fs::create_directories(c_dir);
  const std::string c_file = c_dir + "/ctrl.c", c_target = c_dir + "/target.c",
                    c_link = c_dir + "/c_link.c";
  const std::string h_target = c_dir + "/target.h", h_link = c_dir + "/c_link.h";
  REQUIRE(rrr_sim("fis export --format c -o " + c_file).status == 0);
  for (const std::string& p : {c_link, h_link}) fs::remove(p);
  // The targets hold an earlier export (the C export replaces only files rrr-sim generated).
  fs::copy_file(c_file, c_target, fs::copy_options::overwrite_existing);
  fs::copy_file(c_dir + "/ctrl.h", h_target, fs::copy_options::overwrite_existing);
  fs::create_symlink(c_target, c_link);
  fs::create_symlink(h_target, h_link);
  REQUIRE(rrr_sim("fis export --format c -o " + c_link).status == 0);
  CHECK(fs::is_symlink(c_link));
  CHECK(fs::is_symlink(h_link));
  CHECK(slurp(c_target).find("c_link_u_hat") != std::string::npos);
  CHECK(slurp(h_target).find("C_LINK_H") != std::string::npos);
  // A dangling link (relative, as `ln -s` makes it) gets its target written, and stays a link;
  // a link into a missing folder is refused before any work.
  const std::string dangling = tmp("dangling.fis"), missing = tmp("missing.fis");
  fs::remove(dangling);
  fs::remove(missing);
  fs::create_symlink(fs::path(missing).filename(), dangling);
  o = rrr_sim("fis export --format fis -o " + dangling);
  CHECK(o.status == 0);
  CHECK(fs::is_symlink(dangling));
  CHECK(slurp(missing) == slurp(file));
  const std::string into_nowhere = tmp("into-nowhere.fis");
  fs::remove(into_nowhere);
  fs::create_symlink("no/such/folder/x.fis", into_nowhere);
  o = rrr_sim("fis export --format fis -o " + into_nowhere);
  CHECK(o.status == 2);
  CHECK(o.err.find("whose folder") != std::string::npos);
  CHECK(fs::is_symlink(into_nowhere));
  // A pipe is written through, not replaced.
  const std::string fifo = tmp("pipe"), got = tmp("from-pipe.csv");
  fs::remove(fifo);
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  o = sh("cat " + fifo + " > " + got + " & " + RRR_SIM_BINARY + " fis eval --grid 3 -o " + fifo +
         "; s=$?; wait; exit $s");
  CHECK(o.status == 0);
  CHECK(fs::is_fifo(fifo));
  CHECK(first_line(slurp(got)) == "e_hat,de_hat,u_hat");
  // An empty name, a folder: refused before any work, no temporary left.
  o = rrr_sim("fis export --format fis -o ''");
  CHECK(o.status == 2);
  CHECK(o.err.find("the output file name is empty") != std::string::npos);
  const std::string folder = tmp("outdir");
  fs::create_directories(folder);
  o = sh("cd " + folder + " && " + RRR_SIM_BINARY + " fis export --format fis -o .");
  CHECK(o.status == 2);
  CHECK(o.err.find(".: is a directory, not a file") != std::string::npos);
  CHECK(fs::is_empty(folder));
  // run and tune: -o "" is refused, never taken as "the default folder".
  for (const char* cmd : {"run -q", "tune -q --population 4 --generations 1"}) {
    INFO(cmd);
    o = sh("cd " + folder + " && " + RRR_SIM_BINARY + " " + cmd + " -o ''");
    CHECK(o.status == 2);
    CHECK(o.err == "error: -o \"\": the output folder name is empty\n");
    CHECK(fs::is_empty(folder));
  }
  o = rrr_sim("workspace -o " + folder + "/no/such/folder.csv");
  CHECK(o.status == 2);
  CHECK(o.err.find("does not exist") != std::string::npos);
}

TEST_CASE("A run folder describes this run only", "[cli]") {
  const std::string dir = tmp("only-this-run");
  fs::remove_all(dir);
  REQUIRE(rrr_sim("run -q -o " + dir + " --set trajectory.duration=0.05").status == 0);
  REQUIRE(fs::exists(dir + "/fuzzy_pd/trajectory.csv"));
  // One controller into the two-controller folder: the old controller folders go.
  REQUIRE(rrr_sim("run -q -o " + dir +
                  " --set trajectory.duration=0.05 --set 'controllers=[{name: p, type: pd}]'")
              .status == 0);
  CHECK_FALSE(fs::exists(dir + "/fuzzy_pd"));
  CHECK_FALSE(fs::exists(dir + "/pd"));
  CHECK(fs::exists(dir + "/p/trajectory.csv"));
  // A file rrr-sim did not write: the folder is refused, and kept as it is
  // (test_output_folder.cpp has the rule's whole corpus).
  std::ofstream(dir + "/notes.txt") << "mine";
  const Outcome o = rrr_sim("run -q -o " + dir + " --set trajectory.duration=0.05");
  CHECK(o.status == 2);
  CHECK(o.err.find("holds notes.txt, which rrr-sim did not write") != std::string::npos);
  CHECK(fs::exists(dir + "/notes.txt"));
  CHECK(fs::exists(dir + "/p/trajectory.csv"));
}

TEST_CASE("A streamed temporary holds the writer's bytes, a failure leaves no temporary", "[io]") {
  const std::string path = tmp("streamed.csv");
  const std::string temporary = path + ".tmp-" + std::to_string(::getpid());
  fs::remove(path);
  std::string text;  // several of the sink's buffers
  for (int k = 0; text.size() < 3 * rrr::FileSink::kBufferBytes; ++k)
    text += std::to_string(k) + ",0.5\n";
  const rrr::TextWriter writer = [&](rrr::TextSink& out) {
    for (size_t i = 0; i < text.size(); i += 100)
      out.append(text.data() + i, std::min<size_t>(100, text.size() - i));
  };
  CHECK(rrr::write_temporary(path, writer) == temporary);
  CHECK(slurp(temporary) == text);
  fs::remove(temporary);

  // A full disk in the middle of the stream (the temporary's name a link to /dev/full: ENOSPC
  // at the first full buffer), for the streamed text and for a string: the same message, and
  // the temporary removed.
  for (const bool streamed : {true, false}) {
    INFO("streamed " << streamed);
    fs::create_symlink("/dev/full", temporary);
    CHECK_THROWS_WITH(
        streamed ? rrr::write_temporary(path, writer) : rrr::write_temporary(path, text),
        path + ": cannot write (No space left on device)");
    CHECK_FALSE(fs::exists(fs::symlink_status(temporary)));
    CHECK_FALSE(fs::exists(path));
  }

  // A writer that throws: its exception, and no temporary.
  CHECK_THROWS_WITH(rrr::write_temporary(path,
                                         [&](rrr::TextSink& out) {
                                           out.append(text);
                                           throw std::runtime_error("stopped");
                                         }),
                    "stopped");
  CHECK_FALSE(fs::exists(temporary));
}
