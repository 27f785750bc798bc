// FlutterCase / FlutterOptions validation and method names (flutter_case.h).
#include "dlmf/flutter/flutter_case.h"

#include <cmath>
#include <limits>

#include "detail_error.h"

namespace dlmf::flutter {

using detail::BadField;
using detail::Num;

std::string ToString(FlutterMethod m) {
  switch (m) {
    case FlutterMethod::kPk: return "PK";
    case FlutterMethod::kPknl: return "PKNL";
    case FlutterMethod::kK: return "K";
    case FlutterMethod::kKe: return "KE";
  }
  return "?";
}

FlutterMethod FlutterMethodFromString(const std::string& s) {
  if (s == "PK") return FlutterMethod::kPk;
  if (s == "PKNL") return FlutterMethod::kPknl;
  if (s == "K") return FlutterMethod::kK;
  if (s == "KE") return FlutterMethod::kKe;
  BadField("FlutterCase.method", s, "expected PK, PKNL, K or KE");
}

static void CheckList(const std::vector<double>& v, const std::string& name, bool positive,
                      bool nonzero) {
  if (v.empty()) BadField("FlutterCase." + name, "", "the list is empty: give at least one value");
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string f = fmt::format("FlutterCase.{}[{}]", name, i);
    if (!std::isfinite(v[i])) BadField(f, Num(v[i]), "must be finite");
    if (positive && !(v[i] > 0.0)) BadField(f, Num(v[i]), "must be > 0");
    if (!positive && !(v[i] >= 0.0) && !nonzero) BadField(f, Num(v[i]), "must be >= 0");
    if (nonzero && v[i] == 0.0) BadField(f, Num(v[i]), "must be nonzero (the sign only asks for eigenvectors)");
  }
}

// Each velocity: finite, nonzero, and ½ρV² a finite normal number for the densities it is
// flown at (every density for PK, its own for PKNL). Named by the velocity list's source.
static void CheckVelocities(const FlutterCase& c) {
  auto where = [&](std::size_t i) {
    return c.velocity_source.empty() ? fmt::format("FlutterCase.velocities[{}]", i)
                                     : fmt::format("{} value {}", c.velocity_source, i + 1);
  };
  const std::string owner = fmt::format("FLUTTER {} (VEL list)", c.id);
  if (c.velocities.empty())
    BadField(c.velocity_source.empty() ? "FlutterCase.velocities" : c.velocity_source, "",
             owner + ": the list is empty: give at least one velocity");
  for (std::size_t i = 0; i < c.velocities.size(); ++i) {
    const double v = c.velocities[i];
    if (!std::isfinite(v) || v == 0.0)
      BadField(where(i), Num(v), owner + ": a velocity must be finite and nonzero (a negative "
                                         "one only asks for eigenvectors)");
    const bool pknl = c.method == FlutterMethod::kPknl && i < c.densities.size();
    for (std::size_t j = 0; j < c.densities.size(); ++j) {
      if (pknl && j != i) continue;
      const double rho = c.densities[j];
      const double q = 0.5 * rho * v * v;
      if (!std::isfinite(q))
        BadField(where(i), Num(v),
                 fmt::format("{}: the dynamic pressure ½ρV² = ½·{}·V² overflows a double (above "
                             "1.8e308): the PK matrices K − ½ρV²Qᴿ would be infinite and every root "
                             "meaningless; expected a velocity in deck units of magnitude below {}",
                             owner, Num(rho), Num(std::sqrt(2.0 / rho) * std::sqrt(std::numeric_limits<double>::max()))));
      if (q < std::numeric_limits<double>::min())
        BadField(where(i), Num(v),
                 fmt::format("{}: the dynamic pressure ½ρV² = ½·{}·V² underflows a double "
                             "(below 2.2e-308): the aerodynamic forces would vanish while "
                             "k = b·Im(p)/V overflows; expected a velocity in deck units of "
                             "magnitude above {}",
                             owner, Num(rho), Num(std::sqrt(2.0 / rho) * std::sqrt(std::numeric_limits<double>::min()))));
    }
  }
}

void FlutterCase::validate() const {
  CheckList(densities, "densities", true, false);
  CheckList(machs, "machs", false, false);
  if (method == FlutterMethod::kPk || method == FlutterMethod::kPknl) {
    CheckVelocities(*this);
  } else {
    CheckList(reduced_frequencies, "reduced_frequencies", true, false);
  }
  if (method == FlutterMethod::kPknl) {
    if (densities.size() != velocities.size() || machs.size() != velocities.size())
      BadField("FlutterCase.velocities", std::to_string(velocities.size()),
               fmt::format("PKNL takes DENS, MACH, VEL as parallel lists of equal length "
                           "(densities {}, machs {}, velocities {})",
                           densities.size(), machs.size(), velocities.size()));
  }
  if (!(eps > 0.0)) BadField("FlutterCase.eps", Num(eps), "the k convergence tolerance must be > 0");
  if (nvalue < 0) BadField("FlutterCase.nvalue", std::to_string(nvalue), "must be >= 0 (0 = the number of modes)");
  if (!(rhoref > 0.0)) BadField("FlutterCase.rhoref", Num(rhoref), "must be > 0");
  if (!std::isfinite(threshold_g)) BadField("FlutterCase.threshold_g", Num(threshold_g), "must be finite");
}

void FlutterOptions::validate() const {
  if (max_iterations < 1)
    BadField("FlutterOptions.max_iterations", std::to_string(max_iterations), "must be >= 1");
  if (!(noise_g >= 0.0)) BadField("FlutterOptions.noise_g", Num(noise_g), "must be >= 0");
  if (!(tracking_identity_margin >= 0.0))
    BadField("FlutterOptions.tracking_identity_margin", Num(tracking_identity_margin), "must be >= 0");
  if (!(tracking_eigenvalue_weight >= 0.0))
    BadField("FlutterOptions.tracking_eigenvalue_weight", Num(tracking_eigenvalue_weight), "must be >= 0");
  if (!(real_root_tolerance >= 0.0))
    BadField("FlutterOptions.real_root_tolerance", Num(real_root_tolerance), "must be >= 0");
}

}  // namespace dlmf::flutter
