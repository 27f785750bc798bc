// The F06 layout that pyNastran's own F06 readers rely on (issue 11 §5), checked rule by rule
// on what we write: a document assembled by F06Document from synthetic tables and results
// (every corner: notices, eigenvalue tables continued over pages, PK and PKNL blocks continued
// over pages, a two-word title and a subtitle of exactly 7 words), and the F06 that RunSol145
// writes for examples/goland_wing.
//
// The rules, and where each comes from. "parse_flutter" is pyNastran/f06/parse_flutter.py,
// make_flutter_response (what `pyNastran f06 plot_145` runs); "matrix_parser" is
// pyNastran/f06/f06_matrix_parser.py, read_f06_matrices and read_real_eigenvalues (the F06
// reader's eigenvalue table reader, also called by parse_flutter). The older F06 reader
// (pyNastran/f06/dev/f06.py, _read_f06_subcase_header) was removed from pyNastran in 2017;
// its page-header convention is MSC's (H1, H3), kept here.
//
//  H1  page header, MSC's columns (MSC f06, bah_plane.f06): '1' in column 1, title in 6–74,
//      date in 75–93 as MSC prints it (month right-aligned in 9 columns, I4 day, ", ", I4 year),
//      program in 96–115, "PAGE" in 119–122, the page number right-aligned to column 128, so the
//      line's last two tokens are PAGE n. parse_flutter skips a break_list page with
//      `while 'PAGE' not in line`; read_real_eigenvalues ends a table at a line whose tokens
//      hold 'PAGE' (or 'NASTRAN', '***'); read_f06_matrices skips a FLUTTER  SUMMARY page up to
//      the next line holding 'PAGE' or 'NASTRAN'.
//  H2  pages are numbered 1, 2, 3, … in order (MSC).
//  H3  the header is followed by the subtitle line and the label line, which starts with '0'
//      (MSC; old dev/f06.py _get_minus_lines).
//  S1  `SUBCASE n` sits on label lines only, with SUBCASE at offset 109 (column 110):
//      parse_flutter takes `'SUBCASE' in line[109:]` as a new subcase (and closes the previous
//      one's response when n grows) and the token after SUBCASE as n; any other line holding
//      SUBCASE past offset 109 would be taken for a subcase change.
//  F1  each `FLUTTER  SUMMARY` (two blanks) line directly follows a label line with SUBCASE
//      (parse_flutter: last_line before FLUTTER  SUMMARY gives the subcase) and opens its own
//      page (table separation: header, subtitle, label, FLUTTER  SUMMARY).
//  F2  the next line is CONFIGURATION: parse_flutter reads tokens [2], [5], [8] as
//      configuration, XY-symmetry, XZ-symmetry (each one word).
//  F3  the next line is POINT: token [2] is the POINT (int), the last token the method (PK,
//      PKNL or KE; parse_flutter raises NotImplementedError on any other); PK (and KE, read
//      like PK) carries MACH NUMBER at token [6] and DENSITY RATIO at token [10].
//  F4  then two blank lines and the column header. parse_flutter skips two lines after POINT
//      (PKNL and KE three: the header is the third) and then reads rows while a line has
//      nvalues tokens, skipping (not appending) lines holding PAGE, INFORMATION, EIGENVALUE,
//      USER or ^^^. So the PK/KE header must have exactly 7 tokens, one of them EIGENVALUE, or
//      the row loop stops before the first row.
//  F5  rows: exactly 7 numeric tokens (PK, KE) or 9 (PKNL, DENSITY and MACH NO. inserted), at
//      least one per block; the line after the last row must not have that token count (a
//      page header or subtitle that happens to have 7 or 9 tokens would be read as a row or
//      skipped into the next page): we end every block's rows with a blank line.
//  F6  POINT numbers of a subcase, in order of first appearance, are 1, 2, 3, …; a repeated
//      POINT (a block continued on the next page) follows its own previous block
//      (parse_flutter: results[mode - 1].extend(rows)).
//  E1  each `R E A L   E I G E N V A L U E S` table opens its own page: header, subtitle,
//      label, a blank line, the title (MSC; table separation by page ejects). Without it the
//      next table's title follows the last row and read_real_eigenvalues asserts 7 tokens on
//      it (the failure of issue 11 §5).
//  E2  after the title: an optional caption holding '(' and ')', then exactly two heading lines,
//      then rows of exactly 7 tokens (int, int, 5 numbers) — read_real_eigenvalues reads the
//      caption when the first line holds parentheses, skips one more line, asserts
//      len(sline) == 7 on every row; the table ends at a blank line or a line holding PAGE,
//      NASTRAN or ***.
//  E3  the tables before and after augmentation of residual vectors and of the modes used are
//      three separate tables, each captioned as MSC captions them (MSC f06).
//  N1  with run notices, page 1 lists them (heading R U N   N O T I C E S, one
//      `*** USER WARNING MESSAGE` per notice, as MSC prints its messages; lines end by column
//      100 so no notice text reaches offset 109, S1) before any table; without notices there
//      is no such page and nothing extra.
//  B1  no line holds a phrase that makes parse_flutter or read_f06_matrices skip or stop
//      (parse_flutter break_list and its stop on the ANALYSIS SUMMARY TABLE; matrix_parser's
//      `0    TABLE` / `0      MATRIX ` line starts and its SKIP_FLAGS other than FLUTTER  SUMMARY).
//  J1  the last line is MSC's `1` + 40 blanks + `* * * END OF JOB * * *`; both readers stop at
//      the substring '* * * END OF JOB * * *' (parse_flutter reads to 100 empty reads without
//      it, read_f06_matrices to 1000 and warns). The form `* * * *  END OF JOB  * * * *` is
//      not recognised by either.
//  J2  a page header comes between the last FLUTTER  SUMMARY and END OF JOB (read_f06_matrices
//      skips from FLUTTER  SUMMARY to the next line holding PAGE or NASTRAN; END OF JOB holds
//      neither, and the skip would run to its 1,000,000-line limit and raise).
//
// Tolerances: none; the rules are exact layout facts.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <sstream>

