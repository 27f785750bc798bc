// Issue 18 (hardening) in the bulk-data reader: sizes the deck sets are bounded at read time
// with the figure (CAERO1 NSPAN/NCHORD, FLFACT NF, THRU lists), out-of-range reals are
// refused either way (overflow and underflow), MKAERO Mach numbers are refused where they matter, and a
// deck full of errors or of NUL/escape bytes gives a bounded, complete, terminal-safe report.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "dlmf/bdf/catalogue.h"
#include "dlmf/bdf/reader.h"

namespace dlmf::bdf {
namespace {

using namespace std::string_literals;

std::string ErrorsOf(const std::string& deck) {
  try {
    ReadDeckFromString(deck, "<string>", ".");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const char* kCaeroCont = ",0.,0.,0.,6.0,0.,20.,0.,6.0\n";

TEST(Hardening, Caero1DivisionsAreBoundedBeforeAnyBoxIsMade) {
  // 2147483647 made aero::UniformFractions overflow (n + 1) and then ask for 16 GiB.
  EXPECT_EQ(ErrorsOf("CAERO1,1001,1000,0,2147483647,8,,,1\n"s + kCaeroCont),
            "<string>:1: error: CAERO1 1001 field 5 (NSPAN) = '2147483647': expected at most "
            "10000 equal divisions (a DLM panel needs tens; for an uneven division give an "
            "AEFACT list)");
  EXPECT_EQ(ErrorsOf("CAERO1,1001,1000,0,12,2147483647,,,1\n"s + kCaeroCont),
            "<string>:1: error: CAERO1 1001 field 6 (NCHORD) = '2147483647': expected at most "
            "10000 equal divisions (a DLM panel needs tens; for an uneven division give an "
            "AEFACT list)");
  EXPECT_EQ(ErrorsOf("CAERO1,1001,1000,0,10000,1,,,1\n"s + kCaeroCont), "");  // the bound itself
}

TEST(Hardening, FlfactThruWithAHugeNfIsRefusedWithTheFigure) {
  // Was accepted: `run` grew to 23.5 GB building the list.
  EXPECT_EQ(ErrorsOf("FLFACT,3,300.,THRU,600.,1000000000\n"),
            "<string>:1: error: FLFACT 3 field 6 (NF) = '1000000000': expected at most 10000 "
            "values: the list would hold 1000000000 values (8000000000 bytes for the list "
            "alone, and one flutter loop each)");
  const Deck d = ReadDeckFromString("FLFACT,3,300.,THRU,600.,10000\n");
  EXPECT_EQ(d.flfact.at(3).values.size(), 10000u);
}

TEST(Hardening, FlfactValuesOfAbsurdMagnitudeAreRefusedAtTheirField) {
  // 1e-300 indexed an empty eigen-solution in the PK loop; 1e300 gave roots at 4.9e-324 Hz.
  const std::string rule = "expected 0.0 or a magnitude between 1e-30 and 1e30 (a density ratio, "
                           "Mach number, velocity or reduced frequency in deck units); beyond, "
                           "the flutter matrices overflow or the aerodynamic forces vanish";
  EXPECT_EQ(ErrorsOf("FLFACT,3,1.e-300,400.,500.\n"),
            "<string>:1: error: FLFACT 3 field 3 (Fi) = '1.e-300': " + rule);
  EXPECT_EQ(ErrorsOf("FLFACT,3,400.,1.e300\n"),
            "<string>:1: error: FLFACT 3 field 4 (Fi) = '1.e300': " + rule);
  EXPECT_EQ(ErrorsOf("FLFACT,3,1.e-300,THRU,500.,10\n"),
            "<string>:1: error: FLFACT 3 field 3 (F1) = '1.e-300': " + rule);
  EXPECT_EQ(ErrorsOf("FLFACT,2,0.,0.5,-300.\n"), "");  // Mach 0 and a negative velocity are fine
}

TEST(Hardening, ThruListsAreBoundedBeforeExpansion) {
  // Was expanded: 69 s, 8 GB and 1.23 GB of errors on stderr for a `run`.
  EXPECT_EQ(ErrorsOf("SET1,1,1,THRU,10000000\n"),
            "<string>:1: error: SET1 1 field 5 (IDi) = '10000000': the list would hold 10000000 "
            "ids; a list (with its THRU ranges expanded) may hold at most 1000000 ids (each id is "
            "stored and checked; a longer list would take gigabytes and minutes): split it or "
            "list only the ids that exist");
  EXPECT_NE(ErrorsOf("AELIST,1,1,THRU,2000000000\n").find("may hold at most 1000000 ids"),
            std::string::npos);
  // Two ranges that together pass the bound: one error, on the range that crosses it.
  EXPECT_NE(ErrorsOf("SET1,1,1,THRU,600000,700001,THRU,1400000\n")
                .find("SET1 1 field 8 (IDi) = '1400000': the list would hold 1300000 ids"),
            std::string::npos);
  const Deck d = ReadDeckFromString("SET1,1,1,THRU,1000000\n");  // the bound itself
  EXPECT_EQ(d.set1.at(1).ids.size(), 1000000u);
}

TEST(Hardening, RealsOutOfRangeAreRefusedBothWays) {
  // "1.e-3205470" used to be read as 0.0 while "1e400" was refused: both are now refused,
  // each with its reason; an exact zero with a huge exponent is still zero.
  EXPECT_EQ(ErrorsOf("GRID,1,,1.e-3205470,0.,0.\n"),
            "<string>:1: error: GRID 1 field 4 (X1) = '1.e-3205470': real number out of range: "
            "its magnitude is below 2.2e-308, the smallest normal double, and it is not zero "
            "(it would be read as 0.0 or lose precision); expected 0.0 or a value of magnitude "
            "2.2e-308 ... 1.8e308");
  EXPECT_EQ(ErrorsOf("GRID,1,,1e400,0.,0.\n"),
            "<string>:1: error: GRID 1 field 4 (X1) = '1e400': real number out of range: its "
            "magnitude is above 1.8e308, the largest double; expected a value of magnitude "
            "2.2e-308 ... 1.8e308");
  EXPECT_NE(ErrorsOf("GRID,1,,1.-310,0.,0.\n").find("below 2.2e-308"), std::string::npos);  // subnormal
  EXPECT_NE(ErrorsOf("GRID,1,,-.1-400,0.,0.\n").find("below 2.2e-308"), std::string::npos);
  EXPECT_NE(ErrorsOf("GRID,1,,1000.+306,0.,0.\n").find("above 1.8e308"), std::string::npos);
  const Deck d = ReadDeckFromString("GRID,1,,0.e-5000,2.3-308,-1.7+308\n");
  EXPECT_EQ(d.grids.at(1).x.x(), 0.0);
  EXPECT_EQ(d.grids.at(1).x.y(), 2.3e-308);
  EXPECT_EQ(d.grids.at(1).x.z(), -1.7e308);
}

TEST(Hardening, MkaeroMachNumbersMustBeSubsonicAtTheirCard) {
  // Used to fail late with "AicOptions.mach = 1.5" and no deck line. Supersonic Machs are legal
  // Nastran input: the reader takes them and the catalogue check refuses them, at their card,
  // for the commands that build aerodynamics (a `modes` run does not care).
  EXPECT_EQ(ErrorsOf("MKAERO1,0.5,1.5\n,0.1,0.2\n"), "");
  const Deck d = ReadDeckFromString("MKAERO1,0.5,1.5\n,0.1,0.2\nMKAERO2,0.5,0.1,1.0,0.2\n");
  try {
    CheckSupported(d, SupportScope{});
    FAIL() << "supersonic MKAERO must stop a command that builds aerodynamics";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("MKAERO1 Mach 1.5 (1 time, first at <string>:1): supersonic aerodynamics"),
              std::string::npos) << m;
    EXPECT_NE(m.find("MKAERO2 Mach 1 (1 time, first at <string>:3)"), std::string::npos) << m;
  }
  SupportScope structure_only;
  structure_only.aero = false;
  structure_only.flutter = false;
  EXPECT_NO_THROW(CheckSupported(d, structure_only));
  EXPECT_NE(ErrorsOf("MKAERO2,0.5,-0.1\n").find("expected a reduced frequency >= 0.0"),
            std::string::npos);
  EXPECT_EQ(ErrorsOf("MKAERO1,0.,0.99\n,0.,0.1\n"), "");
}

TEST(Hardening, NulAndEscapeBytesDoNotTruncateOrReachTheTerminal) {
  // Six bad fields, each with a NUL and an ESC sequence: all six errors are reported, escaped.
  std::string deck;
  for (int i = 1; i <= 6; ++i) deck += "GRID," + std::to_string(i) + ",,1.\0\x1b[2J,0.,0.\n"s;
  const std::string e = ErrorsOf(deck);
  EXPECT_EQ(std::count(e.begin(), e.end(), '\n'), 5) << e;
  EXPECT_EQ(e.find('\0'), std::string::npos);
  EXPECT_EQ(e.find('\x1b'), std::string::npos);
  EXPECT_NE(e.find("<string>:6: error: GRID 6 field 4 (X1) = '1.\\x00\\x1b[2J'"), std::string::npos)
      << e;
}

TEST(Hardening, AGarbageDeckGivesABoundedReport) {
  // Every line an error: the report holds the first 100 and counts the rest.
  std::string deck;
  for (int i = 0; i < 20000; ++i) deck += "GRID,x" + std::to_string(i) + ",,a,b,c\n";
  const std::string e = ErrorsOf(deck);
  EXPECT_EQ(std::count(e.begin(), e.end(), '\n'), 100);
  EXPECT_NE(e.find("more errors (the first 100 are shown)"), std::string::npos);
  EXPECT_LT(e.size(), 30000u);
}

}  // namespace
}  // namespace dlmf::bdf
