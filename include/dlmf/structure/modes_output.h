// dlmf/structure/modes_output.h — printing normal modes: the F06 "R E A L   E I G E N V A L U E S"
// table, a CSV of frequencies and one gnuplot PNG per mode (undeformed and deformed stick).
//
// Table layout: MSC Nastran F06 (columns MODE NO., EXTRACTION ORDER, EIGENVALUE, RADIANS,
// CYCLES, GENERALIZED MASS, GENERALIZED STIFFNESS; 1P,E13.6 numbers; rows '(I9,I10,5(7X,1P,E13.6))'
// of 7 blank-separated tokens, which pyNastran's read_real_eigenvalues asserts). Radians and cycles are
// √|λ| and √|λ|/2π. Files are written atomically (design.md §3.8). Units: deck units.
#pragma once

#include <string>
#include <vector>

#include "dlmf/structure/fe_model.h"
#include "dlmf/structure/modes.h"

namespace dlmf::structure {

/// The F06 table (header lines + one row per mode). A non-empty `caption` is printed centred
/// under the title as MSC does, e.g. "(BEFORE AUGMENTATION OF RESIDUAL VECTORS)", "(AFTER
/// AUGMENTATION OF RESIDUAL VECTORS)", "(ACTUAL MODES USED IN THE DYNAMIC ANALYSIS)".
std::string FormatRealEigenvalues(const ModeSet& modes, const std::string& caption = "");

/// The same table cut into page bodies for an F06 (one page header each, added by the caller:
/// flutter::F06Document::AddPage): each body is MSC's blank line ' ', the title, the caption,
/// the two heading lines and at most rows_per_page (>= 1) rows, so every page is a whole table
/// that pyNastran's read_real_eigenvalues and io::ReadF06Modes read (a continued table joins
/// the previous one: its first mode is the last + 1). Zero modes give one body with no rows.
std::vector<std::string> FormatRealEigenvaluePages(const ModeSet& modes, const std::string& caption,
                                                   int rows_per_page = 50);

/// "mode,eigenvalue,radians,cycles_hz,generalized_mass,generalized_stiffness" rows.
std::string FormatFrequencyCsv(const ModeSet& modes);
void WriteFrequencyCsv(const std::string& path, const ModeSet& modes);

struct ModePlotOptions {
  std::string directory = ".";           ///< output folder (must exist)
  std::string stem = "mode";             ///< files <stem>_<n>.png/.dat/.gp
  double scale = 0.0;                    ///< displacement scale; 0 = 10 % of the model size
  std::string gnuplot = "gnuplot";       ///< executable
  int width = 900, height = 700;         ///< pixels
  std::vector<int> modes;                ///< 1-based modes to plot; empty = all
  void validate() const;                 ///< throws InputError naming the field
};

/// Writes, per mode, <stem>_<n>.dat (undeformed/deformed segments), <stem>_<n>.gp (script,
/// kept so the user can restyle) and runs gnuplot to make <stem>_<n>.png. Returns the PNG
/// paths. Throws InputError when gnuplot cannot be run ("gnuplot not found: install
/// gnuplot-nox or set ModePlotOptions.gnuplot") or fails.
std::vector<std::string> PlotModeShapes(const FeModel& model, const ModeSet& modes,
                                        const ModePlotOptions& options = {});

}  // namespace dlmf::structure
