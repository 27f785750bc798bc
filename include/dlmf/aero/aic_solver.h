// dlmf/aero/aic_solver.h — one LU factorization of D(M,k), many right-hand sides.
//
// Solves D ΔCp = w (dlmf/aero/aic.h conventions) with one LU factorization with partial
// pivoting (Anderson et al., LAPACK Users' Guide, 3rd ed., 1999) and zgetrs per batch of
// right-hand sides (design.md §4: modes × components × descrambled motions share it).
// The LU is either LAPACK's zgetrf or the project's blocked LU with look-ahead
// (src/aero/lu_blocked.cpp, docs/lu.md: same output format, so zgetrs and zgecon work on
// either; zgetrf's rate, on the OpenMP pool the assembly uses, bitwise the same factors for
// any thread count).
// Shapes: D is N × N; rhs is N × m (any m >= 1); Solve returns N × m pressures ΔCp.
// Box forces per unit dynamic pressure: F_j = ΔCp_j A_j along n_j at the force point
// (1/4 chord, mid-span), in the deck's area units.
// Threads: the BLAS thread count used by zgetrf/zgetrs is set from Options::blas_threads
// (0 = leave the BLAS default) — OpenBLAS's own pool. The blocked LU and solves of at least
// 4 right-hand sides per thread (8 transposed) instead run an OpenMP team of that many
// threads (0 = the BLAS default count), column blocks side by side, with OpenBLAS set to one thread meanwhile, so
// the two pools never oversubscribe the cores. The factors do not depend on the team; a
// solve's columns do to round-off only (which columns share a BLAS call changes its kernel
// edges: under 1e-15 relative between 1 and 2 threads).
#pragma once

#include <memory>
#include <utility>
#include <vector>

#include "dlmf/aero/mesh.h"
#include "dlmf/common/types.h"

namespace dlmf::aero {

/// Which LU factorization AicSolver uses.
enum class LuMethod {
  kAuto,     ///< the blocked LU (kBlocked)
  kBlocked,  ///< BlockedLu below
  kZgetrf,   ///< LAPACK zgetrf (OpenBLAS): the fallback, same output format
};

struct AicSolverOptions {
  int blas_threads = 0;  ///< threads for the factorization (0 = the BLAS default count)
  LuMethod lu = LuMethod::kAuto;
  int lu_block = 0;      ///< panel width of the blocked LU (0 = BlockedLuBlockSize)
  void validate() const;
};

class AicSolver {
 public:
  using Options = AicSolverOptions;
  /// Factors a copy of D. Throws InputError if D is not square or exactly singular
  /// (INFO > 0 of the factorization names the zero pivot).
  explicit AicSolver(const MatXc& D) : AicSolver(D, AicSolverOptions{}) {}
  AicSolver(const MatXc& D, const AicSolverOptions& options);
  /// Factors D in place, no copy (D is left empty); `AicSolver s(BuildAic(mesh, o))` takes
  /// this one.
  explicit AicSolver(MatXc&& D) : AicSolver(std::move(D), AicSolverOptions{}) {}
  AicSolver(MatXc&& D, const AicSolverOptions& options);

  /// ΔCp = D⁻¹ rhs for every column of rhs (rhs.rows() must equal size()). rhs by value:
  /// pass an rvalue (std::move) and the solve runs in its storage, no fresh N × m buffer.
  MatXc Solve(MatXc rhs) const;
  /// The same solve, all columns in one zgetrs on the calling thread with the BLAS threads as
  /// they are: for a caller that runs it as one task of its own OpenMP team, OpenBLAS set to
  /// one thread (the load tensor overlaps it with its strip sums).
  MatXc SolveOnCallingThread(MatXc rhs) const;
  /// X = D⁻ᵀ rhs (plain transpose, no conjugate), same factors: the adjoint solve. A linear
  /// functional of the pressures gᵀ ΔCp equals (D⁻ᵀ g)ᵀ w for every downwash w, so a few
  /// functionals of many right-hand sides cost one solve per functional. The Uᵀ half runs
  /// by row panels and a column joins at the panel of its first nonzero row (local
  /// functionals, one strip each, skip about two thirds of it); the columns, sorted by that
  /// row, are dealt out to the OpenMP team in turn so every member gets the same mix.
  MatXc SolveTransposed(MatXc rhs) const;

  int size() const { return static_cast<int>(lu_.rows()); }
  /// Reciprocal condition estimate in the 1-norm (zgecon), for diagnostics. Computed on the
  /// first call (it costs ~10-20 % of a factorization and nothing in the pipeline needs it);
  /// thread-safe.
  double RcondEstimate() const;
  /// The factorization actually used (kBlocked or kZgetrf), for tests and diagnostics.
  LuMethod MethodUsed() const { return method_used_; }
  /// Threads the factorization ran on (options.blas_threads, or the BLAS default count).
  int FactorThreads() const { return factor_threads_; }

 private:
  void Factor(const AicSolverOptions& options);
  void CheckRightHandSide(const MatXc& rhs, const char* who) const;
  /// Splits columns [0, m) into `blocks` contiguous blocks and calls solve(first, count) for
  /// each, side by side on an OpenMP team of `team` (OpenBLAS single-threaded meanwhile).
  template <class BlockSolve>
  void ForEachColumnBlock(int m, int blocks, int team, BlockSolve&& solve) const;

  struct Rcond;  // lazily computed estimate, shared by copies (same factors)
  MatXc lu_;
  std::vector<int> ipiv_;
  double anorm_ = 0.0;  // 1-norm of D
  std::shared_ptr<Rcond> rcond_;
  int blas_threads_ = 0;
  LuMethod method_used_ = LuMethod::kZgetrf;
  int factor_threads_ = 1;
};

/// Box forces per unit dynamic pressure, F_j = ΔCp_j A_j (same shape as dcp).
MatXc BoxForces(const Mesh& mesh, const MatXc& dcp);

/// Blocked right-looking LU with partial pivoting of the n × n column-major matrix a (leading
/// dimension lda >= n) in LAPACK zgetrf's output format: unit lower L and U overwrite a,
/// ipiv[i] (1-based) is the row interchanged with row i+1, applied in order i = 0..n-1.
/// Returns zgetrf's INFO (0, or the 1-based index of the first exactly zero pivot; the
/// factorization is completed anyway). Panels of `block` columns (0 = BlockedLuBlockSize)
/// factored recursively; depth-1 look-ahead on an OpenMP team of `threads`. Every BLAS call
/// inside must run single-threaded: the caller sets OpenBLAS to one thread (AicSolver does).
int BlockedLu(int n, cplx* a, int lda, int* ipiv, int block = 0, int threads = 1);
/// The default panel width of BlockedLu for an n × n matrix.
int BlockedLuBlockSize(int n, int threads);

/// Sets the OpenBLAS thread count (no-op if n <= 0). Returns the previous count.
int SetBlasThreads(int n);

/// The OpenBLAS thread count set to n for the guard's lifetime and restored after, also when
/// an exception leaves the scope (n <= 0: left as it is).
class ScopedBlasThreads {
 public:
  explicit ScopedBlasThreads(int n) : old_(SetBlasThreads(n)), set_(n > 0) {}
  ~ScopedBlasThreads() {
    if (set_) SetBlasThreads(old_);
  }
  ScopedBlasThreads(const ScopedBlasThreads&) = delete;
  ScopedBlasThreads& operator=(const ScopedBlasThreads&) = delete;

 private:
  int old_;
  bool set_;
};

}  // namespace dlmf::aero
