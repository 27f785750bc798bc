// Typed field access with diagnostics (see detail_card_view.h).
#include "detail_card_view.h"

#include <algorithm>

namespace dlmf::bdf::detail {

namespace {
const std::string& EmptyString() {
  static const std::string kEmpty;
  return kEmpty;
}

/// For a real literal that ParseReal refused although it has a real's form: whether it is too
/// small (true) or too large (false), from its decimal exponent (leading digits + exponent).
bool UnderflowsDouble(std::string_view text) {
  const std::string_view t = Trim(text);
  std::size_t i = 0;
  if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
  long long int_digits = 0, lead_zeros = 0;
  bool seen_nonzero = false, dot = false;
  for (; i < t.size() && ((t[i] >= '0' && t[i] <= '9') || t[i] == '.'); ++i) {
    if (t[i] == '.') { dot = true; continue; }
    if (!dot) {
      if (t[i] != '0' || seen_nonzero) ++int_digits, seen_nonzero = true;
    } else if (!seen_nonzero) {
      if (t[i] == '0') ++lead_zeros; else seen_nonzero = true;
    }
  }
  if (i < t.size() && (t[i] == 'E' || t[i] == 'e' || t[i] == 'D' || t[i] == 'd')) ++i;
  bool negative = false;
  if (i < t.size() && (t[i] == '+' || t[i] == '-')) negative = t[i++] == '-';
  long long exponent = 0;
  for (; i < t.size() && t[i] >= '0' && t[i] <= '9'; ++i)
    exponent = std::min<long long>(exponent * 10 + (t[i] - '0'), 1000000000LL);
  const long long mantissa_exp = int_digits > 0 ? int_digits - 1 : -(lead_zeros + 1);
  return mantissa_exp + (negative ? -exponent : exponent) < 0;
}
}  // namespace

CardView::CardView(const RawCard& card, DiagnosticList& diagnostics, bool numeric_id)
    : card_(card), diags_(diagnostics), label_(card.name) {
  if (numeric_id && card_.fields.size() > 1) {
    if (auto v = ParseInteger(card_.fields[1].text)) {
      id_ = *v;
      has_id_ = true;
    }
  }
}

int CardView::used() const {
  int n = size();
  while (n > 1 && card_.fields[n - 1].text.empty()) --n;
  return n;
}

const std::string& CardView::Text(int i) const {
  if (i < 0 || i >= size()) return EmptyString();
  return card_.fields[i].text;
}

SourceLocation CardView::FieldWhere(int i) const {
  SourceLocation w = where();
  if (i >= 0 && i < size()) {
    w.line = card_.fields[i].line;
  } else {
    w.line = card_.last_line;
  }
  return w;
}

Diagnostic CardView::Base(int i, const char* field_name) const {
  Diagnostic d;
  d.where = FieldWhere(i);
  d.card = label_;
  d.card_id = id_;
  d.has_card_id = has_id_ && label_ == card_.name;
  if (i >= 0) {
    if (i < size()) {
      d.field = card_.fields[i].pos;
    } else {
      d.field = i == 0 ? 1 : (i - 1) % 8 + 2;
    }
    if (field_name) d.field_name = field_name;
    d.text = Text(i);
    d.has_text = !d.text.empty();
  }
  return d;
}

void CardView::Report(Diagnostic d) {
  if (d.severity == Diagnostic::Severity::kError) ++errors_;
  diags_.Add(std::move(d));
}

void CardView::Error(int i, const char* field_name, const std::string& message) {
  Diagnostic d = Base(i, field_name);
  d.message = message;
  Report(std::move(d));
}

void CardView::CardError(const std::string& message) { Error(-1, nullptr, message); }

void CardView::Warning(int i, const char* field_name, const std::string& message) {
  Diagnostic d = Base(i, field_name);
  d.severity = Diagnostic::Severity::kWarning;
  d.message = message;
  Report(std::move(d));
}

void CardView::TypeError(int i, const char* field_name, const char* what) {
  if (Blank(i)) {
    Error(i, field_name,
          std::string(i < size() ? "required field is blank; expected " : "required field is missing; expected ") + what);
  } else {
    Error(i, field_name, std::string("expected ") + what);
  }
}

void CardView::NoMoreThan(int n) {
  for (int i = n; i < size(); ++i) {
    if (!Blank(i)) {
      Error(i, nullptr,
            "unexpected data: " + card_.name + " has " + std::to_string(n - 1) + " data fields");
      return;  // one message per card is enough
    }
  }
}

int CardView::Int(int i, const char* field_name) {
  auto v = ParseInteger(Text(i));
  if (!v || *v > 2147483647LL || *v < -2147483647LL) {
    TypeError(i, field_name, "an integer");
    return 0;
  }
  return static_cast<int>(*v);
}

int CardView::IntOr(int i, const char* field_name, int def) {
  if (Blank(i)) return def;
  return Int(i, field_name);
}

std::optional<int> CardView::OptInt(int i, const char* field_name) {
  if (Blank(i)) return std::nullopt;
  return Int(i, field_name);
}

double CardView::Real(int i, const char* field_name) {
  const std::string& t = Text(i);
  auto v = ParseReal(t);
  if (!v) {
    if (ParseInteger(t)) {
      Error(i, field_name, "expected a real number, got an integer (write '" + t + ".')");
    } else if (ClassifyField(t) == FieldKind::kReal) {
      Error(i, field_name,
            UnderflowsDouble(t)
                ? "real number out of range: its magnitude is below 2.2e-308, the smallest "
                  "normal double, and it is not zero (it would be read as 0.0 or lose "
                  "precision); expected 0.0 or a value of magnitude 2.2e-308 ... 1.8e308"
                : "real number out of range: its magnitude is above 1.8e308, the largest "
                  "double; expected a value of magnitude 2.2e-308 ... 1.8e308");
    } else {
      TypeError(i, field_name, "a real number");
    }
    return 0.0;
  }
  return *v;
}

double CardView::RealOr(int i, const char* field_name, double def) {
  if (Blank(i)) return def;
  return Real(i, field_name);
}

std::optional<double> CardView::OptReal(int i, const char* field_name) {
  if (Blank(i)) return std::nullopt;
  return Real(i, field_name);
}

std::string CardView::Str(int i, const char* field_name) {
  if (Kind(i) != FieldKind::kString) {
    TypeError(i, field_name, "a name (starting with a letter)");
    return {};
  }
  return Upper(Text(i));
}

std::string CardView::StrOr(int i, const char* field_name, const std::string& def) {
  if (Blank(i)) return def;
  return Str(i, field_name);
}

std::string CardView::Components(int i, const char* field_name, bool required, bool allow_zero) {
  const std::string& t = Text(i);
  if (t.empty()) {
    if (required) TypeError(i, field_name, "component numbers (digits 1-6)");
    return {};
  }
  if (allow_zero && t == "0") return "0";
  bool ok = ParseInteger(t).has_value() && t[0] != '-' && t[0] != '+';
  std::string seen;
  if (ok) {
    for (char c : t) {
      if (c < '1' || c > '6' || seen.find(c) != std::string::npos) {
        ok = false;
        break;
      }
      seen += c;
    }
  }
  if (!ok) {
    Error(i, field_name,
          allow_zero ? "expected component numbers: distinct digits 1-6, or 0"
                     : "expected component numbers: distinct digits 1-6");
    return {};
  }
  std::sort(seen.begin(), seen.end());
  return seen;
}

std::vector<int> CardView::IdList(int from, const char* field_name, bool stop_at_other,
                                  int* stopped_at) {
  std::vector<int> out;
  int n = size();
  int i = from;
  bool capped = false;  // one error per card for an over-long list
  auto too_many = [&](int field, long long count) {
    if (!capped)
      Error(field, field_name,
            "the list would hold " + std::to_string(count) + " ids; a list (with its THRU ranges "
            "expanded) may hold at most " + std::to_string(kMaxListIds) + " ids (each id is "
            "stored and checked; a longer list would take gigabytes and minutes): split it or "
            "list only the ids that exist");
    capped = true;
  };
  for (; i < n; ++i) {
    if (Blank(i)) continue;
    FieldKind k = Kind(i);
    if (k == FieldKind::kInteger) {
      if (static_cast<long long>(out.size()) >= kMaxListIds) {
        too_many(i, static_cast<long long>(out.size()) + 1);
        continue;
      }
      out.push_back(Int(i, field_name));
      continue;
    }
    if (k == FieldKind::kString && Upper(Text(i)) == "THRU") {
      if (out.empty() || i + 1 >= n || Kind(i + 1) != FieldKind::kInteger) {
        Error(i, field_name, "THRU needs an integer before and after it");
        continue;
      }
      int lo = out.back();
      int hi = Int(i + 1, "THRU upper bound");
      if (hi < lo) {
        Error(i + 1, "THRU upper bound",
              "THRU range is reversed (" + std::to_string(lo) + " THRU " + std::to_string(hi) +
                  "); expected an upper bound >= " + std::to_string(lo));
      } else if (static_cast<long long>(out.size()) + (static_cast<long long>(hi) - lo) > kMaxListIds) {
        too_many(i + 1, static_cast<long long>(out.size()) + (static_cast<long long>(hi) - lo));
      } else {
        for (long long v = static_cast<long long>(lo) + 1; v <= hi; ++v)
          out.push_back(static_cast<int>(v));
      }
      ++i;
      continue;
    }
    if (stop_at_other) break;
    Error(i, field_name, "expected an integer id or THRU");
  }
  if (stopped_at) *stopped_at = i;
  return out;
}

}  // namespace dlmf::bdf::detail
