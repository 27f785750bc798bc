// Issue 18 (hardening) in the mesh builder: the box count and the memory of one complex AIC
// (16·N² bytes) are estimated from the CAERO1 cards before any box is made, and a mesh whose
// AIC would not fit the budget is refused with the figure and the cards; box-id and division
// arithmetic cannot overflow.
#include <gtest/gtest.h>

#include <climits>
#include <string>

#include "dlmf/aero/caero_mesh.h"
#include "dlmf/aero/panel.h"
#include "dlmf/bdf/reader.h"
#include "dlmf/common/memory.h"
#include "dlmf/model/frames.h"

namespace dlmf::aero {
namespace {

// A 200 × 200 wing (40000 boxes) and a 10 × 10 tail (100 boxes).
const char* kBigDeck =
    "AERO,0,,6.0,1.0\n"
    "CAERO1,1001,1000,0,200,200,,,1\n"
    ",0.,0.,0.,6.0,0.,20.,0.,6.0\n"
    "CAERO1,50001,1000,0,10,10,,,2\n"
    ",30.,0.,0.,2.0,30.,5.,0.,2.0\n"
    "PAERO1,1000\n";

std::string ErrorOf(const bdf::Deck& deck, std::uint64_t cap) {
  try {
    MeshBuildOptions o;
    o.memory_cap_bytes = cap;
    BuildAeroModel(deck, model::Frames::Build(deck), o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MeshMemory, TheBoxCountAndAicBytesAreKnownBeforeTheMeshIsBuilt) {
  const bdf::Deck deck = bdf::ReadDeckFromString(kBigDeck, "big.bdf");
  const MeshSizeEstimate est = EstimateMeshSize(deck);
  EXPECT_EQ(est.boxes, 40100u);
  EXPECT_EQ(est.aic_bytes, ComplexAicBytes(40100));
  EXPECT_EQ(est.aic_bytes, 16ull * 40100 * 40100);
  ASSERT_EQ(est.panels.size(), 2u);
  EXPECT_EQ(est.panels[0].boxes, 40000u);
  EXPECT_EQ(est.panels[1].where.line, 4);
}

TEST(MeshMemory, AMeshWhoseAicDoesNotFitIsRefusedWithTheFigureAndTheCards) {
  const bdf::Deck deck = bdf::ReadDeckFromString(kBigDeck, "big.bdf");
  EXPECT_EQ(ErrorOf(deck, std::uint64_t{1} << 30),
            "big.bdf:2: error: CAERO1 1001: 200 x 200 = 40000 of the mesh's 40100 boxes: one "
            "complex AIC of N = 40100 boxes (16·N² bytes) needs 25728160000 bytes (24 GiB), "
            "more than the 1073741824 bytes (1 GiB) available (the memory cap given); expected "
            "fewer boxes (NSPAN, NCHORD or the LSPAN/LCHORD AEFACT lists)\n"
            "big.bdf:4: error: CAERO1 50001: 10 x 10 = 100 of the mesh's 40100 boxes (see above)");
  // A budget that holds it: the mesh is built (the boxes alone are a few MB).
  EXPECT_EQ(ErrorOf(deck, std::uint64_t{30} << 30), "");
}

TEST(MeshMemory, ADeckBuiltInCodeWithHugeDivisionsIsRefusedWithoutAllocating) {
  // The reader bounds NSPAN to 10000; a Deck filled in code is checked by the builder too.
  bdf::Deck deck = bdf::ReadDeckFromString(kBigDeck, "big.bdf");
  deck.caero1.at(1001).nspan = INT_MAX;
  const std::string e = ErrorOf(deck, 0);  // the machine's memory (or DLMF_MAX_MEMORY)
  if (MemoryBudgetFor(0).limit_bytes > 0) {
    EXPECT_NE(e.find("CAERO1 1001: 2147483647 x 200 = 429496729400 of the mesh's 429496729500 "
                     "boxes: one complex AIC of N = 429496729500 boxes (16·N² bytes) needs more "
                     "than 1.8e19 bytes"),
              std::string::npos)
        << e;
  }
  // Even with no memory limit, the division bound stops it before UniformFractions.
  EXPECT_NE(ErrorOf(deck, UINT64_MAX).find("CAERO1 1001 field 5 (NSPAN) = '2147483647': "
                                           "expected at most 10000 equal divisions"),
            std::string::npos);
}

TEST(MeshMemory, BoxIdsThatWouldOverflowAnIntAreRefused) {
  PanelSpec p;
  p.eid = INT_MAX - 10;
  p.span_fractions = UniformFractions(4);
  p.chord_fractions = UniformFractions(4);  // 16 boxes: ids up to INT_MAX + 5
  try {
    p.validate();
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("box ids 2147483637 ... 2147483652 (EID + NSPAN·NCHORD "
                                         "− 1) exceed the largest id 2147483647"),
              std::string::npos)
        << e.what();
  }
  p.eid = INT_MAX - 15;  // the last id is INT_MAX itself: fine
  EXPECT_NO_THROW(p.validate());
  EXPECT_EQ(DividePanel(p).back().id, INT_MAX);
}

}  // namespace
}  // namespace dlmf::aero
