// Field value rules (see detail_field_parse.h; MSC Nastran QRG, "Bulk Data Entry Format").
#include "detail_field_parse.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace dlmf::bdf::detail {

std::string_view Trim(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && (s[b] == ' ' || s[b] == '\t' || s[b] == '\r' || s[b] == '\n')) ++b;
  while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t' || s[e - 1] == '\r' || s[e - 1] == '\n')) --e;
  return s.substr(b, e - b);
}

std::string Upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

namespace {

bool IsDigit(char c) { return c >= '0' && c <= '9'; }

/// Rewrites a Nastran real into C syntax ("7.175-2" -> "7.175E-2", "1.0D-3" -> "1.0E-3").
/// Returns false when `t` is not a Nastran real.
bool NormaliseReal(std::string_view t, std::string& out) {
  out.clear();
  std::size_t i = 0, n = t.size();
  if (n == 0) return false;
  if (t[i] == '+' || t[i] == '-') out += t[i++];
  std::size_t mant_digits = 0;
  bool dot = false;
  while (i < n && (IsDigit(t[i]) || t[i] == '.')) {
    if (t[i] == '.') {
      if (dot) return false;
      dot = true;
    } else {
      ++mant_digits;
    }
    out += t[i++];
  }
  if (mant_digits == 0) return false;
  if (i == n) return dot;  // "7." is real, "7" is an integer
  char c = t[i];
  if (c == 'E' || c == 'e' || c == 'D' || c == 'd') {
    ++i;
  } else if (c == '+' || c == '-') {
    if (!dot) return false;  // "1-5": no decimal point, not a real
  } else {
    return false;
  }
  out += 'E';
  if (i < n && (t[i] == '+' || t[i] == '-')) out += t[i++];
  std::size_t exp_digits = 0;
  while (i < n && IsDigit(t[i])) {
    out += t[i++];
    ++exp_digits;
  }
  return exp_digits > 0 && i == n;
}

bool IsInteger(std::string_view t) {
  std::size_t i = 0;
  if (!t.empty() && (t[0] == '+' || t[0] == '-')) i = 1;
  if (i == t.size()) return false;
  for (; i < t.size(); ++i)
    if (!IsDigit(t[i])) return false;
  return true;
}

bool IsString(std::string_view t) {
  if (t.empty() || !std::isalpha(static_cast<unsigned char>(t[0]))) return false;
  for (char c : t)
    if (c == ' ' || c == ',' || static_cast<unsigned char>(c) < 32) return false;
  return true;
}

}  // namespace

FieldKind ClassifyField(std::string_view text) {
  std::string_view t = Trim(text);
  if (t.empty()) return FieldKind::kBlank;
  if (IsInteger(t)) return FieldKind::kInteger;
  std::string tmp;
  if (NormaliseReal(t, tmp)) return FieldKind::kReal;
  if (IsString(t)) return FieldKind::kString;
  return FieldKind::kBad;
}

std::optional<long long> ParseInteger(std::string_view text) {
  std::string_view t = Trim(text);
  if (!IsInteger(t)) return std::nullopt;
  std::string s(t);
  errno = 0;
  char* end = nullptr;
  long long v = std::strtoll(s.c_str(), &end, 10);
  if (errno == ERANGE) return std::nullopt;
  return v;
}

// Out of double's range either way is refused: a literal beyond ±1.8e308 (overflow to
// infinity) and a nonzero literal whose magnitude is below 2.2e-308, the smallest normal double
// (underflow to zero, as "1.e-3205470", or to a subnormal number with fewer significant bits).
// No deck value has such a magnitude; reading it as 0.0 would silently change the input.
std::optional<double> ParseReal(std::string_view text) {
  std::string_view t = Trim(text);
  std::string s;
  if (!NormaliseReal(t, s)) return std::nullopt;
  char* end = nullptr;
  double v = std::strtod(s.c_str(), &end);
  if (!std::isfinite(v)) return std::nullopt;
  if (std::abs(v) < std::numeric_limits<double>::min()) {
    const std::size_t e = s.find('E');
    const std::string_view mantissa = std::string_view(s).substr(0, e);
    if (mantissa.find_first_of("123456789") != std::string_view::npos) return std::nullopt;
  }
  return v;
}

}  // namespace dlmf::bdf::detail
