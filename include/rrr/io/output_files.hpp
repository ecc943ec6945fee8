// SPDX-License-Identifier: BSD-3-Clause
// How results are written: single-file outputs checked before any work, and every file
// written to a temporary name, synced and renamed into place so that no reader
// ever sees a half-written file.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "rrr/io/output_folder.hpp"
#include "rrr/io/text_sink.hpp"

namespace rrr {

/// A result location the user must fix (exit 2).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Refuses, before any work, an output file that cannot be written: "" , a directory, a
/// missing or read-only folder, a name too long for its temporary. "-" is standard output.
void check_output_path(const std::string& path);

/// Refuses (OutputError) to replace an existing regular file at path (through its links) whose
/// first three lines (blanks and line breaks as one blank) do not hold `marker`: for outputs that
/// name files the user did not (the C export's NAME.h beside NAME.c), so that rrr-sim replaces only
/// what it wrote.
void check_replaces_own_file(const std::string& path, const std::string& marker);

/// Writes content to path.tmp-PID (fsync'ed, close checked), renames it to path and fsyncs
/// the folder. Removes the temporary on every failure.
void write_file_atomically(const std::string& path, const std::string& content);

/// A single-file output (-o FILE): "-" writes to standard output, a device or pipe is
/// written through, a symbolic link's target is replaced atomically (the link stays), any
/// other path as write_file_atomically.
void write_output_file(const std::string& path, const std::string& content);

// The three steps of write_file_atomically, for a writer that stages several files and
// renames them together (write_run_files).

/// Writes a file's text into a sink.
using TextWriter = std::function<void(TextSink&)>;

/// Streams write's text to the temporary name of path (a FileSink: a small buffer, never the
/// whole file in memory), flushed to the disk (fsync) and closed with its error checked.
/// Returns the temporary's name; on any failure (the writer's exception too) the temporary is
/// removed.
std::string write_temporary(const std::string& path, const TextWriter& write);
/// The same for text already in a string.
std::string write_temporary(const std::string& path, const std::string& content);

/// Renames tmp to path; removes tmp if that fails.
void rename_into_place(const std::string& tmp, const std::string& path);

/// Removes a temporary that will not be renamed (a staged writer's failure).
void discard_temporary(const std::string& tmp);

/// Removes every temporary this process has open or staged; async-signal-safe (unlink only),
/// for a stop request that ends the process at once.
void remove_live_temporaries() noexcept;

/// fsync of the folder holding path, so that a rename into it survives a crash.
void sync_folder(const std::string& path);

/// fsync, retried when a signal interrupts it (EINTR: a stop request arriving while a file is
/// synced must not make a good file "cannot write"; found under ThreadSanitizer, whose
/// signal() installs handlers that do not restart system calls, as the Python interpreter's
/// own handlers do not).
bool sync_descriptor(int fd);
/// open, retried when a signal interrupts it (a slow device, a FIFO), as sync_descriptor.
int open_descriptor(const std::string& path, int flags, unsigned mode = 0);
/// close, whose EINTR on Linux still closes the descriptor (close(2): retrying could close
/// another thread's new descriptor), so it counts as closed.
bool close_descriptor(int fd);

}  // namespace rrr
