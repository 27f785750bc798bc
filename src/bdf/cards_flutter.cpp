// Readers of FLFACT, FLUTTER, TABDMP1, DMI and PARAM.
// Field layouts and defaults: MSC Nastran Quick Reference Guide (bulk data entries). FLFACT's
// THRU form uses the QRG formula (design.md §9):
//   F_i = [F1 (FNF-FMID)(NF-i) + FNF (FMID-F1)(i-1)] / [(FNF-FMID)(NF-i) + (FMID-F1)(i-1)],
// FMID default (F1+FNF)/2, which makes the spacing linear.
#include <algorithm>
#include <cmath>
#include <map>

#include "detail_card_readers.h"
#include "detail_field_rules.h"

namespace dlmf::bdf::detail {

/// Most values the THRU form of FLFACT may generate. Each value is a flutter loop (PK: one
/// eigen-solution per root and trial k; the results keep every root of every loop), so 10000
/// is generous — MSC decks use tens — while 1e9 (8 GB for the list alone) is refused at once.
constexpr int kMaxFlfactValues = 10000;

/// An FLFACT value is a density (ratio), a Mach number, a velocity or a reduced frequency:
/// in any unit system its magnitude is 0 or between 1e-30 and 1e30. Beyond, it is a typing or
/// unit error, and the flutter matrices overflow (V = 1e300 gave roots at 4.9e-324 Hz) or
/// lose the aerodynamics (V = 1e-300 made k = b Im p / V infinite).
void CheckFlfactMagnitude(CardView& c, int i, const char* name, double v) {
  if (c.Kind(i) != FieldKind::kReal || v == 0.0) return;
  const double a = std::abs(v);
  if (a < 1e-30 || a > 1e30)
    c.Error(i, name, "expected 0.0 or a magnitude between 1e-30 and 1e30 (a density ratio, Mach "
                     "number, velocity or reduced frequency in deck units); beyond, the flutter "
                     "matrices overflow or the aerodynamic forces vanish");
}

void ReadFlfact(CardView& c, DeckBuilder& b) {
  Flfact f;
  f.sid = PositiveInt(c, 1, "SID");
  if (c.Kind(3) == FieldKind::kString && Upper(c.Text(3)) == "THRU") {
    double f1 = c.Real(2, "F1");
    CheckFlfactMagnitude(c, 2, "F1", f1);
    double fnf = c.Real(4, "FNF");
    CheckFlfactMagnitude(c, 4, "FNF", fnf);
    int nf = PositiveInt(c, 5, "NF");
    if (c.Kind(5) == FieldKind::kInteger && nf > kMaxFlfactValues)
      c.Error(5, "NF",
              "expected at most " + std::to_string(kMaxFlfactValues) + " values: the list would "
              "hold " + std::to_string(nf) + " values (" +
              std::to_string(static_cast<long long>(nf) * 8) + " bytes for the list alone, and one "
              "flutter loop each)");
    double fmid = c.RealOr(6, "FMID", 0.5 * (f1 + fnf));
    c.NoMoreThan(7);
    if (c.ok() && f1 != fnf) {
      double lo = std::min(f1, fnf), hi = std::max(f1, fnf);
      if (!(fmid > lo && fmid < hi))
        c.Error(6, "FMID", "expected FMID strictly between F1 and FNF");
    }
    if (c.ok()) {
      if (nf == 1) {
        f.values.push_back(f1);
      } else {
        for (int i = 1; i <= nf; ++i) {
          double wa = (fnf - fmid) * (nf - i), wb = (fmid - f1) * (i - 1);
          double den = wa + wb;
          f.values.push_back(den == 0.0 ? f1 : (f1 * wa + fnf * wb) / den);
        }
      }
    }
  } else {
    for (int i = 2; i < c.size(); ++i) {
      if (c.Blank(i)) continue;
      if (static_cast<int>(f.values.size()) >= kMaxFlfactValues) {
        c.Error(i, "Fi", "expected at most " + std::to_string(kMaxFlfactValues) +
                             " values in one FLFACT list");
        break;
      }
      f.values.push_back(c.Real(i, "Fi"));
      CheckFlfactMagnitude(c, i, "Fi", f.values.back());
    }
    if (f.values.empty() && c.ok()) c.Error(2, "F1", "required field is blank; expected a real number");
  }
  f.where = c.where();
  StoreUnique(b, c, "FLFACT", b.deck.flfact, f.sid, f, 1, "SID");
}

void ReadFlutter(CardView& c, DeckBuilder& b) {
  Flutter f;
  f.sid = PositiveInt(c, 1, "SID");
  f.method = c.Str(2, "METHOD");
  static const char* kMethods[] = {"K", "KE", "PK", "PKNL", "PKS", "PKNLS"};
  if (!f.method.empty() && std::none_of(std::begin(kMethods), std::end(kMethods),
                                        [&](const char* m) { return f.method == m; }))
    c.Error(2, "METHOD", "expected K, KE, PK, PKNL, PKS or PKNLS");
  f.dens = PositiveInt(c, 3, "DENS");
  f.mach = PositiveInt(c, 4, "MACH");
  f.rfreq = PositiveInt(c, 5, "RFREQ");
  f.imeth = c.StrOr(6, "IMETH", "L");
  if (f.imeth != "L" && f.imeth != "S" && f.imeth != "TCUB")
    c.Error(6, "IMETH", "expected L, S or TCUB");
  if (f.method == "PKS" || f.method == "PKNLS") {
    f.omax = c.OptReal(7, "OMAX");
  } else if (!c.Blank(7)) {
    f.nvalue = PositiveInt(c, 7, "NVALUE");
  }
  f.eps = PositiveRealOr(c, 8, "EPS", 1.0e-3);
  c.NoMoreThan(9);
  f.where = c.where();
  StoreUnique(b, c, "FLUTTER", b.deck.flutter, f.sid, f, 1, "SID");
}

void ReadTabdmp1(CardView& c, DeckBuilder& b) {
  Tabdmp1 t;
  t.tid = PositiveInt(c, 1, "TID");
  t.type = c.StrOr(2, "TYPE", "G");
  if (t.type != "G" && t.type != "CRIT" && t.type != "Q") c.Error(2, "TYPE", "expected G, CRIT or Q");
  for (int k = 3; k <= 8; ++k)  // fields 4-9 of the first line are blank
    if (!c.Blank(k)) {
      c.Error(k, nullptr, "unexpected data: the table points start on the continuation line");
      break;
    }
  bool ended = false;
  int n = c.size();
  int i = 9;
  for (; i < n; ++i) {
    if (c.Blank(i)) continue;
    if (c.Kind(i) == FieldKind::kString) {
      std::string w = Upper(c.Text(i));
      if (w == "ENDT") {
        ended = true;
        break;
      }
      if (w == "SKIP") {
        ++i;  // a SKIP pair
        continue;
      }
    }
    double f = c.Real(i, "Fi");
    double g = c.Real(i + 1, "Gi");
    t.points.emplace_back(f, g);
    ++i;
  }
  if (ended) {
    for (int k = i + 1; k < n; ++k)
      if (!c.Blank(k)) {
        c.Error(k, nullptr, "unexpected data after ENDT");
        break;
      }
  } else if (c.ok()) {
    c.Error(n, "ENDT", "required field is missing; expected ENDT to close the table");
  }
  if (t.points.empty() && c.ok()) c.Error(9, "F1", "required field is blank; expected a real number");
  t.where = c.where();
  StoreUnique(b, c, "TABDMP1", b.deck.tabdmp1, t.tid, t, 1, "TID");
}

void ReadDmi(CardView& c, DeckBuilder& b) {
  c.SetLabel("DMI " + Upper(c.Text(1)));
  if (c.Kind(1) != FieldKind::kString) {
    c.Str(1, "NAME");
    return;
  }
  b.dmi.push_back(&c.raw());
}

void AssembleDmi(DeckBuilder& b) {
  // Group the cards by matrix name: header (J = 0) first, then columns in deck order.
  std::map<std::string, std::vector<const RawCard*>> by_name;
  for (const RawCard* r : b.dmi) by_name[Upper(r->fields[1].text)].push_back(r);
  for (auto& [name, cards] : by_name) {
    const RawCard* header = nullptr;
    for (const RawCard* r : cards)
      if (r->fields.size() > 2 && Trim(r->fields[2].text) == "0") {
        if (header) {
          CardView v(*r, b.diags, false);
          v.SetLabel("DMI " + name);
          v.Error(2, "J", "a second header card (J = 0) for this matrix");
        } else {
          header = r;
        }
      }
    if (!header) {
      CardView v(*cards.front(), b.diags, false);
      v.SetLabel("DMI " + name);
      v.CardError("no header card (field 3 = 0) for this matrix");
      continue;
    }
    CardView h(*header, b.diags, false);
    h.SetLabel("DMI " + name);
    Dmi d;
    d.name = name;
    d.form = h.Int(3, "FORM");
    d.tin = h.Int(4, "TIN");
    d.tout = h.IntOr(5, "TOUT", 0);
    d.rows = PositiveInt(h, 7, "M");
    d.cols = PositiveInt(h, 8, "N");
    h.NoMoreThan(9);
    static const int kForms[] = {1, 2, 3, 4, 5, 6, 8, 9};
    if (h.Kind(3) == FieldKind::kInteger &&
        std::find(std::begin(kForms), std::end(kForms), d.form) == std::end(kForms))
      h.Error(3, "FORM", "expected 1, 2, 3, 4, 5, 6, 8 or 9");
    if (h.Kind(4) == FieldKind::kInteger && (d.tin < 1 || d.tin > 4)) h.Error(4, "TIN", "expected 1, 2, 3 or 4");
    if (h.ok() && static_cast<double>(d.rows) * d.cols > 5.0e7)
      h.Error(7, "M", "matrix too large (M x N > 5e7 terms)");
    if (!h.ok()) continue;
    bool complex = d.tin >= 3;
    // FORM 3 (diagonal): the header gives N = 1 and the one column holds the diagonal (MSC QRG
    // DMI, FORM table); the matrix itself is M x M. N = M is accepted too.
    const bool diagonal = d.form == 3;
    if (diagonal && d.cols != 1 && d.cols != d.rows) {
      h.Error(8, "N", "expected N = 1 (or N = M) for a diagonal matrix (FORM 3)");
      continue;
    }
    const int stored_cols = diagonal ? 1 : d.cols;
    if (diagonal) d.cols = d.rows;
    d.values = MatXc::Zero(d.rows, d.cols);
    if (d.form == 8) d.values = MatXc::Identity(d.rows, d.cols);
    bool ok = true;
    for (const RawCard* r : cards) {
      if (r == header) continue;
      CardView v(*r, b.diags, false);
      v.SetLabel("DMI " + name);
      int j = PositiveInt(v, 2, "J");
      if (v.ok() && j > stored_cols)
        v.Error(2, "J", "column beyond N = " + std::to_string(stored_cols) +
                            (diagonal ? " (FORM 3: the diagonal is column 1)" : ""));
      int row = -1;
      bool have_value = false;
      cplx last(0.0);
      int n = v.size();
      auto put = [&](int field, int ri, cplx value) {
        if (ri > d.rows) {
          v.Error(field, "A(I,J)", "row " + std::to_string(ri) + " beyond M = " + std::to_string(d.rows));
          return false;
        }
        d.values(ri - 1, diagonal ? ri - 1 : j - 1) = value;
        return true;
      };
      for (int i = 3; i < n && v.ok(); ++i) {
        if (v.Blank(i)) continue;
        FieldKind k = v.Kind(i);
        if (k == FieldKind::kInteger) {
          row = PositiveInt(v, i, "Ii");
          have_value = false;
          continue;
        }
        if (k == FieldKind::kString && Upper(v.Text(i)) == "THRU") {
          // "Ii A(Ii,J) THRU Ik": the last value repeated through row Ik (MSC QRG DMI; the
          // same rule in pyNastran's DMI reader).
          if (!have_value) {
            v.Error(i, "THRU", "expected a value before THRU (Ii A(Ii,J) THRU Ik)");
            break;
          }
          const int end = PositiveInt(v, i + 1, "Ik");
          if (!v.ok()) break;
          if (end < row - 1) {
            v.Error(i + 1, "Ik", "expected a row >= " + std::to_string(row - 1) + " after THRU");
            break;
          }
          if (end > d.rows) {
            v.Error(i + 1, "Ik", "row " + std::to_string(end) + " beyond M = " + std::to_string(d.rows));
            break;
          }
          for (int ri = row; ri <= end; ++ri) put(i + 1, ri, last);
          ++i;
          row = -1;  // a row number must start the next run
          have_value = false;
          continue;
        }
        if (row < 0) {
          v.Error(i, "I1", "expected the row number (integer) before the first value");
          break;
        }
        double re = v.Real(i, "A(I,J)");
        double im = 0.0;
        if (complex) {
          im = v.Real(i + 1, "A(I,J) imaginary");
          ++i;
        }
        if (!v.ok() || !put(i, row, cplx(re, im))) break;
        last = cplx(re, im);
        have_value = true;
        ++row;
      }
      ok = ok && v.ok();
    }
    if (!ok) continue;
    if (d.form == 6) {  // symmetric: complete the triangle that was not given
      for (int i = 0; i < d.rows; ++i)
        for (int k = 0; k < d.cols && k < d.rows; ++k)
          if (d.values(i, k) == cplx(0.0) && i < d.cols && k < d.rows) d.values(i, k) = d.values(k, i);
    }
    d.where = h.where();
    b.deck.dmi.emplace(name, std::move(d));
  }
}

void ReadParam(CardView& c, DeckBuilder& b) {
  Param p;
  p.name = c.Str(1, "N");
  c.SetLabel("PARAM " + (p.name.empty() ? c.Text(1) : p.name));
  p.text1 = c.Text(2);
  p.text2 = c.Text(3);
  switch (c.Kind(2)) {
    case FieldKind::kInteger:
      p.int1 = ParseInteger(p.text1);
      p.real1 = static_cast<double>(p.int1.value_or(0));
      break;
    case FieldKind::kReal: p.real1 = ParseReal(p.text1); break;
    case FieldKind::kBlank: c.Error(2, "V1", "required field is blank; expected the parameter value"); break;
    case FieldKind::kString: break;
    case FieldKind::kBad: c.Error(2, "V1", "expected an integer, a real number or a name"); break;
  }
  c.NoMoreThan(4);
  p.where = c.where();
  if (!c.ok()) return;
  auto it = b.deck.params.find(p.name);
  if (it != b.deck.params.end()) {
    if (it->second.text1 != p.text1 || it->second.text2 != p.text2)
      c.Warning(2, "V1", "PARAM given again; this value replaces '" + it->second.text1 +
                             "' of " + it->second.where.file + ":" + std::to_string(it->second.where.line));
    it->second = std::move(p);
  } else {
    b.deck.params.emplace(p.name, std::move(p));
  }
}

}  // namespace dlmf::bdf::detail
