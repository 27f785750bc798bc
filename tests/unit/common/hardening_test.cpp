// Issue 18 (hardening) in the common module: terminal-safe and bounded diagnostics, the
// memory estimate and budget, temporaries that a later run removes, and pictures that gnuplot
// writes to a staging folder and that are renamed into place only when complete.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "dlmf/common/atomic_file.h"
#include "dlmf/common/error.h"
#include "dlmf/common/gnuplot.h"
#include "dlmf/common/memory.h"

namespace dlmf {
namespace {

namespace fs = std::filesystem;
using namespace std::string_literals;

fs::path ScratchDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path d = fs::temp_directory_path() /
                     ("dlmf_hardening_" + std::to_string(::getpid()) + "_" + info->name());
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string ReadAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int CountTemporaries(const fs::path& dir) {
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (IsTemporaryName(e.path().filename().string())) ++n;
  return n;
}

// --- diagnostics: terminal-safe ------------------------------------------------------------

TEST(EscapeForTerminal, EscapesControlBytesAndKeepsPrintableUtf8) {
  EXPECT_EQ(EscapeForTerminal("a\0b"s), "a\\x00b");
  EXPECT_EQ(EscapeForTerminal("\x1b[31mred"), "\\x1b[31mred");
  EXPECT_EQ(EscapeForTerminal("tab\there\r\n"), "tab\\there\\r\\n");
  EXPECT_EQ(EscapeForTerminal("line 1\nline 2", true), "line 1\nline 2");
  EXPECT_EQ(EscapeForTerminal("\x7f"), "\\x7f");
  // C1 CSI (U+009B, UTF-8 C2 9B), a bidirectional override (U+202E) and invalid UTF-8 bytes.
  EXPECT_EQ(EscapeForTerminal("\xc2\x9b" "2J"), "\\xc2\\x9b2J");
  EXPECT_EQ(EscapeForTerminal("\xe2\x80\xae" "abc"), "\\xe2\\x80\\xaeabc");
  EXPECT_EQ(EscapeForTerminal("\xff\xfe"), "\\xff\\xfe");
  EXPECT_EQ(EscapeForTerminal("\xc3"), "\\xc3");  // truncated sequence
  // The project's own messages use UTF-8 punctuation: kept.
  EXPECT_EQ(EscapeForTerminal("1 … 2 — ½ρV²"), "1 … 2 — ½ρV²");
  // Idempotent: an escaped text has nothing left to escape.
  const std::string once = EscapeForTerminal("x\0\x1b\xff"s);
  EXPECT_EQ(EscapeForTerminal(once), once);
}

TEST(EscapeForTerminal, ANulInAFieldNoLongerTruncatesTheReport) {
  // Six errors, each with a NUL and an escape sequence in the field text: what() holds all six
  // (printed as a C string, the first NUL used to end the report after one of them).
  std::vector<Diagnostic> ds;
  for (int i = 1; i <= 6; ++i)
    ds.push_back(CardFieldError("GRID", i, {"deck.bdf", i}, 3, "X1", "1.\0\x1b]0;owned\x07"s,
                                "expected a real number"));
  const InputError e(std::move(ds));
  const std::string what = e.what();
  EXPECT_EQ(what.size(), std::char_traits<char>::length(e.what()));  // no NUL inside
  for (int i = 1; i <= 6; ++i)
    EXPECT_NE(what.find("deck.bdf:" + std::to_string(i) + ": error: GRID " + std::to_string(i) +
                        " field 3 (X1) = '1.\\x00\\x1b]0;owned\\x07': expected a real number"),
              std::string::npos)
        << what;
  EXPECT_EQ(what.find('\x1b'), std::string::npos);
  // A message-only error that names its place is kept verbatim, made safe all the same.
  const InputError m("f.bdf:3: error: bad \x1b[2J byte");
  EXPECT_STREQ(m.what(), "f.bdf:3: error: bad \\x1b[2J byte");
}

// --- diagnostics: bounded ------------------------------------------------------------------

TEST(DiagnosticList, KeepsTheFirstHundredErrorsAndCountsTheRest) {
  DiagnosticList list;
  for (int i = 0; i < 100000; ++i) list.Error({"garbage.bdf", i + 1}, "not a card");
  EXPECT_EQ(list.ErrorCount(), 100000u);  // every error counts, kept or not
  EXPECT_EQ(list.items().size(), kMaxReportedErrors);
  try {
    list.ThrowIfErrors();
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), kMaxReportedErrors + 1);
    EXPECT_EQ(e.diagnostics().back().Format(),
              "error: ... and 99900 more errors (the first 100 are shown)");
    const std::string what = e.what();
    EXPECT_EQ(std::count(what.begin(), what.end(), '\n'), 100);
  }
}

TEST(DiagnosticList, FoldsIdenticalRepeatsIntoOneLine) {
  DiagnosticList list;
  for (int i = 0; i < 5000; ++i) list.Error({"self.inc", 1}, "the file includes itself");
  list.Error({"self.inc", 2}, "another error");
  EXPECT_EQ(list.ErrorCount(), 5001u);
  try {
    list.ThrowIfErrors();
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "self.inc:1: error: the file includes itself (reported 5000 times)\n"
                 "self.inc:2: error: another error");
  }
}

