// `dlmflutter cards`: the card catalogue (dlmf/bdf/catalogue.h) — every bulk data entry, case
// control command and PARAM dlmflutter knows with its status; with a deck, what that deck holds
// that is not implemented, and whether a run would stop on it.
#include <cstdio>
#include <memory>

#include "commands.h"
#include "dlmf/bdf/catalogue.h"
#include "dlmf/bdf/reader.h"

namespace dlmf::cli {
namespace {

struct CardsCommandOptions {
  std::string deck;
  bool imported_modes = false;
};

void RunCards(const CardsCommandOptions& o) {
  if (o.deck.empty()) {
    std::printf("%s", bdf::CatalogueMarkdown().c_str());
    return;
  }
  const bdf::Deck deck = bdf::ReadDeck(o.deck);
  PrintWarnings(deck.warnings);
  bdf::SupportScope scope;
  scope.structure = !o.imported_modes;
  const auto uses = bdf::UnusedInputs(deck, scope);
  if (uses.empty()) std::printf("every input of %s is implemented\n", o.deck.c_str());
  for (const auto& u : uses)
    std::printf("%-12s %-32s %5d  %s:%d  %s\n",
                u.status == bdf::CardStatus::kUnsupported ? "UNSUPPORTED" : "ignored", u.what.c_str(),
                u.count, u.first.file.c_str(), u.first.line, u.note.c_str());
}

}  // namespace

void AddCardsCommand(CLI::App& app) {
  auto opts = std::make_shared<CardsCommandOptions>();
  auto* sub = app.add_subcommand(
      "cards", "The card catalogue (Markdown), or what a deck holds that is not implemented");
  sub->add_option("deck", opts->deck, "Nastran input file (optional)")->check(CLI::ExistingFile);
  sub->add_flag("--modes-imported", opts->imported_modes,
                "as for `run --modes`: the deck's structural cards are not used");
  sub->callback([opts] { RunCards(*opts); });
}

}  // namespace dlmf::cli
