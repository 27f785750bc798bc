// Implementation of dlmf/report/mesh_plot.h.
#include "dlmf/report/mesh_plot.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <sstream>

#include "dlmf/common/atomic_file.h"
#include "dlmf/common/error.h"
#include "dlmf/common/gnuplot.h"

namespace dlmf::report {

std::string WriteMeshPlot(const aero::AeroModel& model, const std::string& out_dir,
                          const MeshPlotOptions& options) {
  namespace fs = std::filesystem;
  if (model.mesh.boxes.empty())
    throw InputError(options.title + ": error: no aerodynamic panels: the model has no CAERO1 "
                     "boxes, so there is no mesh to draw; expected at least one CAERO1 card");
  fs::create_directories(out_dir);
  const auto& mesh = model.mesh;
  auto to_basic = [&](const Vec3& p) { return Vec3(mesh.origin_basic + mesh.R_basic_from_aero * p); };
  std::set<int> cs_boxes;
  for (const auto& c : model.control_surfaces) cs_boxes.insert(c.box_ids.begin(), c.box_ids.end());

  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (const auto& b : mesh.boxes)
    for (const auto& c : b.corner) {
      Vec3 p = to_basic(c);
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  const double extent = mesh.boxes.empty() ? 1.0 : (hi - lo).maxCoeff();
  const double arrow = 0.04 * extent;

  std::ostringstream main_boxes, cs, normals, labels;
  for (const auto& b : mesh.boxes) {
    std::ostringstream& o = cs_boxes.count(b.id) ? cs : main_boxes;
    for (int i = 0; i <= 4; ++i) {
      Vec3 p = to_basic(b.corner[i % 4]);
      o << fmt::format("{:.6g} {:.6g} {:.6g}\n", p.x(), p.y(), p.z());
    }
    o << "\n\n";
    Vec3 f = to_basic(b.force_point);
    Vec3 n = mesh.R_basic_from_aero * b.normal * arrow;
    normals << fmt::format("{:.6g} {:.6g} {:.6g} {:.6g} {:.6g} {:.6g}\n", f.x(), f.y(), f.z(),
                           n.x(), n.y(), n.z());
    labels << fmt::format("{:.6g} {:.6g} {:.6g} {}\n", f.x(), f.y(), f.z(), b.id);
  }
  const std::string base = (fs::path(out_dir) / options.stem).string();
  WriteStringAtomically(base + "_boxes.dat", main_boxes.str());
  WriteStringAtomically(base + "_cs.dat", cs.str().empty() ? std::string("nan nan nan\n") : cs.str());
  WriteStringAtomically(base + "_normals.dat", normals.str());
  WriteStringAtomically(base + "_labels.dat", labels.str());

  const bool label = static_cast<int>(mesh.boxes.size()) <= options.max_labelled_boxes;
  auto script = [&](const std::string& terminal, const std::string& ext) {
    std::string s;
    s += fmt::format("set terminal {}\n", terminal);
    s += fmt::format("set output {}\n", GnuplotQuote(options.stem + "." + ext));
    s += fmt::format("set title {} noenhanced\n",
                     GnuplotQuote(fmt::format("{} — {} boxes", options.title, mesh.boxes.size())));
    s += "set xlabel 'x basic'\nset ylabel 'y basic'\nset zlabel 'z basic'\n";
    s += "set view equal xyz\nset view 60, 30\nunset key\nset ticslevel 0\n";
    s += fmt::format(
        "splot {0} with lines lc rgb '#1f77b4' lw 1, {1} with lines lc rgb '#d62728' lw 1.5, "
        "{2} with vectors lc rgb '#2ca02c' head filled size screen 0.008,20,60",
        GnuplotQuote(options.stem + "_boxes.dat"), GnuplotQuote(options.stem + "_cs.dat"),
        GnuplotQuote(options.stem + "_normals.dat"));
    if (label)
      s += fmt::format(", {} using 1:2:3:4 with labels font ',6' tc rgb '#444444'",
                       GnuplotQuote(options.stem + "_labels.dat"));
    s += "\n";
    return s;
  };
  const std::string gp = base + ".gp";
  WriteStringAtomically(gp, script("pngcairo size 1400,1000 noenhanced", "png") +
                                script("svg size 1400,1000 noenhanced", "svg"));
  if (!options.render) return gp;
  RunGnuplot(gp);
  return base + ".png";
}

}  // namespace dlmf::report
