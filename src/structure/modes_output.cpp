// Implementation of dlmf/structure/modes_output.h.
#include "dlmf/structure/modes_output.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "dlmf/common/atomic_file.h"
#include "dlmf/common/error.h"
#include "dlmf/common/gnuplot.h"

namespace dlmf::structure {

namespace {

// Title, caption and headings, then rows [first, last) of the table.
std::string EigenvalueTable(const ModeSet& ms, const std::string& caption, int first, int last) {
  std::string s;
  s += "                                              R E A L   E I G E N V A L U E S\n";
  // MSC centres the caption on the title (column 61.5): 41 blanks before a 41-character one.
  if (!caption.empty())
    s += std::string(caption.size() < 123 ? (123 - caption.size()) / 2 : 0, ' ') + caption + "\n";
  s += "   MODE    EXTRACTION      EIGENVALUE            RADIANS             CYCLES            "
       "GENERALIZED         GENERALIZED\n";
  s += "    NO.       ORDER                                                                       "
       "MASS              STIFFNESS\n";
  for (int k = first; k < last; ++k) {
    const double lam = ms.eigenvalue[k];
    const double w = std::sqrt(std::abs(lam));
    // MSC's (I9, I10, 5(7X, 1P, E13.6)): the numbers end under the headings' columns.
    s += fmt::format("{:9d}{:10d}       {:13.6E}       {:13.6E}       {:13.6E}       {:13.6E}"
                     "       {:13.6E}\n",
                     k + 1, k + 1, lam, w, w / (2 * kPi), ms.generalized_mass[k],
                     ms.generalized_stiffness[k]);
  }
  return s;
}

}  // namespace

std::string FormatRealEigenvalues(const ModeSet& ms, const std::string& caption) {
  return EigenvalueTable(ms, caption, 0, ms.n_modes());
}

std::vector<std::string> FormatRealEigenvaluePages(const ModeSet& ms, const std::string& caption,
                                                   int rows_per_page) {
  if (rows_per_page < 1)
    throw InputError(fmt::format("FormatRealEigenvaluePages rows_per_page = {}: must be >= 1",
                                 rows_per_page));
  std::vector<std::string> pages;
  int k = 0;
  do {
    const int last = std::min(ms.n_modes(), k + rows_per_page);
    pages.push_back(" \n" + EigenvalueTable(ms, caption, k, last));
    k = last;
  } while (k < ms.n_modes());
  return pages;
}

std::string FormatFrequencyCsv(const ModeSet& ms) {
  std::string s = "mode,eigenvalue,radians,cycles_hz,generalized_mass,generalized_stiffness\n";
  for (int k = 0; k < ms.n_modes(); ++k) {
    const double lam = ms.eigenvalue[k];
    const double w = std::sqrt(std::abs(lam));
    s += fmt::format("{},{:.16e},{:.16e},{:.16e},{:.16e},{:.16e}\n", k + 1, lam, w,
                     w / (2 * kPi), ms.generalized_mass[k], ms.generalized_stiffness[k]);
  }
  return s;
}

void WriteFrequencyCsv(const std::string& path, const ModeSet& modes) {
  WriteStringAtomically(path, FormatFrequencyCsv(modes));
}

void ModePlotOptions::validate() const {
  if (width < 100 || height < 100)
    throw InputError(fmt::format("ModePlotOptions.width/height = {}x{}: must be >= 100", width,
                                 height));
  if (scale < 0) throw InputError(fmt::format("ModePlotOptions.scale = {}: must be >= 0", scale));
  if (!std::filesystem::is_directory(directory))
    throw InputError(fmt::format("ModePlotOptions.directory = '{}': not a directory", directory));
}

namespace {
std::string ShellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
}  // namespace

std::vector<std::string> PlotModeShapes(const FeModel& model, const ModeSet& ms,
                                        const ModePlotOptions& o) {
  o.validate();
  if (std::system(fmt::format("{} --version > /dev/null 2>&1", ShellQuote(o.gnuplot)).c_str()) != 0)
    throw InputError(fmt::format("gnuplot not found ('{}'): install gnuplot-nox or set "
                                 "ModePlotOptions.gnuplot to the executable",
                                 o.gnuplot));
  // Model size for the default scale.
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (const auto& x : model.x_basic) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  const double size = model.x_basic.empty() ? 1.0 : std::max((hi - lo).norm(), 1e-12);
  std::vector<int> list = o.modes;
  if (list.empty())
    for (int k = 1; k <= ms.n_modes(); ++k) list.push_back(k);
  std::vector<std::string> pngs;
  for (int mode : list) {
    if (mode < 1 || mode > ms.n_modes())
      throw InputError(fmt::format("ModePlotOptions.modes: mode {} is not in 1..{}", mode,
                                   ms.n_modes()));
    const int j = mode - 1;
    double umax = 0;
    for (int i = 0; i < static_cast<int>(ms.grid_ids.size()); ++i)
      umax = std::max(umax, ms.phi.block<3, 1>(6 * i, j).norm());
    const double scale = o.scale > 0 ? o.scale : (umax > 0 ? 0.1 * size / umax : 0.0);
    auto point = [&](int grid, bool deformed) {
      const int i = model.grid_index.at(grid);
      Vec3 x = model.x_basic[i];
      const int row = ms.Row(grid, 1);
      if (deformed && row >= 0) x += scale * ms.phi.block<3, 1>(row, j);
      return x;
    };
    std::ostringstream dat;
    for (int pass = 0; pass < 2; ++pass) {
      dat << (pass == 0 ? "# undeformed\n" : "# deformed\n");
      for (const auto& e : model.edges) {
        const Vec3 a = point(e.grid_a, pass == 1), b = point(e.grid_b, pass == 1);
        // one segment per row (x y z dx dy dz), drawn as head-less vectors: splot would join
        // equal-length scans of a gridded file into a mesh
        const Vec3 dd = b - a;
        dat << fmt::format("{:.9g} {:.9g} {:.9g} {:.9g} {:.9g} {:.9g}\n", a.x(), a.y(), a.z(),
                           dd.x(), dd.y(), dd.z());
      }
      dat << "\n\n";  // two blank lines separate gnuplot data blocks (index 0 / 1)
    }
    const std::filesystem::path dir(o.directory);
    const std::string base = fmt::format("{}_{}", o.stem, mode);
    const std::string dat_path = (dir / (base + ".dat")).string();
    const std::string gp_path = (dir / (base + ".gp")).string();
    const std::string png_path = (dir / (base + ".png")).string();
    WriteStringAtomically(dat_path, dat.str());
    const std::string script = fmt::format(
        "set terminal pngcairo size {0},{1} noenhanced\n"
        "set output {2}\n"
        "set title 'Mode {3}: {4:.6g} Hz (scale {5:.3g})'\n"
        "set xlabel 'X basic'\nset ylabel 'Y basic'\nset zlabel 'Z basic'\n"
        "set view equal xyz\nset view 60,30\nset grid\n"
        "splot {6} index 0 using 1:2:3:4:5:6 with vectors nohead lc rgb '#999999' dt 2 "
        "title 'undeformed', \\\n"
        "      {6} index 1 using 1:2:3:4:5:6 with vectors nohead lc rgb '#1f4fbf' lw 2 "
        "title 'deformed', \\\n"
        "      {6} index 1 using 1:2:3 with points lc rgb '#1f4fbf' pt 7 ps 0.6 notitle\n",
        o.width, o.height, GnuplotQuote(base + ".png"), mode, ms.frequency_hz[j], scale,
        GnuplotQuote(base + ".dat"));
    WriteStringAtomically(gp_path, script);
    // The picture is staged and renamed into place only when gnuplot made it (gnuplot.h): a
    // killed or failed run leaves no half-written PNG and no temporary behind.
    RunGnuplot(gp_path, o.gnuplot);
    pngs.push_back(png_path);
  }
  return pngs;
}

}  // namespace dlmf::structure
