// The output files as sinks, fed by the transient's observer (run, compare) or by the series.
#pragma once

#include <array>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "apps/checked_file.h"
#include "apps/deck.h"
#include "apps/field_sampling.h"
#include "apps/output_folder.h"
#include "apps/vtk_writer.h"
#include "dynamics/rocket_transient.h"
#include "fem/body.h"
#include "fem/quasi_static_force.h"
#include "fluid/gas.h"
#include "numerics/csv_text.h"

namespace vmbeam::app {

/// Writes x as printf's "%.12g" (the digits of a std::ostream at precision 12) into
/// [first, first + numerics::general_text_max) and returns the end: numerics::general_text's
/// text at precision 12, by a scaled 64-bit integer for 1e-15 <= |x| < 1e38 away from a
/// rounding tie, and by general_text otherwise (history rows, docs/benchmark.md "The output row").
char* history_number_text(char* first, double x);

/// One set of files in the verb's staging folder. observe() may be called at every output
/// time; close() completes the files (after it nothing is written) before the folder commits.
class OutputSink {
 public:
  virtual ~OutputSink() = default;
  virtual void observe(const dyn::TransientView& v) = 0;
  virtual void close() = 0;
  /// The names of the files written, for the verb's closing line.
  virtual std::string files() const = 0;
};

/// history.csv (or another name: compare writes two): one row per output time (README
/// "history.csv"), from the transient's view or from a row the series computed.
class HistorySink final : public OutputSink {
 public:
  explicit HistorySink(const OutputFolder& folder, std::string name = "history.csv");
  /// With `planar`, the planar model's columns Y, Ydot, theta, theta_dot, flight_path_angle
  /// follow today's (planar_history_header); the straight model's rows stay as they are.
  HistorySink(const OutputFolder& folder, std::string name, bool planar);
  void observe(const dyn::TransientView& v) override;
  void add(const HistoryRow& row);
  void close() override { file_.close(); }
  std::string files() const override { return name_; }

 private:
  std::string name_;
  CheckedFile file_;
  /// One row: the history columns and then `extra` (the planar ones), written at once.
  void write(const HistoryRow& row, std::span<const double> extra);

  bool planar_ = false;
};

/// The planar model's columns after history_header()'s (README "Planar flight").
std::string planar_history_header();
/// Y, Ydot, theta, theta_dot, flight_path_angle of the view's planar state (radians), in
/// planar_history_header's order.
std::array<double, 5> planar_values(const dyn::TransientView& v);

/// shapes.csv: the nodal fields at the shape times, from the transient's view or from rows
/// the series writes.
class ShapesSink final : public OutputSink {
 public:
  explicit ShapesSink(const OutputFolder& folder);
  void observe(const dyn::TransientView& v) override;
  /// Rows t, x, u, y, P written by `put(stream)` (the series' nodal fields at one time).
  template <class Put>
  void add_rows(Put&& put) {
    file_.write(std::forward<Put>(put));
  }
  void close() override { file_.close(); }
  std::string files() const override { return "shapes.csv"; }

 private:
  CheckedFile file_;
};

/// fields.pvd and fields_NNNNNN.vtu: the deformed line of nodes at the shape times and at
/// every `every`-th output (0: shape times only), with u, y, theta, P, m(x, t), the chamber
/// pressure and the gas velocity along the bore as point data (README "ParaView").
class VtkSink final : public OutputSink {
 public:
  VtkSink(const OutputFolder& folder, const fem::Body& body, const fluid::GasProperties& gas, int every);
  void observe(const dyn::TransientView& v) override;
  void close() override;
  std::string files() const override;

 private:
  const OutputFolder& folder_;
  const fem::Body& body_;
  fluid::GasProperties gas_;
  int every_;
  long outputs_ = 0;
  fem::QuasiStaticAxialForce flow_;  // Mdot(x) at the nodes
  PvdCollection pvd_;
  // Node arrays, sized once.
  std::vector<double> x_, y_, u_, deflection_, slope_, P_, m_, p_, v_gas_, mdot_;
};

/// The sinks the deck asks of `run` (and of `compare`'s FE run): history.csv, shapes.csv and,
/// with output.vtk, the ParaView series.
std::vector<std::unique_ptr<OutputSink>> transient_sinks(const Deck& deck, const OutputFolder& folder,
                                                         const fem::Body& body);

/// The view in the deck's output.frame: the mean axes as computed, or the case frame, whose
/// fields are the solution before the rigid modes are taken out (measured from the case's
/// undeformed position in the frame that moves with X).
dyn::TransientView framed_view(const dyn::TransientView& v, OutputFrame frame);

/// "a, b and c" of the sinks' file names.
std::string file_list(const std::vector<std::unique_ptr<OutputSink>>& sinks);

}  // namespace vmbeam::app
