// The BAH wing decks of the shared reference (MSC Nastran SOL 145, from pyNastran's
// models/aero/bah_plane) parse without errors, with the card counts read off the files
// (bah_plane.bdf / bah_plane_qhh.bdf and their INCLUDEs structure_bah.inc, aero_bah.inc,
// interface_bah.inc). Skipped when the reference folder is absent.
#include <gtest/gtest.h>

#include "dlmf/bdf/reader.h"
#include "support/reference_dir.h"

namespace dlmf::bdf {
namespace {

void ExpectBahBulk(const Deck& d) {
  EXPECT_EQ(d.grids.size(), 20u);
  EXPECT_EQ(d.cbar.size(), 5u);
  EXPECT_EQ(d.conm2.size(), 11u);
  EXPECT_EQ(d.rbe2.size(), 5u);
  EXPECT_EQ(d.rbar.size(), 4u);
  EXPECT_EQ(d.pbar.size(), 5u);
  EXPECT_EQ(d.cord2r.size(), 2u);
  ASSERT_EQ(d.set1.size(), 2u);
  EXPECT_EQ(d.set1.at(1001).ids, (std::vector<int>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(d.set1.at(1002).ids, (std::vector<int>{18, 19, 20}));
  ASSERT_EQ(d.spc1.size(), 1u);
  EXPECT_EQ(d.spc1[0].sid, 101);
  EXPECT_EQ(d.spc1[0].components, "1246");
  EXPECT_EQ(d.spc1[0].grids, std::vector<int>{1});
  // MAT1 501: E and NU given, G = E / (2 (1 + NU)) (exact to round-off: relative 1e-15).
  EXPECT_NEAR(d.mat1.at(501).g, 70.0e9 / 2.6, 1e-15 * 70.0e9);
  EXPECT_EQ(d.cbar.at(101).pid, 201);
  EXPECT_EQ(d.cbar.at(101).v, Vec3(0.0, 1.0, -1.0));
  EXPECT_EQ(d.conm2.at(100).inertia(1, 1), 2.0e5);
  EXPECT_EQ(d.eigr.at(401).method, "LAN");
  EXPECT_EQ(d.eigr.at(401).nd.value(), 8);
  EXPECT_EQ(d.eigr.at(401).norm, "MASS");

  ASSERT_TRUE(d.aero.has_value());
  EXPECT_EQ(d.aero->acsid, 2);
  EXPECT_EQ(d.aero->refc, 4.0);
  EXPECT_EQ(d.aero->rhoref, 1.225);
  EXPECT_EQ(d.aero->symxz, 1);
  const Caero1& wing = d.caero1.at(601);
  EXPECT_EQ(wing.nspan, 20);
  EXPECT_EQ(wing.nchord, 10);
  EXPECT_EQ(wing.cp, 2);
  EXPECT_EQ(wing.x12, 5.7);
  const Caero1& tail = d.caero1.at(901);
  EXPECT_EQ(tail.nspan, 7);
  EXPECT_EQ(tail.nchord, 4);
  EXPECT_EQ(tail.cp, 3);
  EXPECT_EQ(d.paero1.count(701), 1u);
  ASSERT_EQ(d.spline2.size(), 2u);
  EXPECT_EQ(d.spline2.at(801).setg, 1001);
  EXPECT_EQ(d.spline2.at(802).cid, 3);
  EXPECT_EQ(d.spline2.at(802).dz, 1.0);

  auto mk = d.MachKPairs();
  ASSERT_EQ(mk.size(), 30u);
  EXPECT_EQ(mk.front(), std::make_pair(0.0, 0.001));
  EXPECT_EQ(mk[8], std::make_pair(0.2, 0.001));
  EXPECT_EQ(mk.back(), std::make_pair(0.2, 10.0));

  ASSERT_EQ(d.flfact.size(), 6u);
  const auto& v3 = d.flfact.at(3).values;
  ASSERT_EQ(v3.size(), 22u);
  EXPECT_EQ(v3.front(), 4774.30);
  EXPECT_EQ(v3[7], 5055.64);  // first value of the first continuation line
  EXPECT_EQ(v3.back(), -5542.34);
  const auto& v6 = d.flfact.at(6).values;
  ASSERT_EQ(v6.size(), 30u);
  // FLFACT THRU with the default FMID is linear; 1e-12 relative covers round-off.
  for (int i = 0; i < 30; ++i) EXPECT_NEAR(v6[i], 30.0 + i * 420.0 / 29.0, 1e-12 * 450.0);
  EXPECT_EQ(d.flfact.at(5).values, std::vector<double>{0.2});
  ASSERT_EQ(d.flutter.size(), 2u);
  EXPECT_EQ(d.flutter.at(502).method, "PK");
  EXPECT_EQ(d.flutter.at(502).rfreq, 6);
  EXPECT_EQ(d.flutter.at(502).imeth, "L");
  EXPECT_EQ(d.flutter.at(502).eps, 1.0e-3);
  const auto& tab = d.tabdmp1.at(2001);
  EXPECT_EQ(tab.type, "G");
  EXPECT_EQ(tab.points, (std::vector<std::pair<double, double>>{{0.0, 0.01}, {100.0, 0.005}}));
  EXPECT_EQ(d.params.at("LMODES").int1.value(), 10);
  EXPECT_EQ(d.params.at("POST").int1.value(), -2);
  EXPECT_TRUE(d.uninterpreted_cards.empty());
  for (const auto& w : d.warnings) ADD_FAILURE() << "unexpected warning: " << w.Format();
}

TEST(BahDeck, BahPlaneBdf) {
  DLMF_REQUIRE_REFERENCE(path, "bah_plane/bah_plane.bdf");
  Deck d = ReadDeck(path);
  ExpectBahBulk(d);
  EXPECT_EQ(d.exec.sol.value(), 145);
  EXPECT_EQ(d.exec.sol_text, "SOL 145");
  const auto& cc = d.case_control;
  EXPECT_EQ(cc.global.title, "BAH WING");
  EXPECT_EQ(cc.global.subtitle, "FLUTTER ANALYSIS");
  EXPECT_EQ(cc.global.label, "PK METHOD");
  ASSERT_EQ(cc.subcases.size(), 1u);  // subcase 2 is commented out in this deck
  auto eff = cc.Effective();
  ASSERT_EQ(eff.size(), 1u);
  EXPECT_EQ(eff[0].id, 1);
  EXPECT_EQ(eff[0].fmethod.value(), 501);
  EXPECT_EQ(eff[0].method.value(), 401);
  EXPECT_EQ(eff[0].spc.value(), 101);
  EXPECT_FALSE(eff[0].sdamp.has_value());
}

TEST(BahDeck, BahPlaneQhhBdfWithDmapAndTwoSubcases) {
  DLMF_REQUIRE_REFERENCE(path, "bah_plane/bah_plane_qhh.bdf");
  Deck d = ReadDeck(path);
  ExpectBahBulk(d);
  EXPECT_EQ(d.exec.sol.value(), 145);
  bool has_alter = false, has_compile = false;
  for (const auto& l : d.exec.lines) {
    has_alter = has_alter || l.rfind("ALTER 'AMP", 0) == 0;
    has_compile = has_compile || l.rfind("COMPILE FLUTTER", 0) == 0;
  }
  EXPECT_TRUE(has_alter);
  EXPECT_TRUE(has_compile);
  auto eff = d.case_control.Effective();
  ASSERT_EQ(eff.size(), 2u);
  EXPECT_EQ(eff[0].id, 1);
  EXPECT_EQ(eff[0].fmethod.value(), 501);
  EXPECT_EQ(eff[1].id, 2);
  EXPECT_EQ(eff[1].fmethod.value(), 502);
  for (const auto& s : eff) {
    EXPECT_EQ(s.method.value(), 401);
    EXPECT_EQ(s.spc.value(), 101);
  }
}

}  // namespace
}  // namespace dlmf::bdf
