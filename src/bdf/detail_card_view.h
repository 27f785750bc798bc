// src/bdf/detail_card_view.h — typed access to a RawCard's fields, with diagnostics.
//
// Every getter takes the 0-based field index of detail_raw_card.h and the field's name from
// the MSC Nastran Quick Reference Guide; a bad field adds one error
//     file:line: error: CARD id field N (NAME) = 'text': what was expected
// where line and N are the physical line and position on that line of the field (for a field
// the card does not reach: the card's last line and the position the field would have on a
// continuation line). Getters return a harmless value after an error; ok() tells whether
// the card is clean so the reader stores it only then.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "detail_field_parse.h"
#include "detail_raw_card.h"
#include "dlmf/common/error.h"

namespace dlmf::bdf::detail {

/// Most ids one list field group (SET1, AELIST, SPC1, RBE2 ... with THRU ranges expanded) may
/// hold: generous for the stick and panel models this program solves (docs/reliability.md).
inline constexpr long long kMaxListIds = 1000000;

class CardView {
 public:
  /// `label` replaces the card name in messages when the card's id is a name (e.g.
  /// "AECOMP WING"); `numeric_id` = field 1 is the card's integer id.
  CardView(const RawCard& card, DiagnosticList& diagnostics, bool numeric_id = true);

  const std::string& name() const { return card_.name; }
  const RawCard& raw() const { return card_; }
  int size() const { return static_cast<int>(card_.fields.size()); }
  /// Index past the last non-blank field.
  int used() const;
  const std::string& Text(int i) const;
  bool Blank(int i) const { return Text(i).empty(); }
  FieldKind Kind(int i) const { return ClassifyField(Text(i)); }
  SourceLocation where() const { return {card_.file ? *card_.file : std::string(), card_.first_line}; }
  SourceLocation FieldWhere(int i) const;
  bool ok() const { return errors_ == 0; }
  void SetLabel(std::string label) { label_ = std::move(label); }

  int Int(int i, const char* field_name);
  int IntOr(int i, const char* field_name, int def);
  std::optional<int> OptInt(int i, const char* field_name);
  double Real(int i, const char* field_name);
  double RealOr(int i, const char* field_name, double def);
  std::optional<double> OptReal(int i, const char* field_name);
  /// Character field, upper case.
  std::string Str(int i, const char* field_name);
  std::string StrOr(int i, const char* field_name, const std::string& def);
  /// Component list: distinct digits 1-6 ("" when blank and not required); `allow_zero`
  /// accepts "0" (scalar points / grounded).
  std::string Components(int i, const char* field_name, bool required, bool allow_zero = false);
  /// Integer list from index `from` on, with "A THRU B" ranges expanded; blanks skipped.
  /// Stops (returning the index) at the first field that is neither an integer nor THRU when
  /// `stop_at_other`; otherwise such a field is an error. At most kMaxListIds ids: a longer
  /// list (e.g. "1 THRU 10000000") is one error naming the count, before anything is expanded.
  std::vector<int> IdList(int from, const char* field_name, bool stop_at_other = false,
                          int* stopped_at = nullptr);

  /// Error about field i (its text is quoted when not blank).
  void Error(int i, const char* field_name, const std::string& message);
  /// Error about the card as a whole.
  void CardError(const std::string& message);
  /// Warning about field i (i < 0: about the card).
  void Warning(int i, const char* field_name, const std::string& message);
  /// Flags every non-blank field at index >= n: "unexpected data: CARD has N fields".
  void NoMoreThan(int n);

 private:
  Diagnostic Base(int i, const char* field_name) const;
  void Report(Diagnostic d);
  void TypeError(int i, const char* field_name, const char* what);

  const RawCard& card_;
  DiagnosticList& diags_;
  std::string label_;
  long long id_ = 0;
  bool has_id_ = false;
  int errors_ = 0;
};

}  // namespace dlmf::bdf::detail
