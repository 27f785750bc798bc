// Bad input: every error carries "file:line: error: CARD id field N (NAME) = 'text': ..."
// (design.md §3.1; field numbering of dlmf/bdf/reader.h), all errors of a deck are reported
// in one InputError, and no input crashes the reader.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "dlmf/bdf/reader.h"

namespace dlmf::bdf {
namespace {

/// The message of the InputError thrown by reading `deck` ("" when it reads cleanly).
std::string ErrorsOf(const std::string& deck, const std::string& base_dir = ".") {
  try {
    ReadDeckFromString(deck, "<string>", base_dir);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const char* kCaeroCont = ",-2.,0.,0.,5.7,-1.11,12.7,0.,2.5\n";

TEST(Errors, IntegerExpected) {
  EXPECT_EQ(ErrorsOf(std::string("CAERO1,601,701,2,x,10,,,1\n") + kCaeroCont),
            "<string>:1: error: CAERO1 601 field 5 (NSPAN) = 'x': expected an integer");
  EXPECT_EQ(ErrorsOf("SPC1,101,1246,1.\n"),
            "<string>:1: error: SPC1 101 field 4 (Gi) = '1.': expected an integer id or THRU");
}

TEST(Errors, RealExpected) {
  EXPECT_EQ(ErrorsOf("GRID,1,,0.,5,0.\n"),
            "<string>:1: error: GRID 1 field 5 (X2) = '5': expected a real number, got an "
            "integer (write '5.')");
  EXPECT_EQ(ErrorsOf("AERO,0,,1.2.3\n"),
            "<string>:1: error: AERO field 4 (REFC) = '1.2.3': expected a real number");
}

TEST(Errors, FieldOnAContinuationLineIsNamedByItsLineAndPosition) {
  // Convention: the line is the physical line holding the field, N its position on that line.
  EXPECT_EQ(ErrorsOf(std::string("CAERO1,601,701,2,20,10,,,1\n") + ",-2.,0.,zero,5.7,-1.11,12.7,0.,2.5\n"),
            "<string>:2: error: CAERO1 601 field 4 (Z1) = 'zero': expected a real number");
  // Large field: the second line of a pair holds fields 6-9.
  EXPECT_EQ(ErrorsOf("GRID*                  5               0              1.              2.*G\n"
                     "*G                    3.             1.5\n"),
            "<string>:2: error: GRID 5 field 7 (CD) = '1.5': expected an integer");
}

TEST(Errors, MissingRequiredField) {
  EXPECT_EQ(ErrorsOf(std::string("CAERO1,601,,2,20,10,,,1\n") + kCaeroCont),
            "<string>:1: error: CAERO1 601 field 3 (PID): required field is blank; expected an integer");
  EXPECT_EQ(ErrorsOf("CAERO1,601,701,2,20,10,,,1\n"),
            "<string>:1: error: CAERO1 601 field 2 (X1): required continuation line is missing; "
            "expected X1 Y1 Z1 X12 X4 Y4 Z4 X43");
  EXPECT_EQ(ErrorsOf("TABDMP1,2001\n,0.,0.01,100.,0.005\n"),
            "<string>:2: error: TABDMP1 2001 field 2 (ENDT): required field is missing; expected "
            "ENDT to close the table");
}

TEST(Errors, ValueOutOfRange) {
  EXPECT_EQ(ErrorsOf(std::string("CAERO1,601,701,2,0,10,,,1\n") + kCaeroCont),
            "<string>:1: error: CAERO1 601 field 5 (NSPAN) = '0': expected an integer > 0 when "
            "LSPAN is blank");
  EXPECT_EQ(ErrorsOf("FLFACT,6,30.,THRU,450.,30,500.\n"),
            "<string>:1: error: FLFACT 6 field 7 (FMID) = '500.': expected FMID strictly between "
            "F1 and FNF");
  EXPECT_EQ(ErrorsOf("AERO,0,,4.,1.225,2\n"),
            "<string>:1: error: AERO field 6 (SYMXZ) = '2': expected -1, 0 or +1");
}

TEST(Errors, OrphanContinuation) {
  EXPECT_EQ(ErrorsOf("+A,1.,2.\nGRID,1,,0.,0.,0.\n"),
            "<string>:1: error: field 1 = '+A': continuation line with no card before it: a "
            "continuation must follow the card it continues");
}

TEST(Errors, DuplicateIdWithDifferentContents) {
  // "0." and "0.0" are the same value: an identical duplicate is accepted, as Nastran does.
  EXPECT_EQ(ErrorsOf("GRID,1,,0.,0.,0.\nGRID,1,,0.0,0.,0.\n"), "");
  EXPECT_EQ(ErrorsOf("GRID,1,,0.,0.,0.\nGRID,1,,0.,0.,0.\nGRID,1,,1.,0.,0.\n"),
            "<string>:3: error: GRID 1 field 2 (ID) = '1': duplicate id with different contents "
            "(first defined at <string>:1)");
}

TEST(Errors, MissingIncludeNamesTheIncludingFileAndLine) {
  std::string dir = ::testing::TempDir();
  std::string expected_path = (std::filesystem::path(dir) / "nope.inc").lexically_normal().string();
  EXPECT_EQ(ErrorsOf("GRID,1,,0.,0.,0.\nINCLUDE 'nope.inc'\n", dir),
            "<string>:2: error: INCLUDE = 'nope.inc': cannot open the included file '" +
                expected_path + "': no such file");
}

TEST(Errors, UnterminatedQuote) {
  EXPECT_EQ(ErrorsOf("INCLUDE 'abc\nGRID,1,,0.,0.,0.\nGRID,1,,1.,0.,0.\n"),
            "<string>:1: error: INCLUDE = 'abc': unterminated quote in the INCLUDE file name\n"
            "<string>:3: error: GRID 1 field 2 (ID) = '1': duplicate id with different contents "
            "(first defined at <string>:2)");
  EXPECT_EQ(ErrorsOf("INCLUDE 'abc\n"),
            "<string>:1: error: INCLUDE = 'abc': unterminated quote in the INCLUDE file name");
}

TEST(Errors, ThruWithReversedRange) {
  EXPECT_EQ(ErrorsOf("SET1,1001,6,THRU,1\n"),
            "<string>:1: error: SET1 1001 field 5 (THRU upper bound) = '1': THRU range is "
            "reversed (6 THRU 1); expected an upper bound >= 6");
}

TEST(Errors, TooManyFields) {
  EXPECT_EQ(ErrorsOf("GRID,1,,0.,0.,0.,,,,,5\n"),
            "<string>:1: error: GRID field 11 = '5': too many fields on a free-field line: 11 "
            "fields, at most 10 (name, 8 data fields, continuation marker)");
  EXPECT_EQ(ErrorsOf("GRID,1,,0.,0.,0.,,,,+\n+,7.\n"),
            "<string>:2: error: GRID 1 field 2 = '7.': unexpected data: GRID has 8 data fields");
}

TEST(Errors, BadCardNameAndCaseControl) {
  EXPECT_EQ(ErrorsOf("1GRID,1\n"),
            "<string>:1: error: field 1 = '1GRID': not a bulk data card name: expected a name of "
            "up to 8 letters and digits starting with a letter");
  EXPECT_EQ(ErrorsOf("SOL 145\nCEND\nMETHOD = abc\nSUBCASE 1\nSUBCASE 1\nBEGIN BULK\n"),
            "<string>:3: error: METHOD = 'abc': expected an integer set id > 0\n"
            "<string>:5: error: SUBCASE = '1': duplicate subcase id (first at <string>:4)");
}

TEST(Errors, AllErrorsOfADeckAreReportedInOneException) {
  try {
    ReadDeckFromString("GRID,1,,x,0.,0.\nCBAR,2,,1,1,0.,1.,0.\nSET1,3,5,THRU,4\nEIGR,4,LAN,,,,,,,+\n+,NONE\n");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 4u);
    EXPECT_EQ(e.diagnostics()[0].Format(),
              "<string>:1: error: GRID 1 field 4 (X1) = 'x': expected a real number");
    EXPECT_EQ(e.diagnostics()[1].Format(),
              "<string>:2: error: CBAR 2 field 5 (GB) = '1': expected a grid different from GA");
    EXPECT_EQ(e.diagnostics()[2].Format(),
              "<string>:3: error: SET1 3 field 5 (THRU upper bound) = '4': THRU range is "
              "reversed (5 THRU 4); expected an upper bound >= 5");
    EXPECT_EQ(e.diagnostics()[3].Format(),
              "<string>:5: error: EIGR 4 field 2 (NORM) = 'NONE': expected MASS, MAX or POINT");
  }
}

TEST(Errors, MainFileMissing) {
  try {
    ReadDeck("/nonexistent/dir/deck.bdf");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/dir/deck.bdf: error: cannot open the deck file");
  }
}

TEST(Errors, GarbageNeverCrashesTheReader) {
  // Deterministic pseudo-random lines built from the pieces that stress the lexer.
  const std::vector<std::string> pieces = {
      "GRID", "CAERO1", "SET1", "DMI", "FLFACT", "TABDMP1", "RBE3", "PBEAM", "MKAERO2", "*",
      "+",    ",",      ",,",   "\t",  "THRU",   "ENDT",    "1",    "-3",    "1.-5",    "2.5",
      "1.2.3", "'",     "$",    " ",   "INCLUDE", "        ", "YES", "0",    "UM",      "ALPHA",
      "BEGIN BULK", "CEND", "SUBCASE", "=", "99999999999999", "1.E999", "\r", "GRID*", "x"};
  std::mt19937 rng(12345);
  int decks_with_errors = 0;
  for (int deck = 0; deck < 200; ++deck) {
    std::string text;
    for (int line = 0; line < 40; ++line) {
      int n = static_cast<int>(rng() % 14);
      for (int k = 0; k < n; ++k) text += pieces[rng() % pieces.size()];
      text += '\n';
    }
    try {
      ReadDeckFromString(text, "<fuzz>", "/nonexistent");
    } catch (const InputError& e) {
      ++decks_with_errors;
      EXPECT_FALSE(e.diagnostics().empty());
    }
  }
  EXPECT_GT(decks_with_errors, 0);  // garbage is reported, not silently accepted
}

}  // namespace
}  // namespace dlmf::bdf
