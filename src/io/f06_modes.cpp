// Implementation of dlmf/io/f06_modes.h.
#include "dlmf/io/f06_modes.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <optional>
#include <map>
#include <set>

#include "detail_text.h"
#include "dlmf/common/error.h"

namespace dlmf::io {
namespace {

using detail::ThrowAt;
using detail::Tokens;
using detail::Trim;

constexpr std::string_view kEigenvalueHeading = "R E A L   E I G E N V A L U E S";
constexpr std::string_view kEigenvectorHeading = "R E A L   E I G E N V E C T O R   N O .";

bool IsPageEject(const std::string& l) { return !l.empty() && l[0] == '1'; }

// "0 ...  SUBCASE 2" at the end of a page-header line.
std::optional<int> SubcaseOf(const std::string& l) {
  if (l.empty() || l[0] != '0') return std::nullopt;
  const auto t = Tokens(l);
  if (t.size() < 2 || t[t.size() - 2] != "SUBCASE") return std::nullopt;
  const auto v = detail::ParseInt(t.back());
  if (!v) return std::nullopt;
  return static_cast<int>(*v);
}

double Real(const std::string& path, int line, std::string_view text, const char* what) {
  const auto v = detail::ParseFortranReal(text);
  if (!v) ThrowAt(path, line, fmt::format("{} = '{}': expected a real number", what, std::string(text)));
  return *v;
}

}  // namespace

F06ModeTables ReadF06ModeTables(const std::string& path) {
  const std::vector<std::string> lines = detail::ReadLines(path);
  F06ModeTables out;
  int subcase = 0;
  const std::size_t n = lines.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::string& l = lines[i];
    if (const auto s = SubcaseOf(l)) subcase = *s;
    if (l.find(kEigenvalueHeading) != std::string::npos) {
      F06EigenvalueTable t;
      t.subcase = subcase;
      t.line = static_cast<int>(i) + 1;
      std::size_t k = i + 1;
      if (k < n && !Trim(lines[k]).empty() && Trim(lines[k]).front() == '(') t.caption = std::string(Trim(lines[k++]));
      // Column headings: up to the line starting with "NO." (MODE NO. / EXTRACTION ORDER).
      std::size_t h = k;
      while (h < n && h < k + 4 && Tokens(lines[h]).empty()) ++h;
      if (h >= n || lines[h].find("MODE") == std::string::npos || lines[h].find("EXTRACTION") == std::string::npos)
        ThrowAt(path, static_cast<int>(h) + 1, "eigenvalue table: expected the column headings "
                                               "'MODE EXTRACTION EIGENVALUE RADIANS CYCLES ...'");
      k = h + 1;
      if (k < n && Trim(lines[k]).rfind("NO.", 0) == 0) ++k;
      for (; k < n; ++k) {
        const std::string& r = lines[k];
        if (IsPageEject(r)) break;
        const auto tok = Tokens(r);
        if (tok.empty() || !detail::ParseInt(tok[0])) break;
        const int ln = static_cast<int>(k) + 1;
        if (tok.size() != 7)
          ThrowAt(path, ln, fmt::format("eigenvalue row has {} fields, expected 7 (MODE NO., "
                                        "EXTRACTION ORDER, EIGENVALUE, RADIANS, CYCLES, "
                                        "GENERALIZED MASS, GENERALIZED STIFFNESS)", tok.size()));
        F06EigenvalueRow row;
        row.mode = static_cast<int>(*detail::ParseInt(tok[0]));
        const auto order = detail::ParseInt(tok[1]);
        if (!order) ThrowAt(path, ln, fmt::format("EXTRACTION ORDER = '{}': expected an integer", std::string(tok[1])));
        row.extraction_order = static_cast<int>(*order);
        row.eigenvalue = Real(path, ln, tok[2], "EIGENVALUE");
        row.radians = Real(path, ln, tok[3], "RADIANS");
        row.cycles = Real(path, ln, tok[4], "CYCLES");
        row.generalized_mass = Real(path, ln, tok[5], "GENERALIZED MASS");
        row.generalized_stiffness = Real(path, ln, tok[6], "GENERALIZED STIFFNESS");
        t.rows.push_back(row);
      }
      // A continuation page of the previous table?
      F06EigenvalueTable* prev = out.eigenvalues.empty() ? nullptr : &out.eigenvalues.back();
      const bool continues = prev && !t.rows.empty() && t.rows.front().mode != 1 &&
                             prev->subcase == t.subcase && !prev->rows.empty() &&
                             t.rows.front().mode == prev->rows.back().mode + 1;
      const int expected_first = continues ? prev->rows.back().mode + 1 : 1;
      for (std::size_t r = 0; r < t.rows.size(); ++r) {
        const int want = expected_first + static_cast<int>(r);
        if (t.rows[r].mode != want)
          ThrowAt(path, t.line + static_cast<int>(k - i) - static_cast<int>(t.rows.size() - r),
                  fmt::format("eigenvalue table: MODE NO. = {}, expected {} (modes count up by one "
                              "from 1)", t.rows[r].mode, want));
      }
      if (continues)
        prev->rows.insert(prev->rows.end(), t.rows.begin(), t.rows.end());
      else
        out.eigenvalues.push_back(std::move(t));
      i = k - 1;
      continue;
    }
    const std::size_t at = l.find(kEigenvectorHeading);
    if (at != std::string::npos) {
      const int ln = static_cast<int>(i) + 1;
      const auto mode = detail::ParseInt(std::string_view(l).substr(at + kEigenvectorHeading.size()));
      if (!mode) ThrowAt(path, ln, "eigenvector heading: expected the mode number after 'N O .'");
      double eigenvalue = 0.0;
      for (std::size_t b = i; b + 3 > i && b > 0; --b) {  // "EIGENVALUE =" on one of 2 lines above
        const std::string& p = lines[b - 1];
        const auto e = p.find("EIGENVALUE =");
        if (e != std::string::npos) {
          const auto tok = Tokens(std::string_view(p).substr(e + 12));
          if (!tok.empty()) eigenvalue = Real(path, static_cast<int>(b), tok[0], "EIGENVALUE");
          break;
        }
      }
      F06EigenvectorTable* table = nullptr;
      if (!out.eigenvectors.empty() && out.eigenvectors.back().mode == *mode &&
          out.eigenvectors.back().subcase == subcase) {
        table = &out.eigenvectors.back();  // continuation page
      } else {
        out.eigenvectors.push_back({});
        table = &out.eigenvectors.back();
        table->subcase = subcase;
        table->mode = static_cast<int>(*mode);
        table->line = ln;
        table->eigenvalue = eigenvalue;
      }
      std::size_t k = i + 1;
      while (k < n && lines[k].find("POINT ID.") == std::string::npos && k < i + 4) ++k;
      if (k >= n || lines[k].find("POINT ID.") == std::string::npos)
        ThrowAt(path, static_cast<int>(i) + 2, "eigenvector table: expected the column headings "
                                               "'POINT ID.   TYPE   T1 T2 T3 R1 R2 R3'");
      std::vector<std::array<double, 6>> rows;
      for (++k; k < n; ++k) {
        const std::string& r = lines[k];
        if (IsPageEject(r)) break;
        const auto tok = Tokens(r);
        if (tok.empty() || !detail::ParseInt(tok[0])) break;
        const int rl = static_cast<int>(k) + 1;
        if (tok.size() < 2 || tok[1].size() != 1)
          ThrowAt(path, rl, "eigenvector row: expected POINT ID., TYPE (G, S, E) and values");
        if (tok[1] != "G") continue;  // scalar / extra points are not part of a 6-DOF ModeSet
        if (tok.size() != 8)
          ThrowAt(path, rl, fmt::format("eigenvector row of grid {} has {} values, expected 6 "
                                        "(T1 T2 T3 R1 R2 R3)", std::string(tok[0]), tok.size() - 2));
        table->point_ids.push_back(static_cast<int>(*detail::ParseInt(tok[0])));
        std::array<double, 6> v{};
        static constexpr const char* kNames[6] = {"T1", "T2", "T3", "R1", "R2", "R3"};
        for (int d = 0; d < 6; ++d) v[d] = Real(path, rl, tok[2 + d], kNames[d]);
        rows.push_back(v);
      }
      const Eigen::Index old = table->values.rows();
      table->values.conservativeResize(old + static_cast<Eigen::Index>(rows.size()), 6);
      for (std::size_t r = 0; r < rows.size(); ++r)
        for (int d = 0; d < 6; ++d) table->values(old + static_cast<Eigen::Index>(r), d) = rows[r][d];
      i = k - 1;
    }
  }
  return out;
}