#include "dlmf/flutter/f06_reader.h"
#include "dlmf/flutter/f06_writer.h"
#include "dlmf/solution/sol145.h"
#include "dlmf/structure/modes_output.h"

namespace dlmf::flutter {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> Tokens(const std::string& s) {
  std::istringstream is(s);
  std::vector<std::string> t;
  for (std::string w; is >> w;) t.push_back(w);
  return t;
}

bool IsNumber(const std::string& s) {
  char* end = nullptr;
  std::strtod(s.c_str(), &end);
  return !s.empty() && end && *end == '\0';
}

bool IsInt(const std::string& s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
}

const std::string kEndOfJob = "1" + std::string(40, ' ') + "* * * END OF JOB * * *";

bool IsPageHeader(const std::string& l) { return !l.empty() && l[0] == '1' && l != kEndOfJob; }

struct Block {
  int subcase = 0, point = 0;
  std::string method;
  int rows = 0;
};

// What the checker found, and every rule broken ("rule: line n: what").
struct Layout {
  std::vector<std::string> errors;
  int pages = 0;
  std::vector<std::string> eigen_captions;  ///< per table page, "" when uncaptioned
  std::vector<int> eigen_rows;
  std::vector<Block> blocks;
  int notices = 0;
  std::vector<std::string> dates;  ///< distinct header dates
};

Layout Check(const std::string& text) {
  Layout r;
  std::vector<std::string> L;
  {
    std::istringstream is(text);
    for (std::string l; std::getline(is, l);) L.push_back(l);
  }
  auto fail = [&](const std::string& rule, std::size_t i, const std::string& what) {
    r.errors.push_back(rule + ": line " + std::to_string(i + 1) + ": " + what +
                       (i < L.size() ? "\n    '" + L[i] + "'" : ""));
  };
  auto line = [&](std::size_t i) -> const std::string& {
    static const std::string empty;
    return i < L.size() ? L[i] : empty;
  };
  const std::regex date_re(
      "^ *(JANUARY|FEBRUARY|MARCH|APRIL|MAY|JUNE|JULY|AUGUST|SEPTEMBER|OCTOBER|NOVEMBER|DECEMBER)"
      "[ 0-9]{4}, [0-9]{4}$");
  std::set<std::string> dates;
  std::vector<std::size_t> headers;
  std::optional<std::size_t> first_table;
  std::size_t last_summary = 0;
  bool any_summary = false;

  for (std::size_t i = 0; i < L.size(); ++i) {
    const std::string& l = L[i];
    // H1 / H2 / H3.
    if (IsPageHeader(l)) {
      headers.push_back(i);
      ++r.pages;
      if (l.size() != 128) fail("H1", i, "page header is " + std::to_string(l.size()) + " columns, MSC's is 128");
      if (l.size() >= 128) {
        if (l.substr(1, 4) != "    ") fail("H1", i, "columns 2-5 not blank");
        const std::string date = l.substr(74, 19);
        if (!std::regex_match(date, date_re) || date[8] == ' ')
          fail("H1", i, "no MSC date (month right-aligned to column 83) in columns 75-93: '" + date + "'");
        dates.insert(date);
        if (l.substr(93, 2) != "  " || l[95] == ' ') fail("H1", i, "program name not in columns 96-115");
        if (l.substr(115, 3) != "   " || l.substr(118, 4) != "PAGE") fail("H1", i, "PAGE not in columns 119-122");
        const std::string num = l.substr(122);
        if (num.back() == ' ' || !IsInt(Tokens(num).empty() ? "" : Tokens(num)[0]))
          fail("H1", i, "page number not right-aligned to column 128");
        else if (std::stoi(num) != r.pages)
          fail("H2", i, "page " + num + " where " + std::to_string(r.pages) + " was due");
      }
      const auto t = Tokens(l);
      if (t.size() < 2 || t[t.size() - 2] != "PAGE") fail("H1", i, "last two tokens are not PAGE n");
      if (!line(i + 1).empty() && line(i + 1)[0] != ' ') fail("H3", i + 1, "subtitle line must start with a blank");
      if (line(i + 2).empty() || line(i + 2)[0] != '0') fail("H3", i + 2, "label line must start with '0'");
    }
    // S1.
    if (l.size() > 109 && l.find("SUBCASE", 109) != std::string::npos) {
      const bool label_line = !headers.empty() && headers.back() + 2 == i;
      if (!label_line) fail("S1", i, "SUBCASE past column 109 on a line that is not a page's label line");
      if (l.find("SUBCASE") != 109) fail("S1", i, "SUBCASE not at offset 109");
      const auto t = Tokens(l.substr(109));
      if (t.size() < 2 || !IsInt(t[1])) fail("S1", i, "no subcase number after SUBCASE");
    }
    // B1.
    for (const char* phrase :
         {"THIS PROGRAM IS CONFIDENTIAL AND A TRADE SECRET", "OLOAD    RESULTANT",
          "N A S T R A N    F I L E    A N D    S Y S T E M    P A R A M E T E R    E C H O",
          "N A S T R A N    E X E C U T I V E    C O N T R O L    E C H O", "C A S E    C O N T R O L    E C H O",
          "M O D E L   S U M M A R Y", "E L E M E N T   G E O M E T R Y   T E S T   R E S U L T S   S U M M A R Y",
          "* * * *  A N A L Y S I S  S U M M A R Y  T A B L E  * * * *",
          "O U T P U T   F R O M   G R I D   P O I N T   W E I G H T   G E N E R A T O R",
          "S O R T E D   B U L K   D A T A   E C H O", "MAXIMUM  DISPLACEMENTS", "LESS CRITICAL REAL ROOTS FOR LOOP",
          "EIGENVECTOR FROM THE"})
      if (l.find(phrase) != std::string::npos) fail("B1", i, std::string("holds '") + phrase + "'");
    if (l.rfind("0    TABLE", 0) == 0 || l.rfind("0      MATRIX ", 0) == 0)
      fail("B1", i, "starts like a matrix_parser TABLE/MATRIX dump");
    // N1 (counting; order checked below).
    if (l.find("*** USER WARNING MESSAGE") != std::string::npos) {
      ++r.notices;
      if (first_table) fail("N1", i, "a notice after the first table");
    }
    if (l.find("R U N   N O T I C E S") != std::string::npos && (headers.empty() || headers.back() + 3 != i))
      fail("N1", i, "notice heading not at the top of a page");
    // E1 / E2 / E3.
    if (l.find("R E A L   E I G E N V A L U E S") != std::string::npos) {
      if (!first_table) first_table = i;
      if (headers.empty() || headers.back() + 4 != i || !Tokens(line(i - 1)).empty())
        fail("E1", i, "eigenvalue table does not open its own page (header, subtitle, label, blank, title)");
      std::size_t j = i + 1;
      std::string caption;
      if (line(j).find('(') != std::string::npos && line(j).find(')') != std::string::npos) {
        caption = line(j).substr(line(j).find('('));
        ++j;
      }
      if (Tokens(line(j)).empty() || Tokens(line(j))[0] != "MODE") fail("E2", j, "expected the MODE EXTRACTION heading");
      if (Tokens(line(j + 1)).empty() || Tokens(line(j + 1))[0] != "NO.") fail("E2", j + 1, "expected the NO. ORDER heading");
      j += 2;
      int rows = 0;
      for (; j < L.size(); ++j) {
        const auto t = Tokens(L[j]);
        if (t.empty()) break;
        bool end = false;
        for (const auto& w : t) end = end || w == "PAGE" || w == "NASTRAN" || w == "***";
        if (end) break;
        bool ok = t.size() == 7 && IsInt(t[0]) && IsInt(t[1]);
        for (std::size_t k = 2; ok && k < 7; ++k) ok = IsNumber(t[k]);
        if (!ok) {
          fail("E2", j, "eigenvalue row with " + std::to_string(t.size()) + " tokens (read_real_eigenvalues asserts 7 numbers)");
          break;
        }
        ++rows;
      }
      r.eigen_captions.push_back(caption);
      r.eigen_rows.push_back(rows);
      i = j - 1;
      continue;
    }
    // F1..F5.
    if (l.find("FLUTTER  SUMMARY") != std::string::npos) {
      if (!first_table) first_table = i;
      any_summary = true;
      last_summary = i;
      Block b;
      const auto lab = Tokens(line(i - 1));
      if (headers.empty() || headers.back() + 3 != i || line(i - 1).find("SUBCASE") != 109 || lab.size() < 2) {
        fail("F1", i, "FLUTTER  SUMMARY does not follow a page header and its SUBCASE label line");
      } else {
        b.subcase = std::stoi(lab.back());
      }
      const auto c = Tokens(line(i + 1));
      if (c.size() != 9 || c[0] != "CONFIGURATION" || c[1] != "=" || c[3] != "XY-SYMMETRY" || c[6] != "XZ-SYMMETRY")
        fail("F2", i + 1, "CONFIGURATION line without tokens [2], [5], [8] as parse_flutter reads them");
      const auto p = Tokens(line(i + 2));
      if (p.size() < 6 || p[0] != "POINT" || p[1] != "=" || !IsInt(p[2])) {
        fail("F3", i + 2, "no POINT = n line");
        continue;
      }
      b.point = std::stoi(p[2]);
      b.method = p.back();
      if (b.method != "PK" && b.method != "PKNL" && b.method != "KE")
        fail("F3", i + 2, "method '" + b.method + "' that parse_flutter does not read");
      if (b.method != "PKNL" && (p.size() != 14 || p[3] != "MACH" || !IsNumber(p[6]) || p[7] != "DENSITY" || !IsNumber(p[10])))
        fail("F3", i + 2, "PK/KE POINT line without MACH at token 6 and DENSITY RATIO at token 10");
      if (b.method == "PKNL" && p.size() != 6) fail("F3", i + 2, "PKNL POINT line is POINT = n METHOD = PKNL");
      if (!Tokens(line(i + 3)).empty() || !Tokens(line(i + 4)).empty()) fail("F4", i + 3, "two blank lines must follow POINT");
      const auto h = Tokens(line(i + 5));
      const std::size_t nvalues = b.method == "PKNL" ? 9 : 7;
      if (h.empty() || h[0] != "KFREQ") fail("F4", i + 5, "no KFREQ column header");
      if (b.method != "PKNL" && (h.size() != 7 || std::find(h.begin(), h.end(), "EIGENVALUE") == h.end()))
        fail("F4", i + 5, "PK/KE column header must be 7 tokens with EIGENVALUE");
      std::size_t j = i + 6;
      for (; j < L.size(); ++j) {
        const auto t = Tokens(L[j]);
        if (t.size() != nvalues) break;
        bool ok = true;
        for (const auto& w : t) ok = ok && IsNumber(w);
        if (!ok) {
          fail("F5", j, "a line of " + std::to_string(nvalues) + " tokens in the rows that is not a row");
          break;
        }
        ++b.rows;
      }
      if (b.rows == 0) fail("F5", i + 6, "block without rows");
      if (Tokens(line(j)).size() == nvalues) fail("F5", j, "the line after the rows has the row token count");
      r.blocks.push_back(b);
      i = j - 1;
      continue;
    }
  }
  // F6.
  std::map<int, std::vector<int>> points;  // subcase -> points in order of first appearance
  for (std::size_t k = 0; k < r.blocks.size(); ++k) {
    auto& v = points[r.blocks[k].subcase];
    const int pt = r.blocks[k].point;
    if (std::find(v.begin(), v.end(), pt) == v.end()) {
      if (pt != static_cast<int>(v.size()) + 1)
        r.errors.push_back("F6: subcase " + std::to_string(r.blocks[k].subcase) + ": POINT " +
                           std::to_string(pt) + " where " + std::to_string(v.size() + 1) + " was due");
      v.push_back(pt);
    } else if (k == 0 || r.blocks[k - 1].point != pt) {
      r.errors.push_back("F6: POINT " + std::to_string(pt) + " repeated but not right after itself");
    }
  }
  // J1 / J2.
  std::size_t n_end = 0;
  for (const auto& l : L) n_end += l.find("* * * END OF JOB * * *") != std::string::npos;
  if (L.empty() || L.back() != kEndOfJob) fail("J1", L.size() ? L.size() - 1 : 0, "the last line is not MSC's END OF JOB line");
  if (n_end != 1) r.errors.push_back("J1: " + std::to_string(n_end) + " END OF JOB lines");
  if (any_summary && (headers.empty() || headers.back() < last_summary))
    fail("J2", last_summary, "no page header between the last FLUTTER  SUMMARY and END OF JOB");
  r.dates.assign(dates.begin(), dates.end());
  return r;
}

std::string Join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += x + "\n";
  return s;
}

