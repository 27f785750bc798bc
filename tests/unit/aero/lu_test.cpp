// Blocked LU (src/aero/lu_blocked.cpp) against LAPACK zgetrf: same factorization format,
// same residuals, on random and AIC matrices of sizes that are not multiples of the panel
// width (1 × 1 and tiny ones included), singular matrices, determinism across threads.
//
// Tolerance: partial pivoting is backward stable, ‖A x − b‖ ≤ c n ε ρ ‖A‖ ‖x‖ with growth
// factor ρ (Higham, Accuracy and Stability of Numerical Algorithms, 2nd ed., 2002, ch. 9);
// for these matrices ρ = O(1) to O(10), so at n ≤ 1601 the normwise relative residual
// ‖A x − b‖∞ / (‖A‖∞ ‖x‖∞ + ‖b‖∞) is ~1e-15 for zgetrf. Required: ≤ 1e-12 (three orders of
// margin, still far below any real factorization error) and ≤ 10 × zgetrf's own + 1e-15.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <random>
#include <vector>

#include "dlmf/aero/aic.h"
#include "dlmf/aero/aic_solver.h"
#include "dlmf/aero/panel.h"
#include "dlmf/common/error.h"
#include "dlmf/common/lapack.h"

namespace dlmf::aero {
namespace {

MatXc RandomMatrix(int rows, int cols, unsigned seed) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  MatXc a(rows, cols);
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i) a(i, j) = cplx(u(g), u(g));
  return a;
}

double InfNorm(const MatXc& a) { return a.cwiseAbs().rowwise().sum().maxCoeff(); }

/// max over columns of ‖A x − b‖∞ / (‖A‖∞ ‖x‖∞ + ‖b‖∞).
double Residual(const MatXc& a, const MatXc& x, const MatXc& b) {
  const MatXc r = a * x - b;
  const double an = InfNorm(a);
  double worst = 0.0;
  for (int j = 0; j < b.cols(); ++j)
    worst = std::max(worst, r.col(j).cwiseAbs().maxCoeff() /
                                (an * x.col(j).cwiseAbs().maxCoeff() + b.col(j).cwiseAbs().maxCoeff()));
  return worst;
}

struct Lu {
  MatXc lu;
  std::vector<int> ipiv;
  int info = 0;
};

Lu FactorZgetrf(const MatXc& a) {
  Lu f{a, std::vector<int>(a.rows()), 0};
  const int n = static_cast<int>(a.rows());
  const int old = SetBlasThreads(1);
  zgetrf_(&n, &n, f.lu.data(), &n, f.ipiv.data(), &f.info);
  SetBlasThreads(old);
  return f;
}

Lu FactorBlocked(const MatXc& a, int block, int threads, int lda_pad = 0) {
  const int n = static_cast<int>(a.rows());
  const int lda = n + lda_pad;
  MatXc work = MatXc::Constant(lda, n, cplx(7.0, -7.0));  // padding must stay untouched
  work.topRows(n) = a;
  Lu f{MatXc(), std::vector<int>(n), 0};
  const int old = SetBlasThreads(1);
  f.info = BlockedLu(n, work.data(), lda, f.ipiv.data(), block, threads);
  SetBlasThreads(old);
  if (lda_pad > 0) {
    EXPECT_EQ((work.bottomRows(lda_pad).array() - cplx(7.0, -7.0)).abs().maxCoeff(), 0.0)
        << "rows beyond n of the leading dimension were written";
  }
  f.lu = work.topRows(n);
  return f;
}

MatXc SolveWith(const Lu& f, const MatXc& b) {
  MatXc x = b;
  const int n = static_cast<int>(b.rows()), m = static_cast<int>(b.cols());
  int info = 0;
  zgetrs_("N", &n, &m, f.lu.data(), &n, f.ipiv.data(), x.data(), &n, &info, 1);
  EXPECT_EQ(info, 0);
  return x;
}

