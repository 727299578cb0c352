// The series solution set up from a deck (the paper's closed form or the Galerkin series), sampled in the run's formats.
#pragma once

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "apps/deck.h"
#include "apps/field_sampling.h"
#include "dynamics/series/galerkin_series.h"
#include "dynamics/series/series_solution.h"
#include "fem/body.h"

namespace vmbeam::app {

/// Relative tolerance of the Galerkin series' time integration (README "series and compare").
inline constexpr double kGalerkinTolerance = 1e-10;
/// Most axial modes the Galerkin series takes (its modal mass matrix is full).
inline constexpr int kGalerkinMaxTerms = 100;

/// Which series a deck gets (README "series and compare"): the paper's closed form for the
/// paper's body (one segment, the uniform linear burn m0 (1 - beta t), constant end forces,
/// an end time before burnout when the case has mass of its own), the Galerkin series on
/// the case's free-free modes for any other grain on one uniform case section.
enum class SeriesKind { closed_form, galerkin };

/// The series kind of a deck, or an InputError naming the key that no series can take
/// (point masses, a gimbal, case sections that differ, a model other than the paper's).
SeriesKind series_kind(const Deck& deck);

/// The paper's closed-form problem of a deck whose series_kind is closed_form.
series::SeriesProblem series_problem(const Deck& deck);

/// The body coordinates where m(x, t) of the deck's body is not smooth at t = 0: segment
/// junctions and the grains' breakpoints then (a table's x entries, a port's stations), the
/// fixed panel ends of the Galerkin quadrature.
std::vector<double> galerkin_breakpoints(const Deck& deck, const fem::Body& body);

/// The breakpoints of the deck's grains at any time t (fem::for_each_smooth_piece on each
/// segment), moving ones included: an end-burner's front, the point of a tapered grain
/// burning out between its two burnout times, a port grain's faces and wall crossings.
/// `body` must outlive the function.
std::function<void(double, std::vector<double>&)> galerkin_breakpoints_at(const Deck& deck, const fem::Body& body);

/// The times in (0, solver.t_end] where m(x, t) or the end forces have a kink in t: every
/// grain's burnout and depletion times, a table's rows, a port grain's web burnout and the
/// rows of its burn (Hermite radii, linear equilibrium pressure between them).
std::vector<double> galerkin_events(const Deck& deck, const fem::Body& body);

/// The Galerkin problem of a deck (any series_kind): the case section of the first segment,
/// m(x, t) of `body` (which must outlive the problem) with its fixed and moving breakpoints
/// and its events, the flow's end forces without gimbal, series.terms and
/// series.lateral_terms, tolerance kGalerkinTolerance.
series::GalerkinProblem galerkin_problem(const Deck& deck, const fem::Body& body);

/// The output times `run` would write: every output.every-th step of solver.dt up to
/// solver.t_end (and the last), flagged where a shape is requested.
struct OutputTime {
  double t;
  bool shape;
};
std::vector<OutputTime> output_times(const Deck& deck);

/// Evaluates the deck's series at ascending output times (the Galerkin series marches
/// forward, so a time before the last one asked for is an error).
class SeriesRun {
 public:
  explicit SeriesRun(const Deck& deck);
  /// The history.csv row at time t (energy is not defined for the series: NaN).
  HistoryRow row(double t);
  /// shapes.csv rows t, x, u, y, P at the given stations.
  void write_shape(std::ostream& os, double t, const std::vector<double>& x);
  /// The level the elongation from rest oscillates about: the static elongation under the
  /// largest end force of the run.
  double static_elongation() const { return static_elongation_; }
  SeriesKind kind() const { return kind_; }
  /// "closed-form" or "galerkin".
  const char* kind_name() const { return kind_ == SeriesKind::closed_form ? "closed-form" : "galerkin"; }
  /// summary.json fields of the series: solution, terms, and for the Galerkin series its
  /// tolerance and integration counters.
  nlohmann::json summary() const;

 private:
  void at(double t);

  const Deck& deck_;
  SeriesKind kind_;
  std::optional<series::SeriesProblem> problem_;
  std::unique_ptr<series::SeriesSolution> solution_;
  std::shared_ptr<const fem::Body> body_;
  std::unique_ptr<series::GalerkinSeries> galerkin_;
  double static_elongation_ = 0.0;
};

}  // namespace vmbeam::app
