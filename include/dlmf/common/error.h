// dlmf/common/error.h — the two failure channels of design.md §3.1.
//
// 1. Bad user input: dlmf::InputError, carrying one or more Diagnostics. Each diagnostic
//    renders as
//        file:line: error: CARD id field N (NAME) = 'text': what is wrong and what is expected
//    (parts that are unknown are left out). A reader collects all diagnostics of a deck in a
//    DiagnosticList and throws once at the end, so the user sees every error at once.
// 2. Internal invariants (bugs): DLMF_ASSERT(cond, msg) aborts with file and line, always on.
//
// Bounded and terminal-safe (docs/reliability.md): every rendered diagnostic escapes the bytes
// a terminal would act on (EscapeForTerminal), so a NUL, ESC or other control byte read from a
// deck can neither cut the report short nor drive the terminal; a DiagnosticList keeps the
// first kMaxReportedErrors errors (and as many warnings), counts the rest, and folds an
// identical repeat of a kept diagnostic into one line ("(reported N times)").
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace dlmf {

/// Where in an input file something happened, and what it was about.
struct SourceLocation {
  std::string file;  ///< path as given by the user (or including file)
  int line = 0;      ///< 1-based line of the card's first physical line holding the field
};

/// One message about user input.
struct Diagnostic {
  enum class Severity { kError, kWarning };
  Severity severity = Severity::kError;
  SourceLocation where;
  std::string card;        ///< card name, e.g. "CAERO1" (empty if not about a card)
  long long card_id = 0;   ///< the card's id field value, 0 = unknown/none
  bool has_card_id = false;
  int field = 0;           ///< 1-based Nastran field number (1 = card name), 0 = unknown
  std::string field_name;  ///< e.g. "NSPAN"
  std::string text;        ///< the raw text of the field
  bool has_text = false;
  std::string message;     ///< what is wrong and what is expected

  /// "file:line: error: CARD id field N (NAME) = 'text': message"
  std::string Format() const;
};

/// A diagnostic about one field of one card ("CARD id field N (NAME) = 'text': message");
/// an empty `text` is left out.
Diagnostic CardFieldError(const std::string& card, long long id, const SourceLocation& where,
                          int field, const std::string& name, const std::string& text,
                          const std::string& message);

/// Errors (and, separately, warnings) reported in full; further ones are counted and
/// summarised as "... and N more errors".
inline constexpr std::size_t kMaxReportedErrors = 100;

/// `s` with every byte a terminal would act on written as an escape: NUL and the other C0
/// controls, DEL, C1 controls (U+0080-U+009F), bidirectional overrides (U+202A-U+202E,
/// U+2066-U+2069) and bytes that are not valid UTF-8 become \xHH (\t, \r, \n for those;
/// a newline is kept as is when `keep_newlines`, for multi-line messages). Valid printable
/// UTF-8 (e.g. "—", "…") is kept.
std::string EscapeForTerminal(std::string_view s, bool keep_newlines = false);

/// Bad user input. what() is all diagnostics, one per line (at most kMaxReportedErrors of them,
/// then one "... and N more" line; the text is terminal-safe, see EscapeForTerminal).
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<Diagnostic> diagnostics);
  explicit InputError(const std::string& message);  // a diagnostic with only a message
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }
  /// The bare message of a single message-only error (no "error: " prefix), for nesting it
  /// into another message; what() otherwise.
  std::string reason() const;

 private:
  InputError(std::vector<Diagnostic> bounded, int);
  std::vector<Diagnostic> diagnostics_;
};

/// Accumulates diagnostics; ThrowIfErrors() throws one InputError with the errors.
/// Bounded: the first kMaxReportedErrors distinct errors and as many distinct warnings are
/// kept; an exact repeat of a kept one (same rendered line) only raises its repeat count;
/// anything beyond the cap is counted. ErrorCount() counts every error added (kept, repeated
/// or dropped), so "did this step add an error?" still works past the cap.
class DiagnosticList {
 public:
  void Add(Diagnostic d);
  void Error(const SourceLocation& where, const std::string& message);
  bool HasErrors() const { return error_count_ > 0; }
  std::size_t ErrorCount() const { return error_count_; }
  /// The kept diagnostics, in the order added (repeat counts not applied).
  const std::vector<Diagnostic>& items() const { return items_; }
  /// The kept warnings, a repeated one with "(reported N times)", then one summary warning
  /// when some were left out.
  std::vector<Diagnostic> Warnings() const;
  /// Throws one InputError with the kept errors (as Warnings() does for warnings) when any
  /// error was added.
  void ThrowIfErrors() const;

 private:
  std::vector<Diagnostic> Collect(Diagnostic::Severity severity) const;

  std::vector<Diagnostic> items_;
  std::vector<std::size_t> repeats_;                   ///< per kept item: extra identical adds
  std::unordered_map<std::string, std::size_t> index_;  ///< rendered line -> kept item
  std::size_t error_count_ = 0, kept_errors_ = 0, dropped_errors_ = 0;
  std::size_t warning_count_ = 0, kept_warnings_ = 0, dropped_warnings_ = 0;
};

[[noreturn]] void AssertionFailed(const char* file, int line, const char* cond,
                                  const std::string& message);

}  // namespace dlmf

/// Always-on internal invariant check (a failure is a bug, not bad input).
#define DLMF_ASSERT(cond, msg)                                         \
  do {                                                                 \
    if (!(cond)) ::dlmf::AssertionFailed(__FILE__, __LINE__, #cond, (msg)); \
  } while (0)
