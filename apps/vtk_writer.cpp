#include "apps/vtk_writer.h"

#include <stdexcept>

namespace vmbeam::app {

namespace {

// VTK_LINE, the two-node cell (VTK file formats, "Cell types").
constexpr int kVtkLine = 3;

void put_values(std::ostream& os, std::span<const double> v) {
  for (std::size_t i = 0; i < v.size(); ++i) os << (i % 6 ? " " : "\n          ") << v[i];
  os << '\n';
}

}  // namespace

void write_vtu_line(CheckedFile& file, std::span<const double> x, std::span<const double> y,
                    std::span<const PointArray> arrays) {
  const std::size_t n = x.size();
  if (y.size() != n) throw std::logic_error("write_vtu_line: x and y differ in length");
  for (const auto& a : arrays) {
    if (a.values.size() != n) throw std::logic_error("write_vtu_line: array " + std::string(a.name) + " has the wrong length");
  }
  const std::size_t cells = n > 0 ? n - 1 : 0;
  file.precision(12);
  file.write([&](std::ostream& os) {
    os << "<?xml version=\"1.0\"?>\n"
          "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
          "  <UnstructuredGrid>\n"
       << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << cells << "\">\n"
       << "      <PointData>\n";
    for (const auto& a : arrays) {
      os << "        <DataArray type=\"Float64\" Name=\"" << a.name << "\" format=\"ascii\">";
      put_values(os, a.values);
      os << "        </DataArray>\n";
    }
    os << "      </PointData>\n"
          "      <Points>\n"
          "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n; ++i) os << "          " << x[i] << ' ' << y[i] << " 0\n";
    os << "        </DataArray>\n"
          "      </Points>\n"
          "      <Cells>\n"
          "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
    for (std::size_t e = 0; e < cells; ++e) os << "          " << e << ' ' << e + 1 << '\n';
    os << "        </DataArray>\n"
          "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
    for (std::size_t e = 0; e < cells; ++e) os << "          " << 2 * (e + 1) << '\n';
    os << "        </DataArray>\n"
          "        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
    for (std::size_t e = 0; e < cells; ++e) os << "          " << kVtkLine << '\n';
    os << "        </DataArray>\n"
          "      </Cells>\n"
          "    </Piece>\n"
          "  </UnstructuredGrid>\n"
          "</VTKFile>\n";
  });
}

void PvdCollection::write(CheckedFile& file) const {
  file.precision(12);
  file.write([&](std::ostream& os) {
    os << "<?xml version=\"1.0\"?>\n"
          "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
          "  <Collection>\n";
    for (const auto& e : entries_) {
      os << "    <DataSet timestep=\"" << e.t << "\" group=\"\" part=\"0\" file=\"" << e.file << "\"/>\n";
    }
    os << "  </Collection>\n"
          "</VTKFile>\n";
  });
}

}  // namespace vmbeam::app
