// DividePanel, MakeRectangularWing — see dlmf/aero/panel.h.
#include "dlmf/aero/panel.h"

#include <cmath>
#include <limits>
#include <string>

#include <fmt/format.h>

#include "dlmf/common/error.h"

namespace dlmf::aero {
namespace {

void CheckFractions(const std::vector<double>& f, const char* name, int eid) {
  if (f.size() < 2)
    throw InputError(fmt::format("PanelSpec {} field {}: needs at least 2 values (0 and 1), got {}",
                                 eid, name, f.size()));
  if (std::abs(f.front()) > 1e-12 || std::abs(f.back() - 1.0) > 1e-12)
    throw InputError(fmt::format("PanelSpec {} field {}: must run from 0 to 1, got {} ... {}", eid,
                                 name, f.front(), f.back()));
  for (std::size_t i = 1; i < f.size(); ++i)
    if (!(f[i] > f[i - 1]))
      throw InputError(fmt::format("PanelSpec {} field {}[{}] = {}: must be > previous value {}",
                                   eid, name, i, f[i], f[i - 1]));
}

}  // namespace

void PanelSpec::validate() const {
  if (!(chord12 > 0.0))
    throw InputError(fmt::format("PanelSpec {} field chord12 = {}: must be > 0", eid, chord12));
  if (!(chord43 > 0.0))
    throw InputError(fmt::format("PanelSpec {} field chord43 = {}: must be > 0", eid, chord43));
  const Vec3 d = p4 - p1;
  if (std::hypot(d.y(), d.z()) <= 1e-12 * (1.0 + std::abs(d.x()) + chord12))
    throw InputError(fmt::format(
        "PanelSpec {} fields p1/p4: points 1 and 4 coincide in the y-z plane (zero span)", eid));
  CheckFractions(span_fractions, "span_fractions", eid);
  CheckFractions(chord_fractions, "chord_fractions", eid);
  // Box ids EID + i_chord + NCHORD·i_span are ints: the last one must fit.
  const long long last = static_cast<long long>(eid) +
                         static_cast<long long>(span_fractions.size() - 1) *
                             static_cast<long long>(chord_fractions.size() - 1) - 1;
  if (last > std::numeric_limits<int>::max())
    throw InputError(fmt::format("PanelSpec {}: box ids {} ... {} (EID + NSPAN·NCHORD − 1) exceed "
                                 "the largest id {}; expected fewer boxes or a smaller EID",
                                 eid, eid, last, std::numeric_limits<int>::max()));
}

std::vector<double> UniformFractions(int n) {
  DLMF_ASSERT(n >= 1, "UniformFractions needs n >= 1");
  // Sizes and indices in std::size_t: n = INT_MAX must not overflow (n + 1, ++i).
  const std::size_t count = static_cast<std::size_t>(n) + 1;
  std::vector<double> f(count);
  for (std::size_t i = 0; i < count; ++i) f[i] = static_cast<double>(i) / n;
  f.back() = 1.0;
  return f;
}

void FinishBoxGeometry(Box& b, const Vec3& normal) {
  b.normal = normal;
  b.doublet_inboard = b.corner[0] + 0.25 * (b.corner[1] - b.corner[0]);
  b.doublet_outboard = b.corner[3] + 0.25 * (b.corner[2] - b.corner[3]);
  const Vec3 le_mid = 0.5 * (b.corner[0] + b.corner[3]);
  const Vec3 te_mid = 0.5 * (b.corner[1] + b.corner[2]);
  b.force_point = le_mid + 0.25 * (te_mid - le_mid);
  b.collocation = le_mid + 0.75 * (te_mid - le_mid);
  b.chord = (te_mid - le_mid).norm();
  const Vec3 side = b.corner[3] - b.corner[0];
  b.span = std::hypot(side.y(), side.z());
  b.area = b.chord * b.span;
}

std::vector<Box> DividePanel(const PanelSpec& spec) {
  spec.validate();
  const Vec3 d = spec.p4 - spec.p1;
  // n = x_hat × d, normalized (its x component is zero by construction).
  Vec3 normal(0.0, -d.z(), d.y());
  normal /= normal.norm();
  const int nspan = static_cast<int>(spec.span_fractions.size()) - 1;
  const int nchord = static_cast<int>(spec.chord_fractions.size()) - 1;
  std::vector<Box> boxes;
  boxes.reserve(static_cast<std::size_t>(nspan) * nchord);
  for (int is = 0; is < nspan; ++is) {
    const double s0 = spec.span_fractions[is], s1 = spec.span_fractions[is + 1];
    const Vec3 le0 = spec.p1 + s0 * d, le1 = spec.p1 + s1 * d;
    const double c0 = spec.chord12 + s0 * (spec.chord43 - spec.chord12);
    const double c1 = spec.chord12 + s1 * (spec.chord43 - spec.chord12);
    for (int ic = 0; ic < nchord; ++ic) {
      const double f0 = spec.chord_fractions[ic], f1 = spec.chord_fractions[ic + 1];
      Box b;
      b.id = spec.eid + ic + nchord * is;
      b.caero_id = spec.eid;
      b.igid = spec.igid;
      b.i_span = is;
      b.i_chord = ic;
      b.corner[0] = le0 + Vec3(f0 * c0, 0, 0);
      b.corner[1] = le0 + Vec3(f1 * c0, 0, 0);
      b.corner[2] = le1 + Vec3(f1 * c1, 0, 0);
      b.corner[3] = le1 + Vec3(f0 * c1, 0, 0);
      FinishBoxGeometry(b, normal);
      boxes.push_back(b);
    }
  }
  return boxes;
}

void RectangularWingOptions::validate() const {
  if (!(chord > 0)) throw InputError(fmt::format("RectangularWingOptions.chord = {}: must be > 0", chord));
  if (!(span > 0)) throw InputError(fmt::format("RectangularWingOptions.span = {}: must be > 0", span));
  if (nspan < 1) throw InputError(fmt::format("RectangularWingOptions.nspan = {}: must be >= 1", nspan));
  if (nchord < 1)
    throw InputError(fmt::format("RectangularWingOptions.nchord = {}: must be >= 1", nchord));
  if (symmetry_xz < -1 || symmetry_xz > 1)
    throw InputError(fmt::format("RectangularWingOptions.symmetry_xz = {}: must be -1, 0 or +1",
                                 symmetry_xz));
}

Mesh MakeRectangularWing(const RectangularWingOptions& o) {
  o.validate();
  PanelSpec p;
  p.eid = o.eid;
  p.p1 = Vec3(0.0, o.y_inboard, 0.0);
  p.p4 = Vec3(0.0, o.y_inboard + o.span, 0.0);
  p.chord12 = p.chord43 = o.chord;
  p.span_fractions = UniformFractions(o.nspan);
  p.chord_fractions = UniformFractions(o.nchord);
  Mesh m;
  m.boxes = DividePanel(p);
  m.refc = o.chord;
  m.symmetry.xz = o.symmetry_xz;
  return m;
}

}  // namespace dlmf::aero
