// Implementation of dlmf/common/error.h.
#include "dlmf/common/error.h"

#include <cstdio>
#include <cstdlib>

namespace dlmf {

namespace {

void AppendHex(std::string& out, unsigned char c) {
  static const char* kHex = "0123456789abcdef";
  out += "\\x";
  out += kHex[c >> 4];
  out += kHex[c & 15];
}

/// Length of the valid UTF-8 sequence starting at s[i] and its code point; 0 when invalid
/// (overlong forms, surrogates and code points above U+10FFFF count as invalid).
std::size_t Utf8Sequence(std::string_view s, std::size_t i, char32_t* cp) {
  const auto b0 = static_cast<unsigned char>(s[i]);
  std::size_t len = 0;
  char32_t v = 0, min = 0;
  if (b0 >= 0xC2 && b0 <= 0xDF) len = 2, v = b0 & 0x1F, min = 0x80;
  else if (b0 >= 0xE0 && b0 <= 0xEF) len = 3, v = b0 & 0x0F, min = 0x800;
  else if (b0 >= 0xF0 && b0 <= 0xF4) len = 4, v = b0 & 0x07, min = 0x10000;
  else return 0;
  if (i + len > s.size()) return 0;
  for (std::size_t k = 1; k < len; ++k) {
    const auto b = static_cast<unsigned char>(s[i + k]);
    if ((b & 0xC0) != 0x80) return 0;
    v = (v << 6) | (b & 0x3F);
  }
  if (v < min || v > 0x10FFFF || (v >= 0xD800 && v <= 0xDFFF)) return 0;
  *cp = v;
  return len;
}

bool Harmful(char32_t cp) {
  return (cp >= 0x80 && cp <= 0x9F) ||      // C1 controls (CSI = U+009B)
         (cp >= 0x202A && cp <= 0x202E) ||  // bidirectional embeddings / overrides
         (cp >= 0x2066 && cp <= 0x2069);    // bidirectional isolates
}

}  // namespace

std::string EscapeForTerminal(std::string_view s, bool keep_newlines) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) {
      if (c == '\n' && keep_newlines) out += '\n';
      else if (c == '\n') out += "\\n";
      else if (c == '\t') out += "\\t";
      else if (c == '\r') out += "\\r";
      else if (c < 0x20 || c == 0x7F) AppendHex(out, c);
      else out += static_cast<char>(c);
      ++i;
      continue;
    }
    char32_t cp = 0;
    const std::size_t len = Utf8Sequence(s, i, &cp);
    if (len == 0 || Harmful(cp)) {
      const std::size_t n = len == 0 ? 1 : len;
      for (std::size_t k = 0; k < n; ++k) AppendHex(out, static_cast<unsigned char>(s[i + k]));
      i += n;
      continue;
    }
    out.append(s.substr(i, len));
    i += len;
  }
  return out;
}

std::string Diagnostic::Format() const {
  std::string out;
  if (!where.file.empty()) {
    out += EscapeForTerminal(where.file);
    if (where.line > 0) out += ":" + std::to_string(where.line);
    out += ": ";
  }
  out += severity == Severity::kError ? "error: " : "warning: ";
  std::string subject;
  if (!card.empty()) {
    subject += EscapeForTerminal(card);
    if (has_card_id) subject += " " + std::to_string(card_id);
  }
  if (field > 0) {
    if (!subject.empty()) subject += " ";
    subject += "field " + std::to_string(field);
    if (!field_name.empty()) subject += " (" + EscapeForTerminal(field_name) + ")";
  } else if (!field_name.empty()) {
    if (!subject.empty()) subject += " ";
    subject += EscapeForTerminal(field_name);
  }
  if (has_text) subject += " = '" + EscapeForTerminal(text) + "'";
  if (!subject.empty()) out += subject + ": ";
  out += EscapeForTerminal(message, true);
  return out;
}

Diagnostic CardFieldError(const std::string& card, long long id, const SourceLocation& where,
                          int field, const std::string& name, const std::string& text,
                          const std::string& message) {
  Diagnostic d;
  d.where = where;
  d.card = card;
  d.card_id = id;
  d.has_card_id = true;
  d.field = field;
  d.field_name = name;
  d.text = text;
  d.has_text = !text.empty();
  d.message = message;
  return d;
}

