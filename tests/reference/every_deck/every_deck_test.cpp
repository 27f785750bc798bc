// Every deck the project ships (examples/) and every public reference deck (../shared/reference)
// through the command a user would type, checking that nothing is reported as unsupported
// physics (issue 11). The only deck that is refused is named here with its reason. README.md.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/reference_dir.h"

namespace {

namespace fs = std::filesystem;

struct Outcome {
  int status = -1;
  std::string err;
};

Outcome Cli(const std::string& args) {
  const fs::path dir = fs::temp_directory_path() / ("dlmf_every_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string cmd = std::string(DLMF_CLI_PATH) + " " + args + " --out " + (dir / "out").string() +
                          " > " + (dir / "stdout.txt").string() + " 2> " + (dir / "stderr.txt").string();
  const int status = std::system(cmd.c_str());
  std::ifstream in(dir / "stderr.txt");
  std::stringstream s;
  s << in.rdbuf();
  fs::remove_all(dir);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, s.str()};
}

void ExpectRunsWithoutUnsupportedPhysics(const std::string& args) {
  const Outcome o = Cli(args);
  EXPECT_EQ(o.status, 0) << args << "\n" << o.err;
  EXPECT_EQ(o.err.find("unsupported"), std::string::npos) << args << "\n" << o.err;
  EXPECT_EQ(o.err.find("not a bulk data card"), std::string::npos) << args << "\n" << o.err;
}

TEST(EveryDeck, BundledExamplesRunWithNothingUnsupported) {
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(DLMF_SOURCE_DIR "/examples")) {
    if (e.path().extension() != ".bdf") continue;
    ExpectRunsWithoutUnsupportedPhysics("run " + e.path().string() + " --no-plot --quiet");
    ++n;
  }
  EXPECT_EQ(n, 4);  // goland.bdf and the three T-tail fin stiffnesses
}

TEST(EveryDeck, MscBahDecksRunWithNothingUnsupported) {
  DLMF_REQUIRE_REFERENCE(bah, "bah_plane/bah_plane.bdf");
  ExpectRunsWithoutUnsupportedPhysics("run " + bah + " --no-plot --quiet");
  ExpectRunsWithoutUnsupportedPhysics("run " + dlmf::testing::ReferencePath("bah_plane/bah_plane_qhh.bdf") +
                                      " --no-plot --quiet");
}

TEST(EveryDeck, ThePlateShellDeckRunsOnItsOp2ModesAndIsRefusedWithoutThem) {
  DLMF_REQUIRE_REFERENCE(deck, "plate_pknl/0012_flutter.bdf");
  const std::string op2 = dlmf::testing::ReferencePath("plate_pknl/0012_flutter.op2");
  // The structure is a CQUAD4/PSHELL plate (issue 12): not used when the modes come from the
  // OP2 of the same model.
  ExpectRunsWithoutUnsupportedPhysics("run " + deck + " --modes " + op2 + " --no-plot --quiet");
  const Outcome own = Cli("run " + deck + " --no-plot --quiet");
  EXPECT_EQ(own.status, 2);
  EXPECT_NE(own.err.find("CQUAD4 (84 times"), std::string::npos) << own.err;
}

TEST(EveryDeck, TheNxBeamDeckIsRefusedForItsCrossSectionLibrariesOnly) {
  DLMF_REQUIRE_REFERENCE(deck, "beam_modes_nx/beam_modes.dat");
  // PBARL and PBEAML (the cross-section libraries) are issue 12; its orphan PROD is ignored.
  const Outcome o = Cli("modes " + deck + " --no-plot");
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find("the deck holds 2 inputs"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("PBARL (1 time"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("PBEAML (1 time"), std::string::npos) << o.err;
}

}  // namespace