structure::ModeSet Modes(int n) {
  structure::ModeSet m;
  m.phi = MatX::Zero(6, n);
  m.grid_ids = {1};
  for (int k = 0; k < n; ++k) {
    const double f = 1.5 * (k + 1) * (k + 1);
    m.frequency_hz.push_back(f);
    m.eigenvalue.push_back(std::pow(2 * kPi * f, 2));
    m.generalized_mass.push_back(1.0);
    m.generalized_stiffness.push_back(m.eigenvalue.back());
  }
  return m;
}

FlutterResult Result(FlutterMethod method, int case_id, int n_roots, int n_velocities) {
  FlutterResult r;
  r.case_id = case_id;
  r.method = method;
  FlutterSweep sw;
  sw.method = method;
  const bool pknl = method == FlutterMethod::kPknl;
  sw.mach = pknl ? std::nan("") : 0.2;
  sw.density_ratio = pknl ? std::nan("") : 1.0;
  for (int p = 1; p <= n_roots; ++p) {
    RootCurve c;
    c.point = p;
    for (int i = 0; i < n_velocities; ++i) {
      RootPoint q;
      q.velocity = 100.0 + 10.0 * i;
      q.density = 1.225;
      q.mach = 0.2;
      q.freq_hz = p == 1 ? 0.0 : 2.0 * p + 0.01 * i;  // root 1 real: k = 0, 1./KFREQ 1E+25
      q.k = p == 1 ? 0.0 : 0.05 * p;
      q.g = -0.1 + 0.004 * i;
      q.p = cplx(q.g * 3.0, 2 * kPi * q.freq_hz);
      q.real_root = p == 1;
      c.points.push_back(q);
    }
    sw.roots.push_back(c);
  }
  r.sweeps.push_back(sw);
  return r;
}

