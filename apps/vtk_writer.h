// VTK XML files of the body's line of nodes (.vtu) and their time collection (.pvd), for ParaView.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "apps/checked_file.h"

namespace vmbeam::app {

/// One point-data array: one value per node.
struct PointArray {
  std::string_view name;
  std::span<const double> values;
};

/// Writes an UnstructuredGrid of the nodes at (x, y, 0), joined by one VTK_LINE cell per
/// element, with the given point arrays. ASCII with 12 significant digits, so a file can
/// be read (and diffed) as text; every array must have one value per node.
void write_vtu_line(CheckedFile& file, std::span<const double> x, std::span<const double> y,
                    std::span<const PointArray> arrays);

/// The .pvd collection ParaView loads to animate a series of .vtu files.
class PvdCollection {
 public:
  /// Records the file written for time t (a name relative to the .pvd's folder).
  void add(double t, std::string file) { entries_.push_back({t, std::move(file)}); }
  /// Writes the collection (the files in the order added).
  void write(CheckedFile& file) const;
  std::size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    double t;
    std::string file;
  };
  std::vector<Entry> entries_;
};

}  // namespace vmbeam::app
