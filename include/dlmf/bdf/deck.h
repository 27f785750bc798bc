// dlmf/bdf/deck.h — a whole Nastran input file: executive control, case control, bulk data.
//
// The reader (dlmf/bdf/reader.h) fills this; later stages read it. Cards are kept in maps by
// id (duplicate ids are an input error, except identical duplicates, which Nastran accepts)
// or, for cards without an id of their own, in vectors in deck order.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "dlmf/bdf/cards.h"

namespace dlmf::bdf {

/// One SUBCASE (or the part of case control above the first SUBCASE, id 0), with the
/// commands that dlmflutter uses; every other command is kept as text.
struct Subcase {
  int id = 0;
  std::optional<int> method, fmethod, spc, sdamp;
  std::string title, subtitle, label;
  std::vector<std::string> other;  ///< every other command line, verbatim
};

struct CaseControl {
  Subcase global;                 ///< commands above the first SUBCASE
  std::vector<Subcase> subcases;  ///< in deck order; empty when the deck has none
  /// The effective subcases: each subcase with blank commands inherited from `global`;
  /// one (id 1) made of `global` when the deck has no SUBCASE.
  std::vector<Subcase> Effective() const;
};

struct ExecutiveControl {
  std::optional<int> sol;          ///< SOL n (SOL 145, SOL 103, ...); names like SEFLUTTR -> mapped when known
  std::string sol_text;            ///< as written
  std::vector<std::string> lines;  ///< every executive line, verbatim (DMAP included)
};

/// How often an input appeared, and where first.
struct InputTally {
  int count = 0;
  SourceLocation first;
  std::vector<int> ids;  ///< field-2 integer ids of uninterpreted bulk cards (property ids, ...)
};

struct Deck {
  std::string path;  ///< main file as given
  ExecutiveControl exec;
  CaseControl case_control;

  std::map<int, Grid> grids;
  std::map<int, Cord2r> cord2r;
  std::map<int, Mat1> mat1;
  std::map<int, Pbar> pbar;
  std::map<int, Pbeam> pbeam;
  std::map<int, Cbar> cbar;  ///< CBAR and CBEAM (Cbar::is_beam)
  std::map<int, Conm2> conm2;
  std::map<int, Cmass2> cmass2;
  std::map<int, Celas2> celas2;
  std::map<int, Rbe2> rbe2;
  std::map<int, Rbar> rbar;
  std::map<int, Rbe3> rbe3;
  std::vector<Spc> spc;    ///< several SPC cards may share an SID
  std::vector<Spc1> spc1;  ///< several SPC1 cards may share an SID
  std::map<int, Eigr> eigr;
  std::map<int, Eigrl> eigrl;

  std::optional<Aero> aero;
  std::optional<Aeros> aeros;
  std::map<int, Caero1> caero1;
  std::map<int, Paero1> paero1;
  std::map<int, Aefact> aefact;
  std::map<int, Aesurf> aesurf;
  std::map<int, Aelist> aelist;
  std::map<std::string, Aecomp> aecomp;
  std::map<int, Set1> set1;
  std::map<int, Spline1> spline1;
  std::map<int, Spline2> spline2;
  std::vector<Mkaero1> mkaero1;
  std::vector<Mkaero2> mkaero2;
  std::map<int, Flfact> flfact;
  std::map<int, Flutter> flutter;
  std::map<int, Tabdmp1> tabdmp1;
  std::map<std::string, Dmi> dmi;
  std::map<std::string, Param> params;  ///< by upper-case name; last one wins (warned)

  /// Bulk-data cards without a reader (harmless, unsupported or unknown: dlmf/bdf/catalogue.h
  /// classifies them), by upper-case name.
  std::map<std::string, InputTally> uninterpreted_cards;
  /// Case-control commands kept as text (Subcase::other), by keyword (upper case, as written).
  std::map<std::string, InputTally> case_commands;
  std::vector<Diagnostic> warnings;  ///< non-fatal findings, in deck order

  /// MKAERO1 x MKAERO2 (Mach, k) pairs in deck order (MKAERO1: for each card, Mach outer,
  /// k inner — the order Nastran lists the QHH matrices).
  std::vector<std::pair<double, double>> MachKPairs() const;
};

}  // namespace dlmf::bdf