namespace {
Diagnostic MessageOnly(const std::string& message) {
  Diagnostic d;
  d.message = message;
  return d;
}
Diagnostic MoreSummary(Diagnostic::Severity severity, std::size_t more) {
  Diagnostic d;
  d.severity = severity;
  const bool error = severity == Diagnostic::Severity::kError;
  d.message = "... and " + std::to_string(more) + " more " + (error ? "error" : "warning") +
              (more == 1 ? "" : "s") + " (the first " + std::to_string(kMaxReportedErrors) +
              " are shown)";
  return d;
}
// At most kMaxReportedErrors diagnostics and a summary line are kept: a list that already
// ends in DiagnosticList's summary (kMax + 1 items) is kept whole.
std::vector<Diagnostic> Bounded(std::vector<Diagnostic> ds) {
  if (ds.size() <= kMaxReportedErrors + 1) return ds;
  const std::size_t more = ds.size() - kMaxReportedErrors;
  ds.resize(kMaxReportedErrors);
  ds.push_back(MoreSummary(Diagnostic::Severity::kError, more));
  return ds;
}
std::string JoinDiagnostics(const std::vector<Diagnostic>& ds) {
  std::string s;
  for (const auto& d : ds) {
    if (!s.empty()) s += "\n";
    s += d.Format();
  }
  return s;
}
}  // namespace

InputError::InputError(std::vector<Diagnostic> diagnostics)
    : InputError(Bounded(std::move(diagnostics)), 0) {}

InputError::InputError(std::vector<Diagnostic> bounded, int)
    : std::runtime_error(JoinDiagnostics(bounded)), diagnostics_(std::move(bounded)) {}

// A message that already names its place ("file:line: error: ...") is kept verbatim (made
// terminal-safe).
InputError::InputError(const std::string& message)
    : std::runtime_error(message.find("error:") != std::string::npos
                             ? EscapeForTerminal(message, true)
                             : MessageOnly(message).Format()),
      diagnostics_{MessageOnly(message)} {}

std::string InputError::reason() const {
  if (diagnostics_.size() == 1 && diagnostics_[0].where.file.empty() &&
      diagnostics_[0].card.empty() && diagnostics_[0].field == 0)
    return EscapeForTerminal(diagnostics_[0].message, true);
  return what();
}

void DiagnosticList::Add(Diagnostic d) {
  const bool error = d.severity == Diagnostic::Severity::kError;
  std::size_t& count = error ? error_count_ : warning_count_;
  std::size_t& kept = error ? kept_errors_ : kept_warnings_;
  std::size_t& dropped = error ? dropped_errors_ : dropped_warnings_;
  ++count;
  if (kept >= kMaxReportedErrors) {  // past the cap: counted only, nothing rendered or stored
    ++dropped;
    return;
  }
  std::string key = d.Format();
  auto it = index_.find(key);
  if (it != index_.end()) {
    ++repeats_[it->second];
    return;
  }
  index_.emplace(std::move(key), items_.size());
  items_.push_back(std::move(d));
  repeats_.push_back(0);
  ++kept;
}

void DiagnosticList::Error(const SourceLocation& where, const std::string& message) {
  Diagnostic d;
  d.where = where;
  d.message = message;
  Add(std::move(d));
}

std::vector<Diagnostic> DiagnosticList::Collect(Diagnostic::Severity severity) const {
  std::vector<Diagnostic> out;
  for (std::size_t i = 0; i < items_.size(); ++i) {
    if (items_[i].severity != severity) continue;
    out.push_back(items_[i]);
    if (repeats_[i] > 0)
      out.back().message += " (reported " + std::to_string(repeats_[i] + 1) + " times)";
  }
  const std::size_t dropped =
      severity == Diagnostic::Severity::kError ? dropped_errors_ : dropped_warnings_;
  if (dropped > 0) out.push_back(MoreSummary(severity, dropped));
  return out;
}

std::vector<Diagnostic> DiagnosticList::Warnings() const {
  return Collect(Diagnostic::Severity::kWarning);
}

void DiagnosticList::ThrowIfErrors() const {
  if (error_count_ > 0) throw InputError(Collect(Diagnostic::Severity::kError));
}

void AssertionFailed(const char* file, int line, const char* cond, const std::string& message) {
  std::fprintf(stderr, "%s:%d: internal error: assertion '%s' failed: %s\n", file, line, cond,
               EscapeForTerminal(message, true).c_str());
  std::abort();
}

}  // namespace dlmf