F06WriterOptions Adversarial() {
  F06WriterOptions o;
  o.title = "BAH WING";                                          // two words (issue 11 §5)
  o.subtitle = "CANTILEVER, 20 BEAM ELEMENTS, DLM 96 BOXES";     // exactly 7 tokens, a PK row's count
  o.date = F06Date(2016, 9, 14);
  o.rows_per_page = 12;
  return o;
}

// Notices, tables before / after augmentation / used (the last continued over pages), a PK
// subcase and a PKNL subcase (continued over pages), a last page: the sol145 assembly order.
std::string Document(const std::vector<std::string>& notices, bool closing_page) {
  F06Document doc(Adversarial());
  doc.AddNotices(notices);
  for (const auto& [m, caption] :
       std::vector<std::pair<structure::ModeSet, std::string>>{{Modes(8), "(BEFORE AUGMENTATION OF RESIDUAL VECTORS)"},
                                                               {Modes(20), "(AFTER AUGMENTATION OF RESIDUAL VECTORS)"},
                                                               {Modes(14), "(ACTUAL MODES USED IN THE DYNAMIC ANALYSIS)"}})
    for (const auto& body : structure::FormatRealEigenvaluePages(m, caption, doc.options().rows_per_page))
      doc.AddPage(body, 1, "PK METHOD");
  doc.AddFlutterSummary(Result(FlutterMethod::kPk, 1, 3, 30));
  doc.AddFlutterSummary(Result(FlutterMethod::kPknl, 2, 2, 15));
  if (closing_page) doc.AddPage(" \n FLUTTER: CRITICAL SPEED PER SUBCASE\n");
  return doc.Finish();
}