structure::ModeSet ReadF06Modes(const std::string& path, const F06ModesOptions& options) {
  const F06ModeTables tables = ReadF06ModeTables(path);
  int subcase = options.subcase;
  if (subcase == 0 && !tables.eigenvalues.empty()) subcase = tables.eigenvalues.front().subcase;
  const F06EigenvalueTable* chosen = nullptr;
  for (const auto& t : tables.eigenvalues) {
    if (t.subcase != subcase) continue;
    if (!chosen) chosen = &t;
    if (t.caption.find("AFTER AUGMENTATION") != std::string::npos) {
      chosen = &t;
      break;
    }
  }
  if (!chosen)
    ThrowAt(path, 0, fmt::format("no 'R E A L   E I G E N V A L U E S' table{}",
                                 options.subcase ? fmt::format(" for subcase {}", subcase) : ""));
  std::map<int, const F06EigenvalueRow*> by_mode;
  for (const auto& r : chosen->rows) by_mode[r.mode] = &r;

  std::vector<const F06EigenvectorTable*> vectors;
  for (const auto& v : tables.eigenvectors)
    if (v.subcase == subcase) vectors.push_back(&v);
  std::stable_sort(vectors.begin(), vectors.end(),
                   [](const auto* a, const auto* b) { return a->mode < b->mode; });

  structure::ModeSet ms;
  ms.source = "f06:" + path;
  const auto add_mode = [&](const F06EigenvalueRow& r) {
    ms.AddEigenvalueRow(r.eigenvalue, r.cycles, r.generalized_mass, r.generalized_stiffness);
  };
  if (vectors.empty()) {
    for (const auto& r : chosen->rows) add_mode(r);
    ms.phi = MatX::Zero(0, static_cast<Eigen::Index>(chosen->rows.size()));
    return ms;
  }
  std::set<int> grids(vectors.front()->point_ids.begin(), vectors.front()->point_ids.end());
  ms.grid_ids.assign(grids.begin(), grids.end());
  ms.phi = MatX::Zero(6 * static_cast<Eigen::Index>(ms.grid_ids.size()),
                      static_cast<Eigen::Index>(vectors.size()));
  for (std::size_t j = 0; j < vectors.size(); ++j) {
    const F06EigenvectorTable& v = *vectors[j];
    if (j > 0 && v.mode == vectors[j - 1]->mode)
      ThrowAt(path, v.line, fmt::format("mode {} has two eigenvector tables in subcase {}", v.mode, subcase));
    const auto it = by_mode.find(v.mode);
    if (it == by_mode.end())
      ThrowAt(path, v.line, fmt::format("eigenvector of mode {} has no row in the eigenvalue table "
                                        "of line {}", v.mode, chosen->line));
    add_mode(*it->second);
    const std::set<int> these(v.point_ids.begin(), v.point_ids.end());
    if (these.size() != v.point_ids.size())
      ThrowAt(path, v.line, fmt::format("eigenvector of mode {} lists a grid twice", v.mode));
    if (these != grids)
      ThrowAt(path, v.line, fmt::format("eigenvector of mode {} has {} grids, mode {} has {}: every "
                                        "mode must list the same grids", v.mode, these.size(),
                                        vectors.front()->mode, grids.size()));
    for (std::size_t p = 0; p < v.point_ids.size(); ++p) {
      const auto g = std::lower_bound(ms.grid_ids.begin(), ms.grid_ids.end(), v.point_ids[p]) -
                     ms.grid_ids.begin();
      for (int d = 0; d < 6; ++d)
        ms.phi(6 * g + d, static_cast<Eigen::Index>(j)) = v.values(static_cast<Eigen::Index>(p), d);
    }
  }
  return ms;
}

}  // namespace dlmf::io
