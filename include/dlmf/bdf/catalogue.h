// dlmf/bdf/catalogue.h — every bulk-data card, case-control command and PARAM that dlmflutter
// knows, with what it does to the answer; and the check that stops a run which would silently
// ignore physics.
//
// Status (issue 11; design.md §2 "one catalogue of every card"):
//   kImplemented  read and acted on as MSC Nastran does;
//   kHarmless     cannot change the answer of a SOL 103 / SOL 145 run (output requests, plot
//                 and design-optimization data, static-aeroelastic and dynamic-response
//                 inputs of other solution sequences); listed once as "ignored";
//   kUnsupported  would change Nastran's answer and is not implemented: the run stops before
//                 any work, naming it, unless the user allows it (--allow-unsupported), which
//                 turns the stop into a warning on stderr and in the F06.
// A card name that is not in the catalogue at all is treated as kUnsupported (MSC itself
// rejects names it does not know; we cannot tell whether it matters).
//
// Scope: a card's family says which stage uses it. A run that imports its modes (--modes)
// does not use the structure family, so a shell model's CQUAD4 does not stop it; `mesh` uses
// only geometry and aerodynamics.
//
// Sources for the classification: MSC Nastran Quick Reference Guide (bulk data entries, case
// control commands, parameters: which solution sequences read each); MSC Nastran Aeroelastic
// Analysis User's Guide (Rodden & Johnson) for the aeroelastic entries and DMI hooks.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "dlmf/bdf/deck.h"

namespace dlmf::bdf {

enum class CardStatus { kImplemented, kHarmless, kUnsupported };
enum class CardFamily { kGeometry, kStructure, kAero, kFlutter, kMatrix, kParam, kOther };

struct CardInfo {
  std::string_view name;
  CardFamily family = CardFamily::kOther;
  CardStatus status = CardStatus::kUnsupported;
  std::string_view note;  ///< why ignored / what is missing (one line)
};

/// The bulk-data catalogue, sorted by name.
const std::vector<CardInfo>& BulkDataCatalogue();
/// The case-control catalogue (command keywords, full names), sorted by name.
const std::vector<CardInfo>& CaseControlCatalogue();
/// PARAMs whose effect is known (family kParam), sorted by name. A PARAM not listed is
/// reported as not recognized and ignored, as MSC ignores parameter names it does not use.
const std::vector<CardInfo>& ParamCatalogue();

/// nullptr when the name is not catalogued.
const CardInfo* FindBulkCard(std::string_view name);
/// Case-control keyword lookup; MSC accepts the first four characters as an abbreviation.
const CardInfo* FindCaseCommand(std::string_view keyword);
const CardInfo* FindParam(std::string_view name);

std::string_view ToString(CardStatus s);
std::string_view ToString(CardFamily f);

/// Which stages a command runs (and so which families of input matter).
struct SupportScope {
  bool structure = true;  ///< modes solved from the deck's structure
  bool aero = true;       ///< aerodynamic mesh, splines, AIC
  bool flutter = true;    ///< flutter solution
  bool allow_unsupported = false;
};

/// One input that was not acted on.
struct InputUse {
  std::string what;  ///< "CQUAD4", "case control MPC", "PARAM G", "DMI W2GJ"
  int count = 0;
  SourceLocation first;
  CardStatus status = CardStatus::kHarmless;
  std::string note;
};

/// Every input of the deck that the scope's stages use and that is not implemented, in
/// catalogue order: unsupported ones first, then harmless ones.
std::vector<InputUse> UnusedInputs(const Deck& deck, const SupportScope& scope);

struct SupportReport {
  /// Lines for the user and the outputs: the harmless inputs ignored (one line), and — when
  /// allowed — the unsupported ones that were let through (one line each).
  std::vector<std::string> notices;
  bool unsupported_allowed = false;  ///< some unsupported input was let through
};

/// Throws InputError with one line per unsupported input (name, count, first file:line, why)
/// and the flag that lets the run go on, unless scope.allow_unsupported.
SupportReport CheckSupported(const Deck& deck, const SupportScope& scope);

/// The catalogues as a Markdown document (docs/decks.md is generated from it).
std::string CatalogueMarkdown();

}  // namespace dlmf::bdf