TEST(F06Layout, AssembledDocumentKeepsEveryRule) {
  const std::vector<std::string> notices = {
      "deck.bdf:12: warning: card AEROS is not supported and was ignored (--allow-unsupported)",
      "deck.bdf:40: warning: DMI W2GJ is a static-aeroelastic input; SOL 145 does not use it. " +
          std::string(30, 'x') + " a long notice wraps at column 100 so that no word of it reaches the SUBCASE "
                                 "column of the label lines, SUBCASE 5 included",
      std::string(130, 'A')};  // one word longer than a line: cut
  for (bool closing : {true, false}) {
    const std::string text = Document(notices, closing);
    const Layout l = Check(text);
    EXPECT_TRUE(l.errors.empty()) << Join(l.errors) << "\n" << text;
    EXPECT_EQ(l.notices, 3);
    // Tables: 8 rows, 20 rows on 2 pages, 14 rows on 2 pages (12 per page).
    const std::vector<std::string> captions = {
        "(BEFORE AUGMENTATION OF RESIDUAL VECTORS)", "(AFTER AUGMENTATION OF RESIDUAL VECTORS)",
        "(AFTER AUGMENTATION OF RESIDUAL VECTORS)", "(ACTUAL MODES USED IN THE DYNAMIC ANALYSIS)",
        "(ACTUAL MODES USED IN THE DYNAMIC ANALYSIS)"};
    EXPECT_EQ(l.eigen_captions, captions);
    EXPECT_EQ(l.eigen_rows, (std::vector<int>{8, 12, 8, 12, 2}));
    // PK: 3 points × 30 rows at 12 per page = 3 pages each; PKNL: 2 points × 15 rows, 2 pages.
    ASSERT_EQ(l.blocks.size(), 13u);
    int pk_rows = 0, pknl_rows = 0;
    for (const auto& b : l.blocks) (b.method == "PK" ? pk_rows : pknl_rows) += b.rows;
    EXPECT_EQ(pk_rows, 90);
    EXPECT_EQ(pknl_rows, 30);
    EXPECT_EQ(l.blocks.front().subcase, 1);
    EXPECT_EQ(l.blocks.back().subcase, 2);
    EXPECT_EQ(l.dates, std::vector<std::string>{"SEPTEMBER  14, 2016"});
  }
}