TEST(DiagnosticList, BoundsWarningsToo) {
  DiagnosticList list;
  for (int i = 0; i < 250; ++i) {
    Diagnostic w;
    w.severity = Diagnostic::Severity::kWarning;
    w.where = {"w.bdf", i + 1};
    w.message = "ignored";
    list.Add(w);
  }
  EXPECT_FALSE(list.HasErrors());
  const auto ws = list.Warnings();
  ASSERT_EQ(ws.size(), kMaxReportedErrors + 1);
  EXPECT_EQ(ws.back().Format(), "warning: ... and 150 more warnings (the first 100 are shown)");
}

TEST(InputError, ALongDiagnosticVectorIsBoundedToo) {
  std::vector<Diagnostic> ds(1000);
  for (auto& d : ds) d.message = "x";
  const InputError e(std::move(ds));
  EXPECT_EQ(e.diagnostics().size(), kMaxReportedErrors + 1);
  EXPECT_NE(std::string(e.what()).find("... and 900 more errors"), std::string::npos);
}

// --- memory estimate and budget ------------------------------------------------------------

TEST(Memory, EstimatesSaturateInsteadOfWrapping) {
  EXPECT_EQ(ComplexAicBytes(96), 16u * 96 * 96);
  EXPECT_EQ(ComplexAicBytes(40000), 25600000000ull);
  EXPECT_EQ(ComplexAicBytes(std::uint64_t{1} << 32), UINT64_MAX);  // 16·2^64 would wrap to 0
  EXPECT_EQ(SaturatingBytes(UINT64_MAX, 2), UINT64_MAX);
  EXPECT_EQ(SaturatingBytes(0, UINT64_MAX), 0u);
  EXPECT_EQ(FormatBytes(512), "512 bytes");
  EXPECT_EQ(FormatBytes(25600000000ull), "25600000000 bytes (23.8 GiB)");
}

TEST(Memory, BudgetComesFromTheCapThenTheEnvironmentThenTheMachine) {
  const MemoryBudget cap = MemoryBudgetFor(1000);
  EXPECT_EQ(cap.limit_bytes, 1000u);
  EXPECT_TRUE(cap.Allows(1000));
  EXPECT_FALSE(cap.Allows(1001));
  EXPECT_EQ(MemoryShortfall(2000, "one complex AIC", cap),
            "one complex AIC needs 2000 bytes (1.95 KiB), more than the 1000 bytes available "
            "(the memory cap given)");
  EXPECT_EQ(MemoryShortfall(10, "x", cap), "");
  std::uint64_t b = 0;
  EXPECT_TRUE(ParseByteSize("8G", &b));
  EXPECT_EQ(b, 8ull << 30);
  EXPECT_TRUE(ParseByteSize("512MiB", &b));
  EXPECT_EQ(b, 512ull << 20);
  EXPECT_TRUE(ParseByteSize("123456", &b));
  EXPECT_EQ(b, 123456u);
  EXPECT_FALSE(ParseByteSize("lots", &b));
  EXPECT_FALSE(ParseByteSize("-5G", &b));
  EXPECT_FALSE(ParseByteSize("5X", &b));
#if defined(__linux__)
  if (!std::getenv("DLMF_MAX_MEMORY")) {
    const MemoryBudget machine = MemoryBudgetFor(0);
    EXPECT_GT(machine.limit_bytes, 0u) << "MemAvailable of /proc/meminfo";
    EXPECT_EQ(machine.source, "MemAvailable in /proc/meminfo");
  }
#endif
}

// --- temporaries and output folders --------------------------------------------------------

TEST(Temporaries, AreTaggedWithThePidAndRemovedOnlyWhenTheirProcessIsGone) {
  const fs::path dir = ScratchDir();
  const std::string mine = TemporaryPath(dir.string(), "a.png");
  EXPECT_TRUE(IsTemporaryName(fs::path(mine).filename().string())) << mine;
  EXPECT_TRUE(IsTemporaryName(fs::path(TemporaryPath(dir.string(), "")).filename().string()));
  EXPECT_FALSE(IsTemporaryName("goland_vgf.png"));
  EXPECT_FALSE(IsTemporaryName(".dlmf-tmp.x.1.a.tmp"));
  // A pid that surely ended: a child that has been reaped.
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ASSERT_GT(child, 0);
  ::waitpid(child, nullptr, 0);
  const fs::path dead_file = dir / (".dlmf-tmp." + std::to_string(child) + ".7.goland.f06.tmp");
  const fs::path dead_dir = dir / "vg" / (".dlmf-tmp." + std::to_string(child) + ".3.d");
  fs::create_directories(dead_dir);
  std::ofstream(dead_dir / "half.png") << "\x89PNG";
  std::ofstream(dead_file) << "half";
  std::ofstream(mine) << "in use";
  std::ofstream(dir / "user.tmp") << "not ours";
  EXPECT_EQ(RemoveStaleTemporaries(dir.string()), 2);
  EXPECT_FALSE(fs::exists(dead_file));
  EXPECT_FALSE(fs::exists(dead_dir));
  EXPECT_TRUE(fs::exists(mine));  // this process's own: never removed
  EXPECT_TRUE(fs::exists(dir / "user.tmp"));
  fs::remove_all(dir);
}

