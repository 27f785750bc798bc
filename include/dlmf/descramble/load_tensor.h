// dlmf/descramble/load_tensor.h — interference-partitioned strip loads, factors and the
// factored generalized forces of the Modal Descrambling Factoring Method (Suciu et al.
// 2013 [seed], Eqs. 2-5; design.md §5; docs/descramble.md).
//
// Load tensor (per Mach, k). For every source component m, motion μ ∈ {h, α, β, δ, c} and
// mode j: downwash w^{m,μ}_j (dlmf/gaf/box_motion.h Downwash of MotionPart(m, μ)), nonzero
// only on the boxes of m; ΔCp = D⁻¹ w for all n_components × 5 × n_modes right-hand sides from
// ONE factorization (seed Eq. 2); box forces per unit q F_b = ΔCp_b A_b; on every receiving
// strip s (x_b = force-point x):
//   L = Σ_b F_b,  M = Σ_b F_b (x_b − x_r),  T = Σ_{b on cs or tab} F_b (x_b − x_h),
//   Q = Σ_{b on tab} F_b (x_b − x_t)
// stored as F[s][m][r][μ][j] (complex), plus the total unfactored box forces per mode.
// Evaluation (adjoint): each strip load is a linear functional gᵀ ΔCp of the pressures, so the
// tensor is G D⁻¹ W = (D⁻ᵀ Gᵀ)ᵀ W: one transposed solve per nonzero functional (L and M on
// every strip, T where a control surface or tab is, Q where a tab is). A rigid motion's
// downwash is the unit motion's downwash times the strip's dof, so its loads are strip sums
// of X = D⁻ᵀ Gᵀ against the unit downwash times the dof (no product with the modes); the
// camber's are one product per component of X on its boxes with its camber downwash. Plus
// the n_modes forward solves of the whole modes for box_force_total. Same numbers as the
// forward route (all n_components × 5 × n_modes solves) to round-off, at a fraction of the
// solves (benchmarks/README.md).
// Generalized forces (receiving mode i, source mode j):
//   Q_ij = Σ_s Σ_r d[s][r][i] · Σ_m ( Σ_{μ≠c} a[s][m](r, μ) F[s][m][r][μ][j] + F[s][m][r][c][j] )
//          + Σ_b c_i(x_b) F^{total}_{b,j}
// with d = (h, α, β, δ) of receiving mode i and c_i(x_b) its camber at the force points. The
// camber-source loads and the camber-receiving work stay unfactored (seed Eq. 4). With every
// factor 1, Q_ij = Σ_b z_{f,i}(b) F_{b,j} = Z_fᵀ diag(A) D⁻¹ W: the standard Q_hh (seed Eq. 5),
// because the five motions add up to the mode exactly and (h, α, β, δ) are the
// work-conjugates of (L, M, T, Q).
// Camber discarded: the camber motion is removed as source and as receiver (μ = c columns and
// the camber work dropped). Stacked factoring (Nastran WKK-like, the seed's comparison mode):
// one factor per strip and load on the total, F'_r = b[s](r) · Σ_{m, μ (all five)} F_r^{m,μ};
// the camber work stays unfactored.
// Q is linear in every factor: ∂Q_ij/∂a[s][m](r,μ) = d[s][r][i] · F[s][m][r][μ][j]
// (FactorDerivative).
// Shapes: Q is n_modes × n_modes, row = receiving mode, column = source mode (as gaf.h).
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "dlmf/aero/aic.h"
#include "dlmf/aero/aic_solver.h"
#include "dlmf/descramble/descramble.h"

namespace dlmf::descramble {

struct LoadTensor {
  double mach = 0, k = 0;
  int n_strips = 0, n_components = 0, n_modes = 0;
  std::vector<cplx> data;   ///< F[s][m][r][μ][j], j fastest
  MatXc box_force_total;    ///< n_boxes × n_modes, F_b of the whole mode (unfactored)
  std::size_t Index(int s, int m, int r, int mu, int j) const {
    return ((((static_cast<std::size_t>(s) * n_components + m) * kNumLoads + r) * kNumMotions +
             mu) * n_modes) + j;
  }
  cplx operator()(int s, int m, int r, int mu, int j) const { return data[Index(s, m, r, mu, j)]; }
  cplx& operator()(int s, int m, int r, int mu, int j) { return data[Index(s, m, r, mu, j)]; }
};

/// Builds the tensor with the given factored AIC (one factorization, all right-hand sides).
LoadTensor ComputeLoadTensor(const aero::Mesh& mesh, const StripModel& strips,
                             const Descrambled& d, const aero::AicSolver& solver, double mach,
                             double k);
/// Builds D(M, k) with `aic` (its mach and k used), factors it once, and calls the above.
LoadTensor ComputeLoadTensor(const aero::Mesh& mesh, const StripModel& strips,
                             const Descrambled& d, const aero::AicOptions& aic);

/// Factors a[s][m] at one reduced frequency: 4 × 4, rows r = L, M, T, Q; columns
/// μ = h, α, β, δ. Complex so that a factor may carry a phase (real factors: imaginary part 0;
/// a real factor scales the real and imaginary parts of a load alike, seed Eq. 4).
/// k-dependent factors are evaluated into one FactorSet per k (dlmf/descramble/factor_table.h).
struct FactorSet {
  int n_strips = 0, n_components = 0;
  std::vector<Eigen::Matrix4cd> a;  ///< index s · n_components + m
  static FactorSet Ones(int n_strips, int n_components);
  Eigen::Matrix4cd& at(int s, int m) {
    return a[static_cast<std::size_t>(s) * n_components + m];
  }
  const Eigen::Matrix4cd& at(int s, int m) const {
    return a[static_cast<std::size_t>(s) * n_components + m];
  }
};

/// Stacked factors b[s](r), one per strip and load (complex, as FactorSet).
struct StackedFactors {
  std::vector<Eigen::Vector4cd> b;
  static StackedFactors Ones(int n_strips);
};

enum class CamberMode { kKeep, kDiscard };

/// Q_hh(a) from the tensor (no new AIC); see the header comment.
MatXc AssembleQhh(const Descrambled& d, const LoadTensor& t, const FactorSet& a,
                  CamberMode camber = CamberMode::kKeep);

/// Q_hh with stacked factoring.
MatXc AssembleQhhStacked(const Descrambled& d, const LoadTensor& t, const StackedFactors& b);

/// ∂Q/∂a[s][m](r, μ) (μ ∈ h, α, β, δ): the outer product d[s][r][·] ⊗ F[s][m][r][μ][·].
MatXc FactorDerivative(const Descrambled& d, const LoadTensor& t, int s, int m, int r, int mu);

}  // namespace dlmf::descramble