TEST(F06Layout, NoNoticesNoNoticePage) {
  const std::string text = Document({}, true);
  const Layout l = Check(text);
  EXPECT_TRUE(l.errors.empty()) << Join(l.errors);
  EXPECT_EQ(l.notices, 0);
  EXPECT_EQ(text.find("N O T I C E"), std::string::npos);
  // Page 1 is the first eigenvalue table.
  std::istringstream is(text);
  std::string l1, l2, l3, l4, l5;
  std::getline(is, l1), std::getline(is, l2), std::getline(is, l3), std::getline(is, l4), std::getline(is, l5);
  EXPECT_EQ(l1.substr(l1.size() - 10), "PAGE     1");
  EXPECT_NE(l5.find("R E A L   E I G E N V A L U E S"), std::string::npos) << l5;
}

TEST(F06Layout, OurReaderReadsTheDocumentAndMergesContinuedBlocks) {
  const auto blocks = ParseFlutterSummaries(Document({"a notice"}, true));
  ASSERT_EQ(blocks.size(), 5u);  // PK points 1-3 of subcase 1, PKNL points 1-2 of subcase 2
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(blocks[k].subcase, 1);
    EXPECT_EQ(blocks[k].point, k + 1);
    EXPECT_EQ(blocks[k].rows.size(), 30u);
  }
  EXPECT_EQ(blocks[3].method, "PKNL");
  EXPECT_EQ(blocks[4].rows.size(), 15u);
}

