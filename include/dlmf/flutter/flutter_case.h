// dlmf/flutter/flutter_case.h — one flutter case (the FLUTTER card with its FLFACT lists)
// and the solver options.
//
// Source: MSC Nastran Quick Reference Guide, FLUTTER and FLFACT; MSC Nastran Aeroelastic
// Analysis User's Guide ch. 2.6 (PK, PKNL, K, KE). NASTRAN-95 mis/fa1.f builds the loop list
// (PK: every density × Mach × velocity, velocity innermost).
//
// Departures: densities are ACTUAL densities (the caller multiplies the FLFACT ratios by
// AERO RHOREF; rhoref is kept only to print DENSITY RATIO). NVALUE = 0 keeps n roots (the
// number of modes), as Nastran's default; PK/PKNL roots are selected as NASTRAN-95 FA1PKE does
// (pk_method.h).
#pragma once

#include <string>
#include <vector>

namespace dlmf::flutter {

enum class FlutterMethod { kPk, kPknl, kK, kKe };
/// IMETH for the k-interpolation of Qᴿ and Qᴵ/k (PK/PKNL) or Q (K/KE between table k).
enum class KInterpolation {
  kSurfaceSpline,  ///< NASTRAN-95 FA1PKI: basis |ki−kj|³ + (ki+kj)³ plus a constant
  kLinear,         ///< piecewise linear in k, linear extrapolation beyond the table
};
/// How the GAF table is read at a Mach number not in the table.
enum class MachSelection {
  kNearest,  ///< NASTRAN-95 FA1PKI: the table Mach closest to the requested one
  kLinear,   ///< linear between the two bracketing table Machs (same k lists required)
};

std::string ToString(FlutterMethod m);                    // "PK", "PKNL", "K", "KE"
FlutterMethod FlutterMethodFromString(const std::string& s);  // throws InputError

struct FlutterCase {
  int id = 1;                         ///< FLUTTER SID (printed as SUBCASE)
  FlutterMethod method = FlutterMethod::kPk;
  std::vector<double> densities;      ///< actual densities (ratio × RHOREF), > 0
  std::vector<double> machs;          ///< >= 0
  std::vector<double> velocities;     ///< PK/PKNL; negative = eigenvectors wanted (|V| used)
  std::vector<double> reduced_frequencies;  ///< K/KE: k list (> 0)
  double eps = 1e-3;                  ///< |k_est − k| < eps (absolute, as NASTRAN-95 FA1PKE)
  KInterpolation imeth = KInterpolation::kSurfaceSpline;
  double threshold_g = 0.0;           ///< flutter where g crosses this upward
  int nvalue = 0;                     ///< PK roots kept per loop (<= n); 0 = n
  double rhoref = 1.0;                ///< only for printing DENSITY RATIO = ρ/rhoref
  /// Where the velocity list came from, for messages (e.g. "FLFACT 3 (goland.bdf:121)");
  /// empty: messages name FlutterCase.velocities[i] and FLUTTER <id>.
  std::string velocity_source;

  /// Throws InputError naming the field: empty lists, PKNL lists of unequal length,
  /// non-positive density, eps <= 0, ... Velocities (PK/PKNL): finite and nonzero, and the
  /// dynamic pressure ½ρV² of every density must be a finite normal double (below 1.8e308,
  /// at least 2.2e-308): beyond, the PK matrices K − ½ρV²Qᴿ are infinite (V = 1e300 gave
  /// roots at 4.9e-324 Hz) or the aerodynamics vanish while b/V overflows (V = 1e-300).
  void validate() const;
};

struct FlutterOptions {
  MachSelection mach_selection = MachSelection::kNearest;
  int max_iterations = 10;      ///< NASTRAN-95 NIT; then least-squares fixed point on k
  double noise_g = 1e-6;        ///< roots whose |g| never exceeds this are not flutter
  bool track_roots = true;      ///< eigenvector correlation between loops (else Nastran order)
  double tracking_eigenvalue_weight = 0.1;  ///< cost = (1 − MAC) + w·|Δp|/max|p| − margin·[same index]
  /// Bonus for keeping root j on root j (Nastran order) — re-pair only for a MAC gain above it.
  double tracking_identity_margin = 0.5;
  double real_root_tolerance = 1e-9;        ///< |Im p| <= tol·|p| counts as real (complex K)
  /// PK trial k: continue the root by Newton on the quadratic eigenproblem (true) or take it
  /// from the full eigen-solution each time (false, the reference; same roots, ~8× slower).
  bool newton_continuation = true;
  void validate() const;
};

}  // namespace dlmf::flutter
