// Physical lines -> logical cards (see detail_lexer.h; MSC Nastran QRG "Bulk Data Entry Format").
#include "detail_lexer.h"

#include <cctype>

#include "detail_field_parse.h"

namespace dlmf::bdf::detail {

std::string_view CleanLine(std::string_view raw, std::string& buffer) {
  std::size_t dollar = raw.find('$');
  if (dollar != std::string_view::npos) raw = raw.substr(0, dollar);
  if (raw.find('\t') != std::string_view::npos) {
    buffer.clear();
    for (char c : raw) {
      if (c == '\t') {
        buffer.append(8 - buffer.size() % 8, ' ');
      } else {
        buffer += c;
      }
    }
    raw = buffer;
  }
  std::size_t e = raw.size();
  while (e > 0 && (raw[e - 1] == ' ' || raw[e - 1] == '\r' || raw[e - 1] == '\n')) --e;
  return raw.substr(0, e);
}

namespace {

std::string_view Column(std::string_view line, std::size_t begin, std::size_t width) {
  if (begin >= line.size()) return {};
  return line.substr(begin, width);
}

bool ValidName(std::string_view name) {
  if (name.empty() || name.size() > 8) return false;
  if (!std::isalpha(static_cast<unsigned char>(name[0]))) return false;
  for (char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  return true;
}

std::string_view StripMarker(std::string_view m) {
  if (!m.empty() && (m[0] == '+' || m[0] == '*')) m.remove_prefix(1);
  return Trim(m);
}

bool LooksNumeric(std::string_view t) {
  FieldKind k = ClassifyField(t);
  return k == FieldKind::kInteger || k == FieldKind::kReal;
}

}  // namespace

void CardAssembler::Warn(const std::string* file, int line, std::string message) {
  Diagnostic d;
  d.severity = Diagnostic::Severity::kWarning;
  d.where = {file ? *file : std::string(), line};
  d.message = std::move(message);
  diags_.Add(std::move(d));
}

void CardAssembler::Place(const std::vector<std::string_view>& data, bool large, int line_no) {
  RawCard& card = cards_.back();
  bool second_half = large && (next_ - 1) % 8 == 4;
  if (!large && (next_ - 1) % 8 != 0) next_ += 8 - (next_ - 1) % 8;  // small after a half line
  std::size_t first = next_;
  std::size_t count = large ? 4 : 8;
  if (card.fields.size() < first + count) card.fields.resize(first + count);
  for (std::size_t j = 0; j < count; ++j) {
    RawField& f = card.fields[first + j];
    f.text = j < data.size() ? std::string(Trim(data[j])) : std::string();
    f.line = line_no;
    f.pos = static_cast<int>(j) + (second_half ? 6 : 2);
  }
  next_ = first + count;
  card.last_line = line_no;
}

void CardAssembler::AddLine(std::string_view line, const std::string* file, int line_no) {
  // DEQATN (MSC QRG): fields 3-9 of the first line and 2-9 of its continuations are one
  // equation text in which commas and parentheses are not field separators. The card is kept
  // by name and lines only (SOL 145 does not evaluate design equations).
  const bool starts_card = !line.empty() && line[0] != ' ' && line[0] != '+' && line[0] != '*' &&
                           line[0] != ',';
  if (open_equation_ && !starts_card) {
    cards_.back().last_line = line_no;
    return;
  }
  open_equation_ = false;
  if (starts_card && line.size() >= 6 && Upper(line.substr(0, 6)) == "DEQATN" &&
      (line.size() == 6 || line[6] == ' ' || line[6] == ',' || line[6] == '*')) {
    if (open_ && open_bad_ && !cards_.empty() && cards_.back().name.empty()) cards_.pop_back();
    cards_.emplace_back();
    RawCard& c = cards_.back();
    c.file = file;
    c.first_line = c.last_line = line_no;
    c.name = "DEQATN";
    c.fields.resize(1);
    c.fields[0] = RawField{"DEQATN", line_no, 1};
    open_ = true;
    open_bad_ = false;
    open_equation_ = true;
    marker_.clear();
    return;
  }
  std::vector<std::string_view> data;
  std::string_view first, marker;
  bool large = false;
  bool too_many = false;
  Diagnostic too_many_diag;
  if (line.find(',') != std::string_view::npos) {
    std::vector<std::string_view> parts;
    std::size_t start = 0;
    while (true) {
      std::size_t comma = line.find(',', start);
      parts.push_back(line.substr(start, comma == std::string_view::npos ? line.size() - start
                                                                          : comma - start));
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    first = Trim(parts[0]);
    large = (!first.empty() && (first.back() == '*' || first.front() == '*'));
    std::size_t max_fields = large ? 6 : 10;
    if (parts.size() > max_fields) {
      Diagnostic d;
      d.where = {file ? *file : std::string(), line_no};
      d.field = static_cast<int>(max_fields) + 1;
      d.text = std::string(Trim(parts[max_fields]));
      d.has_text = !d.text.empty();
      d.message = "too many fields on a free-field line: " + std::to_string(parts.size()) +
                  " fields, at most " + std::to_string(max_fields) +
                  (large ? " (name, 4 data fields, continuation marker)"
                         : " (name, 8 data fields, continuation marker)");
      too_many_diag = std::move(d);
      too_many = true;  // the card is not read: fields would be lost
    }
    for (std::size_t j = 1; j < parts.size() && j < max_fields - 1; ++j) data.push_back(parts[j]);
    if (parts.size() >= max_fields) marker = Trim(parts[max_fields - 1]);
  } else {
    first = Trim(Column(line, 0, 8));
    large = (!first.empty() && (first.back() == '*' || first.front() == '*'));
    if (large) {
      for (std::size_t j = 0; j < 4; ++j) data.push_back(Column(line, 8 + 16 * j, 16));
    } else {
      for (std::size_t j = 0; j < 8; ++j) data.push_back(Column(line, 8 + 8 * j, 8));
    }
    marker = Trim(Column(line, 72, 8));
  }

  bool continuation = first.empty() || first.front() == '+' || first.front() == '*';
  if (too_many) {
    if (!continuation) {
      std::string n = Upper(first);
      if (!n.empty() && n.back() == '*') n.pop_back();
      if (ValidName(n)) too_many_diag.card = n;
    } else if (open_ && !open_bad_) {
      too_many_diag.card = cards_.back().name;
    }
    diags_.Add(std::move(too_many_diag));
  }
  if (continuation) {
    if (!open_) {
      Diagnostic d;
      d.where = {file ? *file : std::string(), line_no};
      d.field = 1;
      d.text = std::string(first);
      d.has_text = !first.empty();
      d.message = "continuation line with no card before it: a continuation must follow the "
                  "card it continues";
      diags_.Add(std::move(d));
      open_ = true;
      open_bad_ = true;
      cards_.emplace_back();  // placeholder swallowing further continuations
      cards_.back().file = file;
      cards_.back().first_line = line_no;
      cards_.back().name.clear();
      marker_ = std::string(marker);
      return;
    }
    if (open_bad_) {
      marker_ = std::string(marker);
      return;
    }
    std::string_view a = StripMarker(marker_), b = StripMarker(first);
    if (!a.empty() && !b.empty() && a != b) {
      const RawCard& c = cards_.back();
      Warn(file, line_no,
           "continuation marker '" + std::string(first) + "' does not match '" + marker_ +
               "' in field 10 of the line before; read as a continuation of the " + c.name +
               " card of line " + std::to_string(c.first_line));
    }
  } else {
    if (open_ && open_bad_ && !cards_.empty() && cards_.back().name.empty()) cards_.pop_back();
    std::string name = Upper(first);
    if (!name.empty() && name.back() == '*') name.pop_back();
    cards_.emplace_back();
    RawCard& c = cards_.back();
    c.file = file;
    c.first_line = c.last_line = line_no;
    open_ = true;
    open_bad_ = false;
    next_ = 1;
    if (!ValidName(name)) {
      Diagnostic d;
      d.where = {file ? *file : std::string(), line_no};
      d.field = 1;
      d.text = std::string(first);
      d.has_text = true;
      d.message = "not a bulk data card name: expected a name of up to 8 letters and digits "
                  "starting with a letter";
      diags_.Add(std::move(d));
      open_bad_ = true;
      c.name.clear();
      marker_ = std::string(marker);
      return;
    }
    c.name = std::move(name);
    c.fields.resize(1);
    c.fields[0] = RawField{std::string(first), line_no, 1};
  }
  if (!marker.empty() && LooksNumeric(marker)) {
    Warn(file, line_no,
         "field 10 holds '" + std::string(marker) +
             "', which is read as a continuation marker, not as data");
  }
  Place(data, large, line_no);
  marker_ = std::string(marker);
  if (too_many) {
    open_bad_ = true;
    cards_.back().name.clear();
  }
}

void CardAssembler::Finish() {
  if (open_ && open_bad_ && !cards_.empty() && cards_.back().name.empty()) cards_.pop_back();
  // Drop trailing blank fields of every card (keeps size() meaningful for "too many fields").
  open_ = false;
  open_bad_ = false;
  open_equation_ = false;
}

}  // namespace dlmf::bdf::detail