TEST(F06Layout, HeaderColumnsAreMscs) {
  F06WriterOptions o = Adversarial();
  o.date = F06Date(2011, 12, 5);
  const std::string h = FormatF06PageHeader(o, 7, "PK METHOD", 1);
  const std::string first = h.substr(0, h.find('\n'));
  // MSC: "1    BAH WING  …  DECEMBER   5, 2011  MSC.NASTRAN  6/17/05   PAGE     7"
  EXPECT_EQ(first, "1    BAH WING" + std::string(61, ' ') + " DECEMBER   5, 2011  DLMFLUTTER 0.1.0" +
                       std::string(4, ' ') + "   PAGE     7");
  EXPECT_NE(h.find("\n0     PK METHOD" + std::string(94, ' ') + "SUBCASE 1\n"), std::string::npos) << h;
  EXPECT_EQ(F06EndOfJob(), kEndOfJob + "\n");
}

TEST(F06Layout, DateIsMscsAndComesFromSourceDateEpoch) {
  EXPECT_EQ(F06Date(2016, 9, 14), "SEPTEMBER  14, 2016");  // bah_plane.f06's header
  EXPECT_EQ(F06Date(2014, 1, 10), "  JANUARY  10, 2014");
  EXPECT_EQ(F06DateFromEpoch(0).value(), "  JANUARY   1, 1970");
  EXPECT_EQ(F06DateFromEpoch(1473811200).value(), "SEPTEMBER  14, 2016");  // 2016-09-14T00:00:00Z
  EXPECT_EQ(F06DateFromEpoch(951868799).value(), " FEBRUARY  29, 2000");   // 2000-02-29T23:59:59Z
  EXPECT_EQ(F06DateFromEpoch(253402300799).value(), " DECEMBER  31, 9999");
  EXPECT_FALSE(F06DateFromEpoch(-1));
  EXPECT_FALSE(F06DateFromEpoch(253402300800));
  EXPECT_THROW(F06Date(2016, 13, 1), InputError);

  const char* old = std::getenv("SOURCE_DATE_EPOCH");
  const std::optional<std::string> saved = old ? std::optional<std::string>(old) : std::nullopt;
  std::string problem = "x";
  ::setenv("SOURCE_DATE_EPOCH", "1473811200", 1);
  EXPECT_EQ(F06RunDate(&problem), "SEPTEMBER  14, 2016");
  EXPECT_TRUE(problem.empty());
  ::setenv("SOURCE_DATE_EPOCH", "2016-09-14", 1);
  const std::string today = F06RunDate(&problem);
  EXPECT_NE(problem.find("SOURCE_DATE_EPOCH = '2016-09-14' is not a whole number of seconds"), std::string::npos)
      << problem;
  ::unsetenv("SOURCE_DATE_EPOCH");
  EXPECT_EQ(F06RunDate(&problem), today);  // today, as the fallback was
  EXPECT_TRUE(problem.empty());
  if (saved) ::setenv("SOURCE_DATE_EPOCH", saved->c_str(), 1);
}

