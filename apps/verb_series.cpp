// `vmbeam series`: the series solution of the deck (closed form or Galerkin), in run's output formats.
#include <fmt/core.h>

#include <nlohmann/json.hpp>

#include "apps/interrupt.h"
#include "apps/model_builder.h"
#include "apps/output_folder.h"
#include "apps/output_sinks.h"
#include "apps/series_setup.h"
#include "apps/verbs.h"

namespace vmbeam::app {

int verb_series(const Deck& deck, const VerbOptions& opt) {
  const auto times = output_times(deck);
  SeriesRun series(deck);
  const fem::Body body = build_body(deck);
  const std::vector<double> stations = body.mesh().x;

  const InterruptGuard interrupts;  // see verb_run.cpp
  OutputFolder folder(opt.output());
  HistorySink history(folder);
  ShapesSink shapes(folder);
  const double e_static = series.static_elongation();
  ElongationTracker tracker(e_static);
  for (const OutputTime& ot : times) {
    interrupts.throw_if_requested();
    const HistoryRow r = series.row(ot.t);
    history.add(r);
    tracker.add(r.t, r.elongation);
    if (ot.shape) shapes.add_rows([&](std::ostream& os) { series.write_shape(os, ot.t, stations); });
  }
  nlohmann::json j = series.summary();
  j["deck"] = deck.path;
  j["rows"] = times.size();
  j["static_elongation"] = e_static;
  j["elongation"] = tracker.json();
  history.close();
  shapes.close();
  folder.write_json("summary.json", j);
  interrupts.throw_if_requested();
  folder.commit();
  if (opt.json) {
    fmt::print("{}\n", j.dump());
  } else {
    if (series.kind() == SeriesKind::galerkin) {
      fmt::print("Galerkin series ({} axial and {} lateral modes of the uniform case, tolerance {:g}) at {} output times\n",
                 deck.series.terms, deck.series.lateral_terms, kGalerkinTolerance, times.size());
    } else {
      fmt::print("Series ({} form, {} axial and {} lateral terms) at {} output times\n", deck.series.form,
                 deck.series.terms, deck.series.lateral_terms, times.size());
    }
    print_periods(j["elongation"]);
    fmt::print("  wrote {}/history.csv, shapes.csv, summary.json\n", folder.path());
  }
  return 0;
}

}  // namespace vmbeam::app