/// ‖P A − L U‖max / (‖A‖max n ε) with P from ipiv, and max |L_ij| (partial pivoting by
/// |Re| + |Im| bounds it by √2).
void CheckFactors(const MatXc& a, const Lu& f, double* factor_resid, double* max_l) {
  const int n = static_cast<int>(a.rows());
  MatXc pa = a;
  for (int i = 0; i < n; ++i) pa.row(i).swap(pa.row(f.ipiv[i] - 1));
  MatXc l = MatXc::Identity(n, n), u = MatXc::Zero(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) (i > j ? l(i, j) : u(i, j)) = f.lu(i, j);
  *factor_resid = (pa - l * u).cwiseAbs().maxCoeff() /
                  (a.cwiseAbs().maxCoeff() * n * std::numeric_limits<double>::epsilon());
  *max_l = n > 1 ? (l - MatXc::Identity(n, n)).cwiseAbs().maxCoeff() : 0.0;
}

TEST(BlockedLu, RandomMatricesMatchZgetrfResiduals) {
  const std::vector<int> sizes = {1, 2, 3, 4, 5, 7, 8, 9, 31, 63, 64, 65, 97, 130, 257, 301};
  const std::vector<int> blocks = {0, 1, 4, 7, 16, 33, 64};
  unsigned seed = 1;
  int pivots_differing = 0, runs = 0;
  double worst = 0.0, worst_ref = 0.0, worst_factor = 0.0;
  for (int n : sizes) {
    const MatXc a = RandomMatrix(n, n, seed++);
    const MatXc b = RandomMatrix(n, 3, seed++);
    const Lu ref = FactorZgetrf(a);
    ASSERT_EQ(ref.info, 0);
    const double r_ref = Residual(a, SolveWith(ref, b), b);
    worst_ref = std::max(worst_ref, r_ref);
    for (int nb : blocks) {
      if (nb == 1 && n > 65) continue;  // one-column panels: n parallel steps, slow and no news
      for (int threads : {1, 2}) {
        SCOPED_TRACE(testing::Message() << "n " << n << " block " << nb << " threads " << threads);
        const Lu f = FactorBlocked(a, nb, threads, nb == 7 ? 3 : 0);
        ASSERT_EQ(f.info, 0);
        const double r = Residual(a, SolveWith(f, b), b);
        EXPECT_LE(r, 1e-12);
        EXPECT_LE(r, 10.0 * r_ref + 1e-15) << "zgetrf: " << r_ref;
        double fr = 0.0, ml = 0.0;
        if (threads == 1 || n < 100) CheckFactors(a, f, &fr, &ml);  // O(n³) check: once is enough
        EXPECT_LE(fr, 10.0) << "P A = L U to a few n ε ‖A‖";
        EXPECT_LE(ml, std::sqrt(2.0) * (1.0 + 1e-14)) << "not a partial-pivoting L";
        worst = std::max(worst, r);
        worst_factor = std::max(worst_factor, fr);
        pivots_differing += f.ipiv != ref.ipiv;
        ++runs;
      }
    }
  }
  std::printf("worst relative residual: blocked %.2e, zgetrf %.2e; worst |PA-LU|/(n eps |A|) %.2f;"
              " pivot sequences differing from zgetrf: %d of %d\n",
              worst, worst_ref, worst_factor, pivots_differing, runs);
}

TEST(BlockedLu, DefaultBlockOnLargerSizeAndManyRightHandSides) {
  // A size above the first panel-width step, not a multiple of 64 or 96, 40 right-hand sides.
  const int n = 1601;
  const MatXc a = RandomMatrix(n, n, 77);
  const MatXc b = RandomMatrix(n, 40, 78);
  AicSolverOptions o;
  o.blas_threads = 2;
  o.lu = LuMethod::kZgetrf;
  const double r_ref = Residual(a, AicSolver(a, o).Solve(b), b);
  o.lu = LuMethod::kBlocked;
  const AicSolver s(a, o);
  EXPECT_EQ(s.MethodUsed(), LuMethod::kBlocked);
  const double r = Residual(a, s.Solve(b), b);
  std::printf("n %d, 40 rhs: relative residual blocked %.2e, zgetrf %.2e\n", n, r, r_ref);
  EXPECT_LE(r, 1e-12);
  EXPECT_LE(r, 10.0 * r_ref + 1e-15);
}

