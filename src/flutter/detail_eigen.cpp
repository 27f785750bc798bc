// State-matrix eigen-pairs for the PK method (detail_eigen.h).
#include "detail_eigen.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>
#include <vector>

#include "dlmf/common/lapack.h"

namespace dlmf::flutter::detail {

VecXc NormalizeMode(const VecXc& u, const MatX& M) {
  const double m = std::real(u.dot(M * u));  // uᴴ M u (dot conjugates the left)
  VecXc v = m > 0.0 ? VecXc(u / std::sqrt(m)) : u;
  Eigen::Index imax = 0;
  v.cwiseAbs().maxCoeff(&imax);
  if (std::abs(v(imax)) > 0.0) v *= std::conj(v(imax)) / std::abs(v(imax));
  return v;
}

std::vector<EigenPair> StateEigenpairs(const MatX& M, const MatXc& K, const MatX& B,
                                       bool complex_k, double real_tol) {
  const auto n = M.rows();
  Eigen::LDLT<MatX> ldlt(M);
  std::vector<EigenPair> out;
  if (!complex_k) {
    MatX A = MatX::Zero(2 * n, 2 * n);
    A.topRightCorner(n, n).setIdentity();
    A.bottomLeftCorner(n, n) = -ldlt.solve(K.real());
    A.bottomRightCorner(n, n) = -ldlt.solve(B);
    Eigen::EigenSolver<MatX> es(A, true);
    for (Eigen::Index i = 0; i < 2 * n; ++i) {
      const cplx p = es.eigenvalues()(i);
      if (p.imag() < 0.0) continue;
      out.push_back({p, es.eigenvectors().col(i).head(n)});
    }
  } else {
    MatXc A = MatXc::Zero(2 * n, 2 * n);
    A.topRightCorner(n, n).setIdentity();
    A.bottomLeftCorner(n, n) = -ldlt.solve(K.real()).cast<cplx>() -
                               cplx(0, 1) * ldlt.solve(K.imag()).cast<cplx>();
    A.bottomRightCorner(n, n) = (-ldlt.solve(B)).cast<cplx>();
    Eigen::ComplexEigenSolver<MatXc> es(A, true);
    for (Eigen::Index i = 0; i < 2 * n; ++i) {
      cplx p = es.eigenvalues()(i);
      if (std::abs(p.imag()) <= real_tol * std::abs(p)) p = cplx(p.real(), 0.0);
      if (p.imag() < 0.0) continue;
      out.push_back({p, es.eigenvectors().col(i).head(n)});
    }
  }
  std::sort(out.begin(), out.end(), [](const EigenPair& a, const EigenPair& b) {
    if (a.p.imag() != b.p.imag()) return a.p.imag() < b.p.imag();
    return a.p.real() < b.p.real();
  });
  for (auto& e : out) e.u = NormalizeMode(e.u, M);
  return out;
}

bool RefineEigenpair(const MatX& M, const MatXc& K, const MatX& B, double real_tol,
                     EigenPair& e, int max_steps) {
  const Eigen::Index n = M.rows();
  const double unorm2 = e.u.squaredNorm();
  if (!(unorm2 > 0.0) || !std::isfinite(std::abs(e.p))) return false;
  const VecXc w = e.u / unorm2;  // wᴴ u = 1 on the starting vector
  cplx p = e.p;
  VecXc u = e.u, mu(n), bu(n), rhs(n + 1);
  MatXc J(n + 1, n + 1);
  // LAPACK's LU (zgetrf/zgetrs, pivots by |re| + |im|): Eigen's PartialPivLU ranks pivots by
  // |z| through hypot, a third of its time; zgetrf is 2.7-4× faster on these 11-61 square
  // matrices and runs on one thread below 100² (OpenBLAS), so it is safe inside the study's
  // parallel case loop.
  const int order = static_cast<int>(n + 1), one_rhs = 1;
  std::vector<int> ipiv(order);
  double last_step = std::numeric_limits<double>::infinity();
  bool converged = false;
  for (int step = 0; step < max_steps && !converged; ++step) {
    // J = [T(p)  T'(p) u; wᴴ 0], T(p) = K + p (B + p M), T'(p) u = 2p M u + B u.
    for (Eigen::Index j = 0; j < n; ++j)
      for (Eigen::Index i = 0; i < n; ++i) J(i, j) = K(i, j) + p * (B(i, j) + p * M(i, j));
    mu.noalias() = M * u;
    bu.noalias() = B * u;
    rhs.head(n).noalias() = -(J.topLeftCorner(n, n) * u);
    rhs(n) = 1.0 - w.dot(u);
    J.col(n).head(n) = (2.0 * p) * mu + bu;
    J.row(n).head(n) = w.adjoint();
    J(n, n) = 0.0;
    int info = 0;
    zgetrf_(&order, &order, J.data(), &order, ipiv.data(), &info);
    if (info != 0) return false;  // exactly singular bordered matrix: no Newton step
    VecXc dx = rhs;
    zgetrs_("N", &order, &one_rhs, J.data(), &order, ipiv.data(), dx.data(), &order, &info, 1);
    if (info != 0 || !dx.allFinite()) return false;
    u += dx.head(n);
    p += dx(n);
    // Converged at 1e-12, or at 1e-8 once the steps shrink quadratically (the next step
    // would be ~(1e-8)² relative: round-off).
    const double dp = std::abs(dx(n)) / std::abs(p), du = dx.head(n).norm() / u.norm();
    const double step_size = std::max(dp, du);
    converged = step_size <= 1e-12 || (step_size <= 1e-8 && step_size <= 0.1 * last_step);
    last_step = step_size;
  }
  if (!converged || !std::isfinite(std::abs(p))) return false;
  if (p.imag() < 0.0 || std::abs(p.imag()) <= std::max(real_tol, 1e-6) * std::abs(p)) return false;
  e.p = p;
  e.u = NormalizeMode(u, M);
  return true;
}

}  // namespace dlmf::flutter::detail
