#include "apps/mode_shapes_output.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "apps/vtk_writer.h"

namespace vmbeam::app {

namespace {

struct NamedMode {
  std::string name;
  const fem::Mode* mode;
};

std::vector<NamedMode> named(const fem::ModalResult& r, const std::string& prefix) {
  std::vector<NamedMode> out;
  for (std::size_t k = 0; k < r.rigid.size(); ++k) out.push_back({fmt::format("{}rigid_{}", prefix, k + 1), &r.rigid[k]});
  for (std::size_t k = 0; k < r.flexible.size(); ++k) out.push_back({fmt::format("{}mode_{}", prefix, k + 1), &r.flexible[k]});
  return out;
}

// Node values of a shape: every value for the axial field, every `stride`-th from `offset`
// for the lateral one (y at 2i, theta at 2i + 1).
double at(const fem::Mode& m, int i, int stride, int offset) { return m.shape[stride * i + offset]; }

void write_table(const OutputFolder& folder, const std::string& name, const fem::Mesh& mesh,
                 const std::vector<NamedMode>& modes, int stride) {
  CheckedFile file = folder.create(name);
  file.precision(12);
  file.write([&](std::ostream& os) {
    os << "x";
    for (const auto& m : modes) os << ',' << m.name;
    os << '\n';
    for (int i = 0; i < mesh.node_count(); ++i) {
      os << mesh.x[i];
      for (const auto& m : modes) os << ',' << at(*m.mode, i, stride, 0);
      os << '\n';
    }
  });
  file.close();
}

}  // namespace

void write_mode_shapes(const OutputFolder& folder, const fem::Mesh& mesh, const dyn::FrozenModes& modes) {
  const auto axial = named(modes.axial, "");
  auto lateral = named(modes.lateral, "");
  for (auto& m : named(modes.lateral_unstressed, "unstressed_")) lateral.push_back(std::move(m));
  write_table(folder, "axial_modes.csv", mesh, axial, 1);
  write_table(folder, "lateral_modes.csv", mesh, lateral, 2);

  const int n = mesh.node_count();
  const double display = 0.05 * mesh.length();
  std::vector<double> x(n), y(n), u(n), defl(n), slope(n), zero(n, 0.0);
  PvdCollection pvd;
  auto write_one = [&](const NamedMode& m, const std::string& field) {
    const bool is_axial = field == "axial";
    double peak = 0.0;
    for (int i = 0; i < n; ++i) {
      u[i] = is_axial ? at(*m.mode, i, 1, 0) : 0.0;
      defl[i] = is_axial ? 0.0 : at(*m.mode, i, 2, 0);
      slope[i] = is_axial ? 0.0 : at(*m.mode, i, 2, 1);
      peak = std::max(peak, std::abs(is_axial ? u[i] : defl[i]));
    }
    const double scale = peak > 0.0 ? display / peak : 0.0;
    for (int i = 0; i < n; ++i) {
      x[i] = mesh.x[i] + scale * u[i];
      y[i] = scale * defl[i];
    }
    const PointArray arrays[] = {{"u", u}, {"y", defl}, {"theta", slope}};
    const std::string name = fmt::format("modes_{}_{}.vtu", field, m.name);
    CheckedFile file = folder.create(name);
    write_vtu_line(file, x, y, arrays);
    file.close();
    // ParaView steps through a collection by its time values: the index of the file.
    pvd.add(static_cast<double>(pvd.size()), name);
  };
  for (const auto& m : axial) write_one(m, "axial");
  for (const auto& m : lateral) write_one(m, "lateral");
  CheckedFile file = folder.create("modes.pvd");
  pvd.write(file);
  file.close();
}

}  // namespace vmbeam::app