TEST(BlockedLu, BitwiseIdenticalForAnyThreadCount) {
  // Column chunks are fixed by the panel width, not by the team: the same BLAS calls on the
  // same data, so 1, 2 and 3 threads give the same bits (the project's determinism rule).
  const MatXc a = RandomMatrix(517, 517, 5);
  const Lu f1 = FactorBlocked(a, 32, 1), f2 = FactorBlocked(a, 32, 2), f3 = FactorBlocked(a, 32, 3);
  EXPECT_EQ(f1.ipiv, f2.ipiv);
  EXPECT_EQ(f1.ipiv, f3.ipiv);
  EXPECT_EQ((f1.lu - f2.lu).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((f1.lu - f3.lu).cwiseAbs().maxCoeff(), 0.0);
}

TEST(BlockedLu, SingularMatricesReportTheFirstZeroPivotLikeZgetrf) {
  // An exactly zero column stays exactly zero through every Schur update, so both
  // factorizations must meet the same exactly zero pivot (a merely rank-deficient matrix is
  // not exactly singular in floating point and would not be a fair comparison).
  for (int n : {1, 6, 70, 150}) {
    for (int zero_col : {0, n / 2, n - 1}) {
      SCOPED_TRACE(testing::Message() << "n " << n << " zero column " << zero_col);
      MatXc a = RandomMatrix(n, n, 11 + n);
      a.col(zero_col).setZero();
      const Lu ref = FactorZgetrf(a);
      const Lu f = FactorBlocked(a, 16, 2);
      EXPECT_GT(ref.info, 0);
      EXPECT_EQ(f.info, ref.info);
    }
  }
  MatXc z = MatXc::Zero(9, 9);
  EXPECT_EQ(FactorBlocked(z, 4, 2).info, FactorZgetrf(z).info);
  // AicSolver turns it into an InputError with either method.
  MatXc s = RandomMatrix(40, 40, 3);
  s.col(17).setZero();
  for (LuMethod m : {LuMethod::kBlocked, LuMethod::kZgetrf}) {
    AicSolverOptions o;
    o.lu = m;
    EXPECT_THROW(AicSolver(s, o), InputError);
  }
}

Mesh Wing(int nchord, int nspan) {
  RectangularWingOptions o;
  o.chord = 1.0;
  o.span = 2.0;
  o.nchord = nchord;
  o.nspan = nspan;
  o.symmetry_xz = 1;
  return MakeRectangularWing(o);
}

TEST(BlockedLu, AicSystemsSolveLikeZgetrf) {
  // 1, 6, 77 and 299 boxes; several right-hand sides; both methods through AicSolver.
  const std::vector<std::pair<int, int>> grids = {{1, 1}, {2, 3}, {7, 11}, {13, 23}};
  for (const auto& [nc, ns] : grids) {
    const Mesh mesh = Wing(nc, ns);
    for (double mach : {0.0, 0.8}) {
      AicOptions ao;
      ao.mach = mach;
      ao.k = 0.7;
      const MatXc d = BuildAic(mesh, ao);
      const int n = static_cast<int>(d.rows());
      SCOPED_TRACE(testing::Message() << n << " boxes, M " << mach);
      const MatXc w = RandomMatrix(n, 5, 100 + n);
      AicSolverOptions so;
      so.blas_threads = 2;
      so.lu = LuMethod::kZgetrf;
      const AicSolver ref(d, so);
      so.lu = LuMethod::kBlocked;
      so.lu_block = 16;  // several panels even at 77 boxes
      const AicSolver blk(d, so);
      const MatXc x_ref = ref.Solve(w), x = blk.Solve(w);
      const double r_ref = Residual(d, x_ref, w), r = Residual(d, x, w);
      EXPECT_LE(r, 1e-12);
      EXPECT_LE(r, 10.0 * r_ref + 1e-15) << "zgetrf: " << r_ref;
      // Both are backward stable: the solutions differ by at most ~cond · residual.
      const double dx = (x - x_ref).cwiseAbs().maxCoeff() / x_ref.cwiseAbs().maxCoeff();
      EXPECT_LE(dx, 1e3 * std::numeric_limits<double>::epsilon() / ref.RcondEstimate());
      EXPECT_NEAR(blk.RcondEstimate(), ref.RcondEstimate(), 1e-6 * ref.RcondEstimate());
      std::printf("%3d boxes M %.1f: residual blocked %.2e zgetrf %.2e, |dx|/|x| %.2e, rcond %.2e\n",
                  n, mach, r, r_ref, dx, ref.RcondEstimate());
    }
  }
}

TEST(AicSolver, TransposedSolveIsTheAdjointOfTheSolve) {
  // X = D⁻ᵀ G, so Xᵀ w = G D⁻¹ w for any w: the identity the load tensor's adjoint
  // evaluation rests on (descramble/load_tensor.h). Backward-stable solves: residual 1e-12.
  const Mesh mesh = Wing(7, 11);
  AicOptions ao;
  ao.mach = 0.6;
  ao.k = 0.9;
  const MatXc d = BuildAic(mesh, ao);
  const int n = static_cast<int>(d.rows());
  // Columns with leading zeros of different lengths (as strip-load functionals): the
  // solve skips them block by block; one column all zero, one dense.
  MatXc g = RandomMatrix(n, 37, 7);
  for (int c = 0; c < g.cols(); ++c) g.col(c).head((c * 53) % n).setZero();
  g.col(5).setZero();
  const MatXc w = RandomMatrix(n, 6, 8);
  for (LuMethod method : {LuMethod::kBlocked, LuMethod::kZgetrf}) {
    AicSolverOptions so;
    so.lu = method;
    so.lu_block = 16;
    const AicSolver solver(d, so);
    const MatXc x = solver.SolveTransposed(g);
    EXPECT_LE(Residual(MatXc(d.transpose()), x, g), 1e-12);
    const MatXc adjoint = x.transpose() * w, forward = g.transpose() * solver.Solve(w);
    EXPECT_LE((adjoint - forward).cwiseAbs().maxCoeff() / forward.cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(AicSolver, TransposedSolveOverManyPanelsAndTeamSizes) {
  // 300 unknowns = 7 row panels of the Uᵀ half, 61 columns joining at panels 0-6, sorted
  // (solved in place) and unsorted (sorted copy), with 1 and 2 threads (the columns dealt
  // out differently). Backward-stable: residual 1e-12. Between team sizes only the BLAS
  // calls' column counts differ, so the solutions differ by round-off times the condition
  // number: within 100 eps / rcond relative (measured 1.8e-14 at rcond 5.5e-5). Sorted and
  // unsorted input give the same bits (the same dealt-out order).
  const int n = 300;
  MatXc d = RandomMatrix(n, n, 31);
  d.diagonal().array() += cplx(8.0, 1.0);
  MatXc g = RandomMatrix(n, 61, 32);
  for (int c = 0; c < g.cols(); ++c) g.col(c).head((c * 97) % n).setZero();
  std::vector<int> lead(g.cols());
  for (int c = 0; c < g.cols(); ++c) lead[c] = (c * 97) % n;
  std::vector<int> order(g.cols());
  for (int c = 0; c < g.cols(); ++c) order[c] = c;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return lead[a] < lead[b]; });
  MatXc sorted(n, g.cols());
  for (int c = 0; c < g.cols(); ++c) sorted.col(c) = g.col(order[c]);
  MatXc x_team[2];
  double rcond = 0.0;
  for (int threads : {1, 2}) {
    AicSolverOptions so;
    so.blas_threads = threads;
    const AicSolver solver(d, so);
    const MatXc x = solver.SolveTransposed(g), xs = solver.SolveTransposed(sorted);
    EXPECT_LE(Residual(MatXc(d.transpose()), x, g), 1e-12) << threads << " threads";
    EXPECT_LE(Residual(MatXc(d.transpose()), xs, sorted), 1e-12) << threads << " threads";
    for (int c = 0; c < g.cols(); ++c)
      EXPECT_EQ((xs.col(c) - x.col(order[c])).cwiseAbs().maxCoeff(), 0.0);
    x_team[threads - 1] = x;
    rcond = solver.RcondEstimate();
  }
  const double eps = std::numeric_limits<double>::epsilon();
  EXPECT_LE((x_team[0] - x_team[1]).cwiseAbs().maxCoeff() / x_team[0].cwiseAbs().maxCoeff(),
            100 * eps / rcond);
  std::printf("transposed solve, 1 vs 2 threads: %.2e relative, rcond %.2e\n",
              (x_team[0] - x_team[1]).cwiseAbs().maxCoeff() / x_team[0].cwiseAbs().maxCoeff(),
              rcond);
}

TEST(BlockedLu, CopyingAndMovingConstructorsGiveTheSameSolver) {
  // AicSolver(const MatXc&) copies D (parallel first touch), AicSolver(MatXc&&) factors in
  // place; both must give the same bits, the same 1-norm and so the same condition estimate.
  const MatXc d = RandomMatrix(300, 300, 21);
  const MatXc w = RandomMatrix(300, 4, 22);
  AicSolverOptions o;
  o.blas_threads = 2;
  const AicSolver by_copy(d, o);
  const AicSolver by_move(MatXc(d), o);
  EXPECT_EQ((by_copy.Solve(w) - by_move.Solve(w)).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(by_copy.RcondEstimate(), by_move.RcondEstimate());
  const AicSolver copied = by_copy;  // shares the (already computed) estimate
  EXPECT_EQ(copied.RcondEstimate(), by_copy.RcondEstimate());
  EXPECT_GT(by_copy.RcondEstimate(), 0.0);
}

TEST(BlockedLu, DefaultThreadCountIsTheBlasDefaultAndIsRestored) {
  // blas_threads = 0 means the BLAS default count; it must be read before the solver switches
  // OpenBLAS to one thread for the factorization (a bug that ran the default solver — the one
  // gaf.cpp uses — on one thread), and the count must be restored afterwards.
  const int old = SetBlasThreads(2);
  const MatXc a = RandomMatrix(300, 300, 31);
  for (LuMethod m : {LuMethod::kBlocked, LuMethod::kZgetrf}) {
    AicSolverOptions o;
    o.lu = m;
    const AicSolver s(a, o);
    EXPECT_EQ(s.FactorThreads(), 2);
    EXPECT_EQ(SetBlasThreads(0), 2) << "OpenBLAS thread count not restored";
    o.blas_threads = 3;
    EXPECT_EQ(AicSolver(a, o).FactorThreads(), 3);
    EXPECT_EQ(SetBlasThreads(0), 2) << "OpenBLAS thread count not restored";
  }
  SetBlasThreads(old);
}

TEST(BlockedLu, AutoUsesTheBlockedLuAndOptionsAreValidated) {
  const MatXc a = RandomMatrix(20, 20, 9);
  EXPECT_EQ(AicSolver(a).MethodUsed(), LuMethod::kBlocked);
  AicSolverOptions o;
  o.lu = LuMethod::kZgetrf;
  EXPECT_EQ(AicSolver(a, o).MethodUsed(), LuMethod::kZgetrf);
  o.lu_block = -1;
  EXPECT_THROW(AicSolver(a, o), InputError);
}

}  // namespace
}  // namespace dlmf::aero
