// dlmf/common/atomic_file.h — results are written atomically (design.md §3.8).
//
// WriteFileAtomically writes to a temporary file next to <path> and renames it over <path>, so
// a failed run never leaves a half-written file. Throws dlmf::InputError naming the path on
// failure.
//
// Temporaries (docs/reliability.md): every temporary the project makes in an output folder is
// named ".dlmf-tmp.<pid>.<n>.<name>.tmp" (a file) or ".dlmf-tmp.<pid>.<n>.d" (a private
// staging folder, gnuplot.h) — hidden, in the folder of the final file (so the rename is
// atomic), and tagged with the process id. A failure removes them at once; a process killed
// with SIGKILL cannot, so PrepareOutputDirectory (called by every CLI command before any work)
// removes those whose process is gone (or that are older than an hour) from the folder and its
// immediate subfolders.
#pragma once

#include <functional>
#include <ostream>
#include <string>

namespace dlmf {

/// Calls write(stream) on a temporary file next to `path`, then renames it to `path`.
/// If write throws, the temporary is removed and the exception propagates.
void WriteFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write,
                         bool binary = false);

/// Convenience: writes `contents` atomically.
void WriteStringAtomically(const std::string& path, const std::string& contents);

/// A fresh temporary name in `dir` for this process: ".dlmf-tmp.<pid>.<n>.<name>.tmp", or
/// ".dlmf-tmp.<pid>.<n>.d" when `name` is empty (a staging folder). Unique within the process
/// (a counter) and between processes (the pid).
std::string TemporaryPath(const std::string& dir, const std::string& name);

/// True when `filename` (no folder) is one of TemporaryPath's names.
bool IsTemporaryName(const std::string& filename);

/// Removes the temporaries of TemporaryPath's form in `dir` (and its immediate subfolders)
/// left by processes that no longer run, or older than one hour; never this process's own.
/// Returns how many were removed; errors are ignored (best effort).
int RemoveStaleTemporaries(const std::string& dir);

/// For a command's output folder, before any work: an existing folder must take a file (a
/// probe is written and removed) and is cleaned of stale temporaries (RemoveStaleTemporaries);
/// a missing one is not created (a command that fails on its input leaves nothing behind), but
/// the nearest existing part of its path must be a writable folder. Throws InputError
/// "<dir>: error: <what>: <reason>" (e.g. what = "--out") otherwise.
void PrepareOutputDirectory(const std::string& dir, const std::string& what = "--out");

/// The same for an output file: its folder is prepared, and `path` must not be a folder.
void PrepareOutputFile(const std::string& path, const std::string& what = "--out");

}  // namespace dlmf
