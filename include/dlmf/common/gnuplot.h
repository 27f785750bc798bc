// dlmf/common/gnuplot.h — runs gnuplot on a script the project wrote (design.md §8: plots
// are rendered with gnuplot to PNG and SVG, the data and the script are kept so the user can
// restyle them).
//
// Pictures are written atomically (design.md §3.8, docs/reliability.md): RunGnuplot reads the
// script, points every `set output '<name>'` at a private staging folder
// (".dlmf-tmp.<pid>.<n>.d", atomic_file.h) in the folder of the final picture, runs gnuplot on
// that copy (same line numbers; gnuplot's messages name the kept script), checks that each
// picture was made, and only then renames each one to its final name. On any failure the
// staging folder is removed and no picture is touched; after a SIGKILL the next command on
// the folder removes it (PrepareOutputDirectory). The kept script is unchanged and still
// writes the final names when run by hand.
#pragma once

#include <string>
#include <vector>

namespace dlmf {

/// True when a gnuplot executable is on PATH.
bool GnuplotAvailable();

/// Runs `<executable> script_path` in the script's directory with the pictures staged as
/// above. Throws dlmf::InputError with a clear message when gnuplot is missing ("install
/// gnuplot-nox"), exits non-zero or prints an error (its output is included), or leaves a
/// picture missing or empty. Returns the final paths of the pictures written.
/// Only outputs named by a quoted string (`set output 'x.png'` or "x.png") are staged;
/// relative names are relative to the script's folder (or to a quoted `cd` in the script).
std::vector<std::string> RunGnuplot(const std::string& script_path,
                                    const std::string& executable = "gnuplot");

/// Quotes a string for a gnuplot script (single quotes, embedded quotes doubled).
std::string GnuplotQuote(const std::string& s);

}  // namespace dlmf
