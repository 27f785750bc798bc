// src/bdf/detail_lexer.h — physical bulk-data lines -> logical cards (RawCard).
//
// Source: MSC Nastran Quick Reference Guide, "Bulk Data Entry Format": small field (ten
// 8-column fields, field 10 = columns 73-80 is the continuation marker), large field (name
// ending in '*', four 16-column data fields per line, continuation lines starting with '*'),
// free field (comma separated; ",," is a blank field; at most 10 fields per line, 6 for a
// large free-field line). A line is a continuation when its first field starts with '+' or
// '*', is blank, or is empty before a comma. A continuation belongs to the card right before
// it; matching markers are not required (a mismatch is a warning), a continuation with no card
// before it is an error. Lines given here are already free of '$' comments and tabs.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "detail_raw_card.h"
#include "dlmf/common/error.h"

namespace dlmf::bdf::detail {

class CardAssembler {
 public:
  explicit CardAssembler(DiagnosticList& diagnostics) : diags_(diagnostics) {}

  /// Adds one physical line (no comment, tabs expanded, not blank).
  void AddLine(std::string_view line, const std::string* file, int line_no);
  /// Closes the open card.
  void Finish();
  std::vector<RawCard>& cards() { return cards_; }

 private:
  void Place(const std::vector<std::string_view>& data, bool large, int line_no);
  void Warn(const std::string* file, int line, std::string message);

  DiagnosticList& diags_;
  std::vector<RawCard> cards_;
  bool open_ = false;      ///< a card is open (cards_.back())
  bool open_bad_ = false;  ///< the open "card" had a bad name: swallow its continuations
  bool open_equation_ = false;  ///< the open card is a DEQATN: its lines are equation text
  std::string marker_;     ///< field 10 of the open card's last line
  std::size_t next_ = 1;   ///< index of the next data field of the open card
};

/// Removes a '$' comment and expands tabs to 8-column stops; trailing blanks removed.
std::string_view CleanLine(std::string_view raw, std::string& buffer);

}  // namespace dlmf::bdf::detail
