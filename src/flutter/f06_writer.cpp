// F06 writer (f06_writer.h).
#include "dlmf/flutter/f06_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <sstream>

#include <fmt/format.h>

#include "detail_error.h"
#include "dlmf/common/atomic_file.h"

namespace dlmf::flutter {

namespace {

constexpr const char* kMonths[12] = {"JANUARY", "FEBRUARY", "MARCH",     "APRIL",   "MAY",      "JUNE",
                                     "JULY",    "AUGUST",   "SEPTEMBER", "OCTOBER", "NOVEMBER", "DECEMBER"};

// Civil date of a day count since 1970-01-01 (proleptic Gregorian; H. Hinnant's
// civil_from_days, http://howardhinnant.github.io/date_algorithms.html).
void CivilFromDays(std::int64_t z, int* y, int* m, int* d) {
  z += 719468;
  const std::int64_t era = (z >= 0 ? z : z - 146096) / 146097;
  const std::int64_t doe = z - era * 146097;
  const std::int64_t yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const std::int64_t doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const std::int64_t mp = (5 * doy + 2) / 153;
  *d = static_cast<int>(doy - (153 * mp + 2) / 5 + 1);
  *m = static_cast<int>(mp < 10 ? mp + 3 : mp - 9);
  *y = static_cast<int>(yoe + era * 400 + (*m <= 2 ? 1 : 0));
}

std::string E14(double v) {
  if (v == 0.0) v = 0.0;  // no "-0.0000000E+00"
  return fmt::format("{:14.7E}", v);
}

// Splits `text` into lines of at most `width` characters at blanks (a longer word is cut).
std::vector<std::string> Wrap(const std::string& text, std::size_t width) {
  std::vector<std::string> out;
  std::istringstream paragraphs(text);
  for (std::string para; std::getline(paragraphs, para);) {
    if (!para.empty() && para.back() == '\r') para.pop_back();
    std::istringstream words(para);
    std::string line;
    for (std::string w; words >> w;) {
      while (w.size() > width) {
        if (!line.empty()) {
          out.push_back(line);
          line.clear();
        }
        out.push_back(w.substr(0, width));
        w.erase(0, width);
      }
      if (line.empty()) {
        line = w;
      } else if (line.size() + 1 + w.size() <= width) {
        line += ' ' + w;
      } else {
        out.push_back(std::move(line));
        line = w;
      }
    }
    if (!line.empty()) out.push_back(std::move(line));
  }
  if (out.empty()) out.emplace_back();
  return out;
}

}  // namespace

void F06WriterOptions::validate() const {
  if (title.size() > 69) detail::BadField("F06WriterOptions.title", title, "at most 69 characters");
  if (date.size() > 19) detail::BadField("F06WriterOptions.date", date, "at most 19 characters");
  if (program.size() > 20) detail::BadField("F06WriterOptions.program", program, "at most 20 characters");
  for (const auto& [name, value] : {std::pair<const char*, const std::string*>{"configuration", &configuration},
                                    {"xy_symmetry", &xy_symmetry},
                                    {"xz_symmetry", &xz_symmetry}})
    if (value->empty() || value->find_first_of(" \t\n") != std::string::npos)
      detail::BadField(std::string("F06WriterOptions.") + name, *value, "one word (readers take it as one token)");
  if (rows_per_page < 1)
    detail::BadField("F06WriterOptions.rows_per_page", std::to_string(rows_per_page), "must be >= 1");
  if (!(rhoref > 0.0)) detail::BadField("F06WriterOptions.rhoref", detail::Num(rhoref), "must be > 0");
  if (first_page < 1) detail::BadField("F06WriterOptions.first_page", std::to_string(first_page), "must be >= 1");
}

std::string F06Date(int year, int month, int day) {
  if (month < 1 || month > 12) detail::BadField("F06Date month", std::to_string(month), "must be 1..12");
  if (day < 1 || day > 31) detail::BadField("F06Date day", std::to_string(day), "must be 1..31");
  if (year < 0 || year > 9999) detail::BadField("F06Date year", std::to_string(year), "must be 0..9999");
  return fmt::format("{:>9}{:4d}, {:4d}", kMonths[month - 1], day, year);
}

std::optional<std::string> F06DateFromEpoch(std::int64_t seconds) {
  // 253402300800 s = 10000-01-01T00:00:00Z.
  if (seconds < 0 || seconds >= 253402300800LL) return std::nullopt;
  int y, m, d;
  CivilFromDays(seconds / 86400, &y, &m, &d);
  return F06Date(y, m, d);
}

std::string F06RunDate(std::string* problem) {
  if (problem) problem->clear();
  if (const char* env = std::getenv("SOURCE_DATE_EPOCH")) {
    const std::string s = env;
    const bool digits = !s.empty() && s.size() <= 18 &&
                        std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
    if (digits)
      if (auto d = F06DateFromEpoch(std::stoll(s))) return *d;
    if (problem)
      *problem = fmt::format("SOURCE_DATE_EPOCH = '{}' is not a whole number of seconds since "
                             "1970-01-01 UTC before the year 10000; the page headers carry "
                             "today's date instead",
                             s);
  }
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  return F06Date(local.tm_year + 1900, local.tm_mon + 1, local.tm_mday);
}

std::string FormatF06PageHeader(const F06WriterOptions& o, int page, const std::string& label, int subcase) {
  const std::string date = o.date.empty() ? F06RunDate() : o.date;
  std::string s = fmt::format("1    {:<69}{:>19}  {:<20}   PAGE{:6d}\n", o.title, date, o.program, page);
  s += o.subtitle.empty() ? "\n" : "      " + o.subtitle + "\n";
  if (subcase > 0) {
    s += fmt::format("0     {:<103}SUBCASE {}\n", label, subcase);
  } else {
    std::string l = "0     " + label;
    while (l.size() > 1 && l.back() == ' ') l.pop_back();
    s += l + "\n";
  }
  return s;
}

std::string F06EndOfJob() { return "1" + std::string(40, ' ') + "* * * END OF JOB * * *\n"; }

std::string FormatF06Row(const std::vector<double>& values) {
  std::string s = fmt::format("      {:8.4f}     ", values.empty() ? 0.0 : values[0]);
  for (std::size_t i = 1; i < values.size(); ++i) {
    s += " " + E14(values[i]);
    if (i + 1 < values.size()) s += "   ";
  }
  return s;
}

std::string FormatFlutterSummary(const FlutterResult& result, const F06WriterOptions& o_in, int* page) {
  o_in.validate();
  F06WriterOptions o = o_in;
  if (o.date.empty()) o.date = F06RunDate();  // one date for every page of the block
  int local_page = o.first_page;
  int& pg = page ? *page : local_page;
  const bool pknl = result.method == FlutterMethod::kPknl;
  const std::string method = ToString(result.method);
  std::string out;
  int point_offset = 0;
  for (const FlutterSweep& sw : result.sweeps) {
    for (const RootCurve& c : sw.roots) {
      const int point = point_offset + c.point;
      std::size_t i = 0;
      do {
        out += FormatF06PageHeader(o, pg++, method + " METHOD", result.case_id);
        out += fmt::format("0{:55}FLUTTER  SUMMARY\n", "");
        out += fmt::format("{:25}CONFIGURATION = {}     XY-SYMMETRY = {}     XZ-SYMMETRY = {}\n", "",
                           o.configuration, o.xy_symmetry, o.xz_symmetry);
        if (pknl) {
          out += fmt::format("       POINT ={:5d}{:71}METHOD = {}\n", point, "", method);
        } else {
          out += fmt::format("       POINT ={:5d}     MACH NUMBER ={:8.4f}     DENSITY RATIO ={:12.4E}     METHOD = {:<4}\n",
                             point, sw.mach, sw.density_ratio, method);
        }
        out += "\n\n";
        if (pknl)
          out += "       KFREQ            1./KFREQ          DENSITY          MACH NO.          VELOCITY"
                 "           DAMPING          FREQUENCY            COMPLEX   EIGENVALUE\n";
        else
          out += "       KFREQ            1./KFREQ         VELOCITY            DAMPING         FREQUENCY"
                 "            COMPLEX   EIGENVALUE\n";
        const std::size_t end = std::min(c.points.size(), i + static_cast<std::size_t>(o.rows_per_page));
        for (; i < end; ++i) {
          const RootPoint& r = c.points[i];
          const double inv = r.k > 0.0 ? 1.0 / r.k : 1.0e25;
          std::vector<double> v{r.k, inv};
          if (pknl) {
            v.push_back(r.density / o.rhoref);
            v.push_back(r.mach);
          }
          v.insert(v.end(), {r.velocity, r.g, r.freq_hz, r.p.real(), r.p.imag()});
          out += FormatF06Row(v) + "\n";
        }
        out += "\n";  // ends the rows for readers that read while a line has N+1 tokens
      } while (i < c.points.size());
    }
    point_offset += static_cast<int>(sw.roots.size());
  }
  return out;
}

std::string FormatF06Notices(const std::vector<std::string>& notices, const F06WriterOptions& o_in,
                             int* page) {
  if (notices.empty()) return {};
  o_in.validate();
  F06WriterOptions o = o_in;
  if (o.date.empty()) o.date = F06RunDate();
  int local_page = o.first_page;
  int& pg = page ? *page : local_page;
  constexpr std::size_t kWidth = 95;  // + 5 blanks of indent: lines end by column 100
  std::string out;
  int lines_on_page = 0;
  auto new_page = [&](bool continued) {
    out += FormatF06PageHeader(o, pg++);
    // Centred on column 62 as MSC centres its headings.
    out += "0" + std::string(50, ' ') + "R U N   N O T I C E S\n";
    if (continued) out += std::string(56, ' ') + "(CONTINUED)\n";
    out += " \n";
    lines_on_page = 0;
  };
  new_page(false);
  const std::size_t n = notices.size();
  for (std::size_t k = 0; k < n; ++k) {
    std::vector<std::string> lines{fmt::format(" *** USER WARNING MESSAGE (DLMFLUTTER NOTICE {} OF {})", k + 1, n)};
    for (const auto& l : Wrap(notices[k], kWidth)) lines.push_back(l.empty() ? std::string() : "     " + l);
    lines.emplace_back(" ");
    // A message starts a new page when it would overflow this one (unless the page is empty).
    if (lines_on_page > 0 && lines_on_page + static_cast<int>(lines.size()) > o.rows_per_page) new_page(true);
    for (const auto& l : lines) {
      if (lines_on_page >= o.rows_per_page) new_page(true);
      out += l + "\n";
      ++lines_on_page;
    }
  }
  return out;
}

F06Document::F06Document(F06WriterOptions options) : options_(std::move(options)) {
  options_.validate();
  if (options_.date.empty()) options_.date = F06RunDate();
  page_ = options_.first_page;
}

void F06Document::AddNotices(const std::vector<std::string>& notices) {
  if (notices.empty()) return;
  text_ += FormatF06Notices(notices, options_, &page_);
  last_is_flutter_summary_ = false;
}

void F06Document::AddPage(const std::string& body, int subcase, const std::string& label) {
  text_ += FormatF06PageHeader(options_, page_++, label, subcase);
  text_ += body;
  if (!body.empty() && body.back() != '\n') text_ += '\n';
  last_is_flutter_summary_ = false;
}

void F06Document::AddFlutterSummary(const FlutterResult& result) {
  const std::string s = FormatFlutterSummary(result, options_, &page_);
  if (s.empty()) return;
  text_ += s;
  last_is_flutter_summary_ = true;
}

std::string F06Document::Finish() const {
  // pyNastran's read_f06_matrices skips from a FLUTTER  SUMMARY line to the next line holding
  // PAGE or NASTRAN; END OF JOB holds neither, so a last summary page gets a page after it.
  if (last_is_flutter_summary_)
    return text_ + FormatF06PageHeader(options_, page_) + F06EndOfJob();
  return text_ + F06EndOfJob();
}

void WriteF06(const std::string& path, const std::vector<FlutterResult>& results,
              const F06WriterOptions& options) {
  F06Document doc(options);
  for (const auto& r : results) doc.AddFlutterSummary(r);
  WriteStringAtomically(path, doc.Finish());
}

}  // namespace dlmf::flutter