TEST(Temporaries, AnAtomicWriteLeavesNothingBehind) {
  const fs::path dir = ScratchDir();
  WriteStringAtomically((dir / "a.csv").string(), "1,2\n");
  EXPECT_EQ(ReadAll(dir / "a.csv"), "1,2\n");
  EXPECT_THROW(WriteFileAtomically((dir / "b.csv").string(),
                                   [](std::ostream&) { throw InputError("boom"); }),
               InputError);
  EXPECT_FALSE(fs::exists(dir / "b.csv"));
  EXPECT_EQ(CountTemporaries(dir), 0);
  fs::remove_all(dir);
}

TEST(OutputFolder, IsCheckedBeforeAnyWorkWithoutBeingCreated) {
  const fs::path dir = ScratchDir();
  // A folder that can be made is accepted but not made: a command that then fails on its
  // input leaves nothing behind.
  PrepareOutputDirectory((dir / "a" / "b").string());
  EXPECT_FALSE(fs::exists(dir / "a"));
  fs::create_directories(dir / "a");
  PrepareOutputDirectory((dir / "a").string());
  EXPECT_EQ(CountTemporaries(dir), 0);  // the write probe is gone
  std::ofstream(dir / "file") << "x";
  try {
    PrepareOutputDirectory((dir / "file" / "out" / "deeper").string());
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir / "file" / "out" / "deeper").string() +
                  ": error: --out: cannot create the output folder: '" + (dir / "file").string() +
                  "' is a file, not a folder; expected a path whose existing part is a folder");
  }
  EXPECT_THROW(PrepareOutputDirectory((dir / "file").string()), InputError);
  EXPECT_THROW(PrepareOutputFile((dir / "a").string(), "--out"), InputError);  // a folder
  EXPECT_NO_THROW(PrepareOutputFile((dir / "c" / "q.op4").string()));
  EXPECT_THROW(PrepareOutputFile((dir / "file" / "q.op4").string()), InputError);
  fs::remove_all(dir);
}

// --- pictures ------------------------------------------------------------------------------

bool PngComplete(const std::string& bytes) {
  // The IEND chunk: length 0, "IEND", CRC AE 42 60 82 — the last 12 bytes of a whole PNG.
  static const std::string kIend("\x00\x00\x00\x00IEND\xae\x42\x60\x82", 12);
  return bytes.size() > 20 && bytes.compare(0, 4, "\x89PNG") == 0 &&
         bytes.compare(bytes.size() - 12, 12, kIend) == 0;
}

TEST(Gnuplot, PicturesAppearOnlyWhenCompleteAndNothingTemporaryStays) {
  if (!GnuplotAvailable()) GTEST_SKIP() << "gnuplot is not installed";
  const fs::path dir = ScratchDir();
  fs::create_directories(dir / "sub");
  const std::string gp = (dir / "ok.gp").string();
  std::ofstream(gp) << "set terminal pngcairo size 200,150\nset output 'a.png'\nplot sin(x)\n"
                       "unset output\nset terminal svg size 200,150\n"
                       "set output \"sub/b.svg\"\nplot cos(x)\nunset output\n";
  const auto written = RunGnuplot(gp);
  ASSERT_EQ(written.size(), 2u);
  EXPECT_TRUE(PngComplete(ReadAll(dir / "a.png")));
  const std::string svg = ReadAll(dir / "sub" / "b.svg");
  EXPECT_NE(svg.rfind("</svg>"), std::string::npos);
  EXPECT_EQ(CountTemporaries(dir), 0);
  // The kept script is unchanged: it still names the final pictures.
  EXPECT_NE(ReadAll(gp).find("set output 'a.png'"), std::string::npos);

  // A failing script: the first picture is made, then gnuplot stops on an error. The old
  // a.png stays as it was; no new picture, no temporary.
  const std::string before = ReadAll(dir / "a.png");
  const std::string bad = (dir / "bad.gp").string();
  std::ofstream(bad) << "set terminal pngcairo size 200,150\nset output 'a.png'\nplot x*x\n"
                        "unset output\nset output 'c.png'\nplot no_such_function(x)\n";
  try {
    RunGnuplot(bad);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    // gnuplot's message names the kept script, not the staged copy.
    EXPECT_NE(std::string(e.what()).find("gnuplot failed"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find(".dlmf-tmp."), std::string::npos) << e.what();
  }
  EXPECT_EQ(ReadAll(dir / "a.png"), before);
  EXPECT_FALSE(fs::exists(dir / "c.png"));
  EXPECT_EQ(CountTemporaries(dir), 0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace dlmf
