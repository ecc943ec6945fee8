// SPDX-License-Identifier: BSD-3-Clause
#include "interrupt.hpp"

#include <unistd.h>

#include <csignal>
#include <initializer_list>

#include "rrr/io/output_files.hpp"

namespace rrr::cli {

namespace {
std::atomic<bool> g_stop{false};

/// The first request asks for a clean stop at the next safe point; a second one (the user
/// pressing Ctrl-C again because a phase takes long: level 1, a generation, the final
/// summary) removes the temporaries being written and ends the process at once with the shell's
/// convention 128 + signal number (130 for SIGINT). Only async-signal-safe calls here: unlink,
/// write and _exit.
extern "C" void request_stop(int signal_number) {
  if (g_stop.exchange(true)) {
    rrr::remove_live_temporaries();  // no half-written NAME.tmp-PID stays behind
    static const char kMessage[] = "\nrrr-sim: second stop request, ending now\n";
    const ssize_t ignored = ::write(STDERR_FILENO, kMessage, sizeof kMessage - 1);
    (void)ignored;
    ::_exit(128 + signal_number);
  }
}
}  // namespace

const std::atomic<bool>& interrupt_flag() {
  static const bool installed = [] {
    // SIGUSR1: what mpirun and Slurm (`scancel --signal=USR1`, `sbatch --signal`) forward to
    // every rank, where SIGINT/SIGTERM under mpirun are followed by SIGKILL within a second.
    for (const int s : {SIGINT, SIGTERM, SIGUSR1}) std::signal(s, request_stop);
    return true;
  }();
  (void)installed;
  return g_stop;
}

}  // namespace rrr::cli
