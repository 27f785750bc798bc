// src/bdf/detail_control.h — executive control and case control statements.
//
// Source: MSC Nastran Quick Reference Guide, "Executive Control Statements" (SOL n / SOL name)
// and "Case Control Commands" (SUBCASE, METHOD, FMETHOD, SPC, SDAMP, TITLE, SUBTITLE, LABEL;
// commands may be abbreviated to their first four characters; a describer in parentheses
// follows the name, e.g. SDAMP(STRUCTURE) = 2001; a line ending in ',' continues).
// Executive lines are kept verbatim (DMAP ALTER/COMPILE included); case control commands that
// dlmflutter does not use are kept verbatim in Subcase::other.
#pragma once

#include <map>
#include <string>
#include <string_view>

#include "dlmf/bdf/deck.h"

namespace dlmf::bdf::detail {

class ControlParser {
 public:
  ControlParser(Deck& deck, DiagnosticList& diagnostics) : deck_(deck), diags_(diagnostics) {}
  void ExecLine(std::string_view raw, const SourceLocation& where);
  void CaseLine(std::string_view raw, const SourceLocation& where);
  /// Flushes a case control command left open by a trailing comma.
  void Finish();

 private:
  void CaseCommand(const std::string& text, const SourceLocation& where);
  Subcase& Current();
  void Error(const SourceLocation& where, const std::string& key, const std::string& text,
             const std::string& message);

  Deck& deck_;
  DiagnosticList& diags_;
  std::string pending_;  ///< a case control command continued with ','
  SourceLocation pending_where_;
  std::map<int, SourceLocation> subcase_lines_;
  /// Inside an OUTPUT(PLOT) / OUTPUT(XYPLOT) packet: every line up to BEGIN BULK is a plot
  /// command (MSC QRG: plot packets close the case control section).
  std::string plot_packet_;
  /// Records a command that dlmflutter keeps as text, for the catalogue check.
  void Tally(const std::string& keyword, const SourceLocation& where);
};

/// SOL number of a named solution sequence (SEFLUTTR -> 145, ...), 0 when unknown.
int SolNumberOfName(const std::string& upper_name);

}  // namespace dlmf::bdf::detail
