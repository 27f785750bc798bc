// Implementation of dlmf/descramble/load_tensor.h.
#include "dlmf/descramble/load_tensor.h"

#include <utility>
#include <vector>

#include "dlmf/common/blas.h"
#include "dlmf/common/error.h"
#include "dlmf/common/lapack.h"

namespace dlmf::descramble {

namespace {

/// One strip load as a linear functional of the box pressures: load r of strip s
/// = Σ_b A_b arm_r(b) ΔCp_b over the boxes of the strip (arms of the header comment).
struct LoadFunctional {
  int strip = 0, load = 0;
};

/// The functionals that are not identically zero (T only on strips with a control surface or
/// tab, Q only on strips with a tab).
std::vector<LoadFunctional> NonzeroLoadFunctionals(const StripModel& strips) {
  std::vector<LoadFunctional> out;
  for (int si = 0; si < strips.n_strips(); ++si) {
    const Strip& s = strips.strips[si];
    bool hinge = false, tab = false;
    for (BoxKind kind : s.kind) {
      hinge = hinge || kind != BoxKind::kMain;
      tab = tab || kind == BoxKind::kTab;
    }
    out.push_back({si, 0});
    out.push_back({si, 1});
    if (hinge) out.push_back({si, 2});
    if (tab) out.push_back({si, 3});
  }
  return out;
}

/// Their coefficients as the columns of an n_boxes × n_functionals matrix (Gᵀ).
MatXc FunctionalColumns(const aero::Mesh& mesh, const StripModel& strips,
                        const std::vector<LoadFunctional>& functionals) {
  MatXc gt = MatXc::Zero(mesh.size(), static_cast<Eigen::Index>(functionals.size()));
  for (std::size_t g = 0; g < functionals.size(); ++g) {
    const Strip& s = strips.strips[functionals[g].strip];
    for (std::size_t e = 0; e < s.boxes.size(); ++e) {
      const int b = s.boxes[e];
      const double x = mesh.boxes[b].force_point.x(), area = mesh.boxes[b].area;
      double arm = 0.0;
      switch (functionals[g].load) {
        case 0: arm = 1.0; break;
        case 1: arm = x - s.x_r; break;
        case 2: arm = s.kind[e] != BoxKind::kMain ? x - s.x_h : 0.0; break;
        default: arm = s.kind[e] == BoxKind::kTab ? x - s.x_t : 0.0; break;
      }
      gt(b, static_cast<Eigen::Index>(g)) = area * arm;
    }
  }
  return gt;
}

/// out[μ·stride] = Σ_{b ∈ boxes} x_b φ_μ(b) for μ < kMotions, x as (re, im) pairs and φ
/// packed per box as 4 motions' (re, im) then 4 motions' (−im, re): x φ = re(x) (φr, φi) +
/// im(x) (−φi, φr), two multiply-adds on 2·kMotions contiguous doubles (they vectorize; a
/// product through std::complex does not: it checks for NaN).
template <int kMotions>
void StripSums(const std::vector<int>& boxes, const double* x, const double* phi, cplx* out,
               int stride) {
  double acc[2 * kMotions] = {};
  for (int b : boxes) {
    const double xr = x[2 * b], xi = x[2 * b + 1];
    const double* f = phi + 16 * static_cast<std::size_t>(b);
    for (int q = 0; q < 2 * kMotions; ++q) acc[q] += xr * f[q] + xi * f[8 + q];
  }
  for (int mu = 0; mu < kMotions; ++mu)
    out[static_cast<std::ptrdiff_t>(mu) * stride] = cplx(acc[2 * mu], acc[2 * mu + 1]);
}

/// Each component's boxes as runs [first, end) of consecutive mesh indices (whole panels).
std::vector<std::vector<std::pair<int, int>>> ComponentBoxRuns(const StripModel& strips) {
  const int n = strips.n_boxes();
  std::vector<std::vector<std::pair<int, int>>> runs(strips.n_components());
  for (int b = 0; b < n;) {
    int e = b;
    while (e < n && strips.box_component[e] == strips.box_component[b]) ++e;
    runs[strips.box_component[b]].emplace_back(b, e);
    b = e;
  }
  return runs;
}

/// For component m and rigid motion μ (entry 4 m + μ), the strip range [first, last + 1)
/// that holds every strip of m with that motion (motions[s] = how many of h, α, β, δ strip s
/// has); empty when none has it. StripModel keeps the strips component by component.
std::vector<std::pair<int, int>> MotionStripRanges(const StripModel& strips,
                                                   const std::vector<int>& motions) {
  const int nc = strips.n_components();
  std::vector<std::pair<int, int>> range(4 * static_cast<std::size_t>(nc), {0, 0});
  std::vector<bool> seen(4 * static_cast<std::size_t>(nc), false), closed(nc, false);
  for (int si = 0; si < strips.n_strips(); ++si) {
    const int m = strips.strips[si].component;
    if (si > 0 && strips.strips[si - 1].component != m) closed[strips.strips[si - 1].component] = true;
    DLMF_ASSERT(!closed[m], "strips are not grouped by component");
    for (int mu = 0; mu < motions[si]; ++mu) {
      auto& [first, end] = range[4 * m + mu];
      if (!seen[4 * m + mu]) first = si;
      seen[4 * m + mu] = true;
      end = si + 1;
    }
  }
  return range;
}

}  // namespace

LoadTensor ComputeLoadTensor(const aero::Mesh& mesh, const StripModel& strips,
                             const Descrambled& d, const aero::AicSolver& solver, double mach,
                             double k) {
  const int n = mesh.size();
  DLMF_ASSERT(solver.size() == n && strips.n_boxes() == n, "AIC / strips / mesh size mismatch");
  const int nc = strips.n_components();
  const int ns = strips.n_strips();
  const int nm = static_cast<int>(d.strip_dof.cols());
  LoadTensor t;
  t.mach = mach;
  t.k = k;
  t.n_strips = ns;
  t.n_components = nc;
  t.n_modes = nm;
  t.data.assign(static_cast<std::size_t>(ns) * nc * kNumLoads * kNumMotions * nm, cplx(0.0));

  // Adjoint evaluation: the tensor is G D⁻¹ W over all (component, motion, mode) right-hand
  // sides W, G the strip-load functionals. X = D⁻ᵀ Gᵀ costs one transposed solve per
  // functional (≈ 3 per strip) instead of one solve per right-hand side (5 per component and
  // mode); functional g's loads due to component m are then X(:, g) on m's boxes times m's
  // downwash.
  const std::vector<LoadFunctional> functionals = NonzeroLoadFunctionals(strips);
  const int n_g = static_cast<int>(functionals.size());
  const MatXc x = solver.SolveTransposed(FunctionalColumns(mesh, strips, functionals));

  // Rigid strip motions (h, α, β, δ) move a strip as a whole: their downwash is the downwash
  // φ_μ(b) of the unit motion times the strip's dof, so for functional g, component m and
  // rigid motion μ
  //   loads(j) = Σ_{s ∈ m} P_μ(s) d[s][μ][j],   P_μ(s) = Σ_{b ∈ s} X(b, g) φ_μ(b),
  // n_boxes work per functional instead of a product with n_modes columns. φ_μ comes from
  // MotionPart/Downwash of a unit dof on every strip (a box only sees its own strip's dof),
  // so it is the same definition as the modes' downwash. The camber motion is box by box: a
  // product of X on m's boxes with m's camber downwash.
  Descrambled unit;
  unit.strip_dof = MatX::Ones(4 * static_cast<Eigen::Index>(ns), 1);
  std::vector<VecXc> phi(4);  // φ_μ(b): the unit motion of b's own strip
  for (int mu = 0; mu < 4; ++mu)
    phi[mu] =
        gaf::Downwash(mesh, MotionPart(mesh, strips, unit, static_cast<Motion>(mu)), k).col(0);
  const MatXc camber = gaf::Downwash(mesh, MotionPart(mesh, strips, d, Motion::kCamber), k);
  // φ_μ(b) packed box by box for StripSums, and d[s][μ][j] per motion as an n_strips ×
  // n_modes matrix.
  std::vector<double> phi_box(16 * static_cast<std::size_t>(n));  // layout of StripSums
  for (int b = 0; b < n; ++b)
    for (int mu = 0; mu < 4; ++mu) {
      double* f = &phi_box[16 * static_cast<std::size_t>(b)];
      f[2 * mu] = phi[mu](b).real();
      f[2 * mu + 1] = phi[mu](b).imag();
      f[8 + 2 * mu] = -phi[mu](b).imag();
      f[8 + 2 * mu + 1] = phi[mu](b).real();
    }
  std::vector<MatX> dof(4, MatX(ns, nm));
  for (int mu = 0; mu < 4; ++mu)
    for (int j = 0; j < nm; ++j)
      for (int si = 0; si < ns; ++si) dof[mu](si, j) = d.strip_dof(4 * si + mu, j);
  // Rigid motions a strip has: h, α; β with a control surface; δ with a tab.
  std::vector<int> strip_motions(ns, 2);
  for (const LoadFunctional& f : functionals)
    strip_motions[f.strip] = std::max(strip_motions[f.strip], f.load + 1);

  // The whole modes' downwash Σ_μ (rigid + camber), for box_force_total.
  MatXc w_total = camber;
  for (int j = 0; j < nm; ++j)
    for (int b = 0; b < n; ++b) {
      const double* dj = &d.strip_dof(4 * strips.box_strip[b], j);  // h, α, β, δ of b's strip
      w_total(b, j) +=
          phi[0](b) * dj[0] + phi[1](b) * dj[1] + phi[2](b) * dj[2] + phi[3](b) * dj[3];
    }

  const std::vector<std::vector<std::pair<int, int>>> runs = ComponentBoxRuns(strips);
  const std::vector<std::pair<int, int>> motion_strips = MotionStripRanges(strips, strip_motions);

  // The forward solve of the whole modes (for box_force_total) as one task and the
  // functionals in blocks as the others, on one OpenMP team (OpenBLAS single-threaded
  // inside): the solve keeps all its columns in one call, the blocks fill the other threads
  // around it. A block writes only its functionals' (strip, load) entries of the tensor.
  const int team = std::max(1, std::min(solver.FactorThreads(), n_g / 8));
  const int blocks = std::min(n_g, 4 * team);
  // Loads of functionals [g0, g1) for every (component, motion).
  auto block_loads = [&](int blk) {
    const int g0 = n_g * blk / blocks, g1 = n_g * (blk + 1) / blocks, rows = g1 - g0;
    MatXc loads(rows, nm);
    auto store = [&](int m, int mu) {
      for (int g = g0; g < g1; ++g) {
        const auto [sg, r] = functionals[g];
        cplx* out = &t(sg, m, r, mu, 0);
        for (int j = 0; j < nm; ++j) out[j] = loads(g - g0, j);
      }
    };
    // p(g − g0, 4 s + μ) = P_μ(s) of functional g, in real arithmetic (a product through
    // std::complex neither vectorizes nor pipelines: it checks for NaN).
    MatXc p = MatXc::Zero(rows, 4 * static_cast<Eigen::Index>(ns));
    for (int g = g0; g < g1; ++g) {
      const double* xg = reinterpret_cast<const double*>(x.col(g).data());
      for (int si = 0; si < ns; ++si) {
        cplx* out = &p(g - g0, 4 * si);
        const std::vector<int>& boxes = strips.strips[si].boxes;
        switch (strip_motions[si]) {
          case 2: StripSums<2>(boxes, xg, phi_box.data(), out, rows); break;
          case 3: StripSums<3>(boxes, xg, phi_box.data(), out, rows); break;
          default: StripSums<4>(boxes, xg, phi_box.data(), out, rows); break;
        }
      }
    }
    // loads(g, j) = Σ_{s ∈ m} P_μ(s) d[s][μ][j]: complex times real, as one real product on
    // p's interleaved (re, im) rows (the columns 4 s + μ of one μ are 4 columns apart).
    const double one = 1.0, zero = 0.0;
    const int two_rows = 2 * rows, lda = 8 * rows;
    for (int m = 0; m < nc; ++m)
      for (int mu = 0; mu < 4; ++mu) {
        const auto [s0, s1] = motion_strips[4 * m + mu];
        const int nsm = s1 - s0;
        if (nsm <= 0) continue;  // no strip of m has this motion: its loads stay zero
        const cplx* p_mu = p.data() + static_cast<std::ptrdiff_t>(4 * s0 + mu) * rows;
        dgemm_("N", "N", &two_rows, &nm, &nsm, &one, reinterpret_cast<const double*>(p_mu),
               &lda, dof[mu].data() + s0, &ns, &zero, reinterpret_cast<double*>(loads.data()),
               &two_rows, 1, 1);
        store(m, mu);
      }
    // Camber: loads(g, j) = Σ_{b ∈ m} X(b, g) camber(b, j), one product per run of boxes.
    const cplx c_one(1.0);
    for (int m = 0; m < nc; ++m) {
      loads.setZero();
      for (const auto& [b0, b1] : runs[m]) {
        const int len = b1 - b0;
        const cplx* x_run = x.data() + static_cast<std::ptrdiff_t>(g0) * n + b0;
        zgemm_("T", "N", &rows, &nm, &len, &c_one, x_run, &n, camber.data() + b0, &n, &c_one,
               loads.data(), &rows, 1, 1);
      }
      store(m, static_cast<int>(Motion::kCamber));
    }
  };
  MatXc dcp_total;
  {
    const aero::ScopedBlasThreads single(1);
#pragma omp parallel num_threads(team) if (team > 1)
#pragma omp single
    {
#pragma omp task default(shared)
      dcp_total = solver.SolveOnCallingThread(std::move(w_total));
#pragma omp taskloop grainsize(1) default(shared)
      for (int blk = 0; blk < blocks; ++blk) block_loads(blk);
    }
  }
  t.box_force_total = aero::BoxForces(mesh, dcp_total);
  return t;
}

LoadTensor ComputeLoadTensor(const aero::Mesh& mesh, const StripModel& strips,
                             const Descrambled& d, const aero::AicOptions& aic) {
  const aero::AicSolver solver(aero::BuildAic(mesh, aic));
  return ComputeLoadTensor(mesh, strips, d, solver, aic.mach, aic.k);
}

FactorSet FactorSet::Ones(int n_strips, int n_components) {
  FactorSet f;
  f.n_strips = n_strips;
  f.n_components = n_components;
  f.a.assign(static_cast<std::size_t>(n_strips) * n_components, Eigen::Matrix4cd::Ones());
  return f;
}

StackedFactors StackedFactors::Ones(int n_strips) {
  StackedFactors f;
  f.b.assign(n_strips, Eigen::Vector4cd::Ones());
  return f;
}

namespace {
// The camber-receiving work Σ_b c_i(x_b) F^{total}_{b,j}.
MatXc CamberWork(const Descrambled& d, const LoadTensor& t) {
  return d.camber_force.transpose().cast<cplx>() * t.box_force_total;
}
void CheckShapes(const Descrambled& d, const LoadTensor& t) {
  DLMF_ASSERT(d.strip_dof.rows() == 4 * t.n_strips && d.strip_dof.cols() == t.n_modes,
              "descrambled motions and load tensor do not match");
}
}  // namespace

MatXc AssembleQhh(const Descrambled& d, const LoadTensor& t, const FactorSet& a,
                  CamberMode camber) {
  CheckShapes(d, t);
  if (a.n_strips != t.n_strips || a.n_components != t.n_components ||
      a.a.size() != static_cast<std::size_t>(t.n_strips) * t.n_components)
    throw InputError("factor set has the wrong number of strips or components for this "
                     "load tensor");
  const int nm = t.n_modes;
  const bool keep = camber == CamberMode::kKeep;
  // Factored strip loads F'[s][r][j], then Q = Σ_s Σ_r d ⊗ F'.
  MatXc Fp = MatXc::Zero(4 * t.n_strips, nm);
  for (int s = 0; s < t.n_strips; ++s)
    for (int m = 0; m < t.n_components; ++m) {
      const Eigen::Matrix4cd& f = a.at(s, m);
      for (int r = 0; r < kNumLoads; ++r)
        for (int j = 0; j < nm; ++j) {
          cplx v = keep ? t(s, m, r, static_cast<int>(Motion::kCamber), j) : cplx(0.0);
          for (int mu = 0; mu < 4; ++mu) v += f(r, mu) * t(s, m, r, mu, j);
          Fp(4 * s + r, j) += v;
        }
    }
  MatXc Q = d.strip_dof.transpose().cast<cplx>() * Fp;
  if (keep) Q += CamberWork(d, t);
  return Q;
}

MatXc AssembleQhhStacked(const Descrambled& d, const LoadTensor& t, const StackedFactors& b) {
  CheckShapes(d, t);
  if (b.b.size() != static_cast<std::size_t>(t.n_strips))
    throw InputError("stacked factors have the wrong number of strips for this load tensor");
  const int nm = t.n_modes;
  MatXc Fp = MatXc::Zero(4 * t.n_strips, nm);
  for (int s = 0; s < t.n_strips; ++s)
    for (int r = 0; r < kNumLoads; ++r)
      for (int j = 0; j < nm; ++j) {
        cplx v = 0.0;
        for (int m = 0; m < t.n_components; ++m)
          for (int mu = 0; mu < kNumMotions; ++mu) v += t(s, m, r, mu, j);
        Fp(4 * s + r, j) = b.b[s](r) * v;
      }
  return d.strip_dof.transpose().cast<cplx>() * Fp + CamberWork(d, t);
}

MatXc FactorDerivative(const Descrambled& d, const LoadTensor& t, int s, int m, int r, int mu) {
  CheckShapes(d, t);
  DLMF_ASSERT(s >= 0 && s < t.n_strips && m >= 0 && m < t.n_components && r >= 0 &&
                  r < kNumLoads && mu >= 0 && mu < 4,
              "factor index out of range");
  VecXc f(t.n_modes);
  for (int j = 0; j < t.n_modes; ++j) f(j) = t(s, m, r, mu, j);
  return d.strip_dof.row(4 * s + r).transpose().cast<cplx>() * f.transpose();
}

}  // namespace dlmf::descramble
