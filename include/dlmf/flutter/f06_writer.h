// dlmf/flutter/f06_writer.h — an F06 in MSC Nastran's print layout: page headers, the run
// notices, the FLUTTER SUMMARY, END OF JOB.
//
// Sources: MSC F06 output (bah_plane.f06 of the reference set: page header columns, the
// FLUTTER SUMMARY block, the USER WARNING MESSAGE form, the END OF JOB line) and the F06 readers
// of pyNastran that must be able to read what we write (pyNastran/f06/parse_flutter.py,
// make_flutter_response; pyNastran/f06/f06_matrix_parser.py, read_f06_matrices and
// read_real_eigenvalues). The rules those readers rely on are listed, with their source, in
// tests/unit/flutter/f06_layout_test.cpp, which checks our output against each.
//
// Page header (every page; MSC's columns, 1-based):
//   col 1 '1' (page eject), title in 6–74 (A69), date in 75–93 (month right-aligned in A9,
//   I4 day, ", ", I4 year: "SEPTEMBER  14, 2016"), program name/version in 96–115 (A20),
//   "PAGE" in 119–122, page number right-aligned to 128 (I6);
//   then the subtitle line ("      " + SUBTITLE) and the label line ('0', label in 7–109,
//   `SUBCASE n` from column 110 when the page belongs to a subcase).
// FLUTTER SUMMARY block: `0` + `FLUTTER  SUMMARY` in column 57; the CONFIGURATION /
// XY-SYMMETRY / XZ-SYMMETRY line; the POINT line (PK, K, KE: MACH NUMBER F8.4, DENSITY RATIO
// 1P E12.4, METHOD; PKNL: POINT and METHOD only); two blank lines; the column header; rows
// ' ' + (5X, F8.4, 5X, N(1X, 1P E14.7, 3X)) without trailing blanks, N = 6 for PK/K/KE and 8
// for PKNL (DENSITY ratio and MACH NO. inserted); one blank line. A block longer than
// rows_per_page continues on a new page repeating the headers (pyNastran merges repeated
// POINTs).
// Notices: page 1, heading `R U N   N O T I C E S`, each notice as MSC prints a user warning
// (` *** USER WARNING MESSAGE (DLMFLUTTER NOTICE i OF n)`, text indented 5, wrapped to 100
// columns); no page at all when there are none.
// End: `1` + 40 blanks + `* * * END OF JOB * * *` (MSC's line; pyNastran's readers stop at
// its substring `* * * END OF JOB * * *` and do not know `* * * *  END OF JOB  * * * *`), after
// a page header of its own when the last page is a FLUTTER SUMMARY page.
// Date: F06RunDate() — the UTC date of SOURCE_DATE_EPOCH (seconds since 1970-01-01 UTC, the
// reproducible-builds convention) when that variable is set, else today's local date; so two
// runs of the same input with SOURCE_DATE_EPOCH set give byte-identical F06 files.
// Departures: 1./KFREQ of a real root is printed 1.0000000E+25 (MSC prints its single-precision
// 9.9999996E+24); the blank line after each block's rows is ours (MSC goes straight to the next
// page header), so a reader that reads rows while a line has N+1 tokens stops there whatever
// the next page's title or subtitle holds.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dlmf/flutter/flutter_result.h"

namespace dlmf::flutter {

struct F06WriterOptions {
  std::string title = "DLMFLUTTER";         ///< page header title (<= 69 chars)
  std::string date;                         ///< <= 19 chars, e.g. F06Date(2016, 9, 14); empty = F06RunDate()
  std::string program = "DLMFLUTTER 0.1.0"; ///< program name and version (<= 20 chars)
  std::string subtitle = "FLUTTER ANALYSIS";
  std::string configuration = "AEROSG2D";   ///< one word (pyNastran reads it as one token)
  std::string xy_symmetry = "ASYMMETRIC";
  std::string xz_symmetry = "SYMMETRIC";
  int first_page = 1;
  int rows_per_page = 50;  ///< data rows (or notice lines) per page
  double rhoref = 1.0;  ///< PKNL rows print DENSITY = density / rhoref (the ratio)
  void validate() const;  ///< InputError naming the field
};

/// MSC's page-header date, 19 characters: "SEPTEMBER  14, 2016", " DECEMBER   5, 2011".
/// month 1..12, day 1..31, year 0..9999 (else InputError).
std::string F06Date(int year, int month, int day);

/// The UTC date of `seconds` since 1970-01-01 in F06Date's form; nullopt when out of range
/// (negative, or past the year 9999).
std::optional<std::string> F06DateFromEpoch(std::int64_t seconds);

/// The date for this run's page headers: SOURCE_DATE_EPOCH's UTC date when the variable is set
/// to a whole number of seconds, else today's local date. When it is set but unusable, today's
/// date is returned and *problem (if given) receives a sentence saying so (else it is cleared).
std::string F06RunDate(std::string* problem = nullptr);

/// The three page-header lines of page `page` (title/date/program/PAGE, subtitle, label with
/// `SUBCASE n` from column 110 when subcase > 0), each ending in '\n'. options.date empty
/// prints F06RunDate().
std::string FormatF06PageHeader(const F06WriterOptions& options, int page,
                                const std::string& label = "", int subcase = 0);

/// MSC's END OF JOB line, with '\n'.
std::string F06EndOfJob();

/// The FLUTTER SUMMARY blocks of one result; *page is the next page number (in/out).
std::string FormatFlutterSummary(const FlutterResult& result, const F06WriterOptions& options,
                                 int* page);

/// One summary row (without newline). values: 7 (PK/K/KE) or 9 (PKNL) numbers.
std::string FormatF06Row(const std::vector<double>& values);

/// The run-notice pages (first in an F06); empty string when `notices` is empty.
std::string FormatF06Notices(const std::vector<std::string>& notices,
                             const F06WriterOptions& options, int* page);

/// An F06 assembled page by page: every page opens with FormatF06PageHeader, the text ends with
/// F06EndOfJob. The date is fixed once, at construction (options.date, else F06RunDate()).
class F06Document {
 public:
  explicit F06Document(F06WriterOptions options);  ///< validates the options
  /// Notice pages (call first: MSC prints its messages before the results). No-op when empty.
  void AddNotices(const std::vector<std::string>& notices);
  /// One page: header, then `body` verbatim (each line should start with its carriage-control
  /// character, ' ' or '0'). subcase > 0 puts `SUBCASE n` on the label line.
  void AddPage(const std::string& body, int subcase = 0, const std::string& label = "");
  /// The FLUTTER SUMMARY pages of one result.
  void AddFlutterSummary(const FlutterResult& result);
  /// The text so far plus END OF JOB (after one more page header when the last page is a
  /// FLUTTER SUMMARY page: pyNastran's read_f06_matrices skips from FLUTTER  SUMMARY to the next
  /// line holding PAGE).
  std::string Finish() const;
  int next_page() const { return page_; }
  const F06WriterOptions& options() const { return options_; }

 private:
  F06WriterOptions options_;
  int page_;
  std::string text_;
  bool last_is_flutter_summary_ = false;
};

/// Writes every result's summary to `path` atomically, as a whole F06 (pages, END OF JOB).
void WriteF06(const std::string& path, const std::vector<FlutterResult>& results,
              const F06WriterOptions& options = {});

}  // namespace dlmf::flutter
