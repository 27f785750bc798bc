// Deck cards → flutter inputs (FLUTTER/FLFACT, TABDMP1/KDAMP) and the modal system.
#include <fmt/format.h>

#include "dlmf/solution/sol145.h"

namespace dlmf::solution {
namespace {


}  // namespace

void Sol145Options::validate() const {
  flutter.validate();
}

flutter::ModalSystem ModalSystemFromModes(const structure::ModeSet& modes) {
  const int n = modes.n_modes();
  flutter::ModalSystem sys;
  sys.M = MatX::Zero(n, n);
  sys.K = MatX::Zero(n, n);
  sys.B = MatX::Zero(n, n);
  if (modes.generalized_mass.size() != static_cast<std::size_t>(n) ||
      modes.generalized_stiffness.size() != static_cast<std::size_t>(n))
    throw InputError(fmt::format("modes ({}): {} modes but {} generalized masses and {} "
                                 "stiffnesses; expected one of each per mode",
                                 modes.source, n, modes.generalized_mass.size(),
                                 modes.generalized_stiffness.size()));
  for (int i = 0; i < n; ++i) {
    sys.M(i, i) = modes.generalized_mass[i];
    sys.K(i, i) = modes.generalized_stiffness[i];
  }
  return sys;
}

flutter::FlutterCase FlutterCaseFromDeck(const bdf::Deck& deck, int sid, double rhoref) {
  auto it = deck.flutter.find(sid);
  if (it == deck.flutter.end())
    throw InputError(fmt::format("{}: error: FMETHOD = {} names no FLUTTER card", deck.path, sid));
  const bdf::Flutter& f = it->second;
  DiagnosticList errors;
  auto list = [&](int id, int field, const char* name) -> std::vector<double> {
    auto l = deck.flfact.find(id);
    if (l == deck.flfact.end()) {
      errors.Add(CardFieldError("FLUTTER", sid, f.where, field, name, std::to_string(id),
                            "FLFACT is not defined; expected the id of an FLFACT list"));
      return {};
    }
    return l->second.values;
  };
  flutter::FlutterCase c;
  c.id = sid;
  c.method = flutter::FlutterMethodFromString(f.method);
  const auto ratios = list(f.dens, 4, "DENS");
  c.machs = list(f.mach, 5, "MACH");
  const auto third = list(f.rfreq, 6, c.method == flutter::FlutterMethod::kK ||
                                              c.method == flutter::FlutterMethod::kKe
                                          ? "RFREQ"
                                          : "VEL");
  errors.ThrowIfErrors();
  for (double r : ratios) c.densities.push_back(r * rhoref);
  if (c.method == flutter::FlutterMethod::kK || c.method == flutter::FlutterMethod::kKe)
    c.reduced_frequencies = third;
  else
    c.velocities = third;
  c.eps = f.eps;
  // K/KE: IMETH as the card says (L linear, S surface spline). PK/PKNL: MSC interpolates with
  // the NASTRAN-95 spline whatever IMETH says — measured on BAH (tests/reference/bah_flutter:
  // the spline reproduces MSC's f06 to ~1e-4 in g, linear misses by ~3e-3).
  const bool k_method = c.method == flutter::FlutterMethod::kK || c.method == flutter::FlutterMethod::kKe;
  c.imeth = (!k_method || f.imeth == "S") ? flutter::KInterpolation::kSurfaceSpline
                                          : flutter::KInterpolation::kLinear;
  if (f.nvalue) c.nvalue = *f.nvalue;
  c.rhoref = rhoref;
  c.validate();
  return c;
}

flutter::StructuralDamping DampingFromDeck(const bdf::Deck& deck, std::optional<int> sdamp) {
  flutter::StructuralDamping d;
  if (!sdamp) return d;
  auto it = deck.tabdmp1.find(*sdamp);
  if (it == deck.tabdmp1.end())
    throw InputError(fmt::format(
        "{}: error: case control SDAMP = {} names no TABDMP1 card; expected a TABDMP1 id",
        deck.path, *sdamp));
  d.enabled = true;
  const auto& t = it->second;
  d.table.type = t.type == "CRIT" ? flutter::DampingType::kCrit
                 : t.type == "Q"  ? flutter::DampingType::kQ
                                  : flutter::DampingType::kG;
  for (const auto& [f, g] : t.points) {
    d.table.f_hz.push_back(f);
    d.table.value.push_back(g);
  }
  auto kd = deck.params.find("KDAMP");
  d.form = (kd != deck.params.end() && kd->second.int1 && *kd->second.int1 < 0)
               ? flutter::DampingForm::kComplexStiffness
               : flutter::DampingForm::kViscous;
  d.table.validate();
  return d;
}

}  // namespace dlmf::solution