// The F06 RunSol145 writes for the bundled Goland wing (residual vectors on, the SOL 145
// default): every rule, MSC's three eigenvalue tables, and two runs with SOURCE_DATE_EPOCH
// set are byte-identical.
TEST(F06Layout, RunSol145GolandF06KeepsEveryRuleAndIsReproducible) {
  const fs::path dir = fs::temp_directory_path() / ("dlmf_f06_layout_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const char* old = std::getenv("SOURCE_DATE_EPOCH");
  const std::optional<std::string> saved = old ? std::optional<std::string>(old) : std::nullopt;
  ::setenv("SOURCE_DATE_EPOCH", "1473811200", 1);
  std::string text[2];
  for (int run = 0; run < 2; ++run) {
    solution::Sol145Options o;
    o.out_dir = (dir / std::to_string(run)).string();
    o.plots = false;
    const auto r = solution::RunSol145(DLMF_SOURCE_DIR "/examples/goland_wing/goland.bdf", o);
    std::ifstream in(fs::path(o.out_dir) / "goland.f06", std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    text[run] = ss.str();
    if (run == 0) {
      const Layout l = Check(text[0]);
      EXPECT_TRUE(l.errors.empty()) << Join(l.errors);
      EXPECT_EQ(l.notices, static_cast<int>(r.notices.size()));
      ASSERT_FALSE(l.eigen_captions.empty());
      if (l.eigen_captions.size() == 1) {
        EXPECT_EQ(l.eigen_captions[0], "") << "one table: modes without residual vectors";
      } else {
        EXPECT_EQ(l.eigen_captions.front(), "(BEFORE AUGMENTATION OF RESIDUAL VECTORS)");
        EXPECT_EQ(l.eigen_captions.back(), "(ACTUAL MODES USED IN THE DYNAMIC ANALYSIS)");
      }
      EXPECT_EQ(l.eigen_rows.back(), r.modes.n_modes());
      std::size_t roots = 0;
      for (const auto& f : r.flutter)
        for (const auto& s : f.sweeps) roots += s.roots.size();
      EXPECT_GE(l.blocks.size(), roots);
      EXPECT_EQ(l.dates, std::vector<std::string>{"SEPTEMBER  14, 2016"});
    }
  }
  EXPECT_TRUE(text[0] == text[1]) << "two runs with SOURCE_DATE_EPOCH set differ";
  if (saved) ::setenv("SOURCE_DATE_EPOCH", saved->c_str(), 1);
  else ::unsetenv("SOURCE_DATE_EPOCH");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace dlmf::flutter
