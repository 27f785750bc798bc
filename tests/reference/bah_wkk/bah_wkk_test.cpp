// DMI WKK on the BAH wing (MSC's deck, shared reference): WKK = 0.5 on every row of the k-set
// halves the box forces, so it must move the flutter point exactly to where half the density
// puts it — MSC's SOL 145 carries ρ·Q_hh in the PK equation and Q_kk = W_kk S_kj A_jj⁻¹ D_jk
// (MSC Aeroelastic Analysis User's Guide §3). README.md in this folder.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "dlmf/solution/sol145.h"
#include "support/reference_dir.h"

namespace dlmf {
namespace {

namespace fs = std::filesystem;

/// bah_plane_qhh.bdf with absolute INCLUDEs, velocities of subcase 2 to 900 m/s (half the
/// density flutters near 560 m/s), `density` as subcase 2's ratio and `extra` bulk data.
std::string WriteVariant(const std::string& ref_deck, const fs::path& out, const std::string& density,
                         const std::string& extra) {
  std::ifstream in(ref_deck);
  std::stringstream s;
  s << in.rdbuf();
  std::string t = s.str();
  const std::string dir = fs::path(ref_deck).parent_path().string();
  t = std::regex_replace(t, std::regex("INCLUDE '([^']+)'"), "INCLUDE '" + dir + "/$1'");
  const auto rep = [&](const std::string& from, const std::string& to) {
    const auto p = t.find(from);
    EXPECT_NE(p, std::string::npos) << from;
    if (p != std::string::npos) t.replace(p, from.size(), to);
  };
  rep("FLFACT,4,1. $density", "FLFACT,4," + density + " $density");
  rep("FLFACT,6,30., THRU, 450., 30", "FLFACT,6,30., THRU, 900., 59");
  t.insert(t.rfind("ENDDATA"), extra);
  std::ofstream(out) << t;
  return out.string();
}

TEST(BahWkk, HalfWeightsOnEveryBoxFlutterWhereHalfTheDensityDoes) {
  DLMF_REQUIRE_REFERENCE(deck, "bah_plane/bah_plane_qhh.bdf");
  const fs::path dir = fs::temp_directory_path() / ("dlmf_bah_wkk_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const int n = solution::PrepareModalAero(deck).aero.mesh.size();  // 228 boxes
  const std::string wkk = "DMI,WKK,0,3,1,,," + std::to_string(2 * n) + ",1\nDMI,WKK,1,1,0.5,THRU," +
                          std::to_string(2 * n) + "\n";
  const auto full = solution::RunSol145(WriteVariant(deck, dir / "full.bdf", "1.", ""));
  const auto weighted = solution::RunSol145(WriteVariant(deck, dir / "wkk.bdf", "1.", wkk));
  const auto half = solution::RunSol145(WriteVariant(deck, dir / "half.bdf", "0.5", ""));
  fs::remove_all(dir);
  ASSERT_EQ(full.flutter.size(), 2u);
  const auto& f = full.flutter[1].critical;
  const auto& w = weighted.flutter[1].critical;
  const auto& h = half.flutter[1].critical;
  ASSERT_TRUE(f && w && h);
  // Full density: the f06's point (bah_flutter README: 394.0 m/s, 3.178 Hz; 0.1 %).
  EXPECT_NEAR(f->velocity, 394.0, 0.4);
  // WKK = 0.5 and density ratio 0.5 are one PK equation: equal to the iteration's round-off.
  EXPECT_NEAR(w->velocity, h->velocity, 1e-9 * h->velocity);
  EXPECT_NEAR(w->freq_hz, h->freq_hz, 1e-9 * h->freq_hz);
  EXPECT_EQ(w->point, h->point);
  // Less aerodynamic force, higher flutter speed.
  EXPECT_GT(w->velocity, 1.2 * f->velocity);
}

}  // namespace
}  // namespace dlmf
