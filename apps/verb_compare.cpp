// `vmbeam compare`: the FE transient against the series on the same deck and output times.
#include <fmt/core.h>

#include <nlohmann/json.hpp>

#include "apps/compare_measures.h"
#include "apps/field_sampling.h"
#include "apps/interrupt.h"
#include "apps/output_folder.h"
#include "apps/output_sinks.h"
#include "apps/series_setup.h"
#include "apps/transient_setup.h"
#include "apps/verbs.h"

namespace vmbeam::app {

namespace {

nlohmann::json optional_json(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

}  // namespace

int verb_compare(const Deck& deck, const VerbOptions& opt) {
  SeriesRun series(deck);  // validates the deck for the series first
  TransientSetup fe(deck);
  const InterruptGuard interrupts;  // see verb_run.cpp
  OutputFolder folder(opt.output());
  HistorySink h_fe(folder, "history_fe.csv");
  HistorySink h_se(folder, "history_series.csv");

  const double e_static = series.static_elongation();
  ElongationTracker tr_fe(e_static), tr_se(e_static);
  SignalPair elong, y_fwd;
  const auto output = [&](const dyn::TransientView& v) {
    const HistoryRow a = sample_history(v);
    const HistoryRow b = series.row(v.t);
    h_fe.add(a);
    h_se.add(b);
    tr_fe.add(a.t, a.elongation);
    tr_se.add(b.t, b.elongation);
    elong.t.push_back(a.t);
    elong.fe.push_back(a.elongation);
    elong.series.push_back(b.elongation);
    y_fwd.t.push_back(a.t);
    y_fwd.fe.push_back(a.y_fwd);
    y_fwd.series.push_back(b.y_fwd);
  };
  dyn::TransientStats stats;
  try {
    stats = fe.run({output, [&] { return interrupts.requested(); }});
  } catch (const dyn::StopRequested&) {
    interrupts.throw_if_requested();  // the request was the interrupt's: report it as one
    throw;
  }

  const SignalErrors ee = signal_errors(elong, true);
  nlohmann::json j = fe.summary(stats);
  const nlohmann::json sj = series.summary();
  j["series_solution"] = sj["solution"];
  j["series_terms"] = deck.series.terms;
  j["series_form"] = sj["form"];
  if (sj.contains("integration")) j["series_integration"] = sj["integration"];
  j["elongation_amplitude"] = ee.amplitude;
  j["elongation_max_rel_error"] = ee.max_rel;
  j["elongation_rms_rel_error"] = ee.rms_rel;
  j["cycles_fe"] = tr_fe.maxima_times().size();
  j["cycles_series"] = tr_se.maxima_times().size();
  j["phase_error_cycle1_percent"] = optional_json(phase_error_percent(tr_fe.maxima_times(), tr_se.maxima_times(), 1));
  j["phase_error_cycle40_percent"] = optional_json(phase_error_percent(tr_fe.maxima_times(), tr_se.maxima_times(), 40));
  nlohmann::json phases = nlohmann::json::array();
  for (std::size_t k = 1; k <= tr_fe.maxima_times().size(); ++k) {
    if (auto p = phase_error_percent(tr_fe.maxima_times(), tr_se.maxima_times(), k)) phases.push_back(*p);
  }
  j["phase_error_percent_by_cycle"] = phases;
  if (deck.initial.lateral_mode > 0) {
    const SignalErrors ye = signal_errors(y_fwd, false);
    j["y_fwd_amplitude"] = ye.amplitude;
    j["y_max_rel_error"] = ye.max_rel;
    j["y_rms_rel_error"] = ye.rms_rel;
  }
  h_fe.close();
  h_se.close();
  folder.write_json("compare.json", j);
  interrupts.throw_if_requested();
  folder.commit();
  if (opt.json) {
    fmt::print("{}\n", j.dump());
    return 0;
  }
  if (series.kind() == SeriesKind::galerkin) {
    fmt::print("FE ({} elements, {}, dt {:g}) against the Galerkin series ({} axial modes)\n",
               fe.body().mesh().element_count(), deck.solver.method, deck.solver.dt, deck.series.terms);
  } else {
    fmt::print("FE ({} elements, {}, dt {:g}) against the series ({} terms, {} form)\n",
               fe.body().mesh().element_count(), deck.solver.method, deck.solver.dt, deck.series.terms,
               deck.series.form);
  }
  fmt::print("  elongation error: max {:.3e}, rms {:.3e} of the amplitude {:.6g}\n", ee.max_rel,
             ee.rms_rel, ee.amplitude);
  auto show = [&](const char* name, const nlohmann::json& v) {
    if (v.is_null()) fmt::print("  {}: run too short\n", name);
    else fmt::print("  {}: {:.4f} % of the period\n", name, v.get<double>());
  };
  show("phase error, cycle 1", j["phase_error_cycle1_percent"]);
  show("phase error, cycle 40", j["phase_error_cycle40_percent"]);
  if (j.contains("y_max_rel_error"))
    fmt::print("  lateral y(L/2) error: max {:.3e}, rms {:.3e} of {:.6g}\n", j["y_max_rel_error"].get<double>(),
               j["y_rms_rel_error"].get<double>(), j["y_fwd_amplitude"].get<double>());
  fmt::print("  wrote {}/compare.json, history_fe.csv, history_series.csv\n", folder.path());
  return 0;
}

}  // namespace vmbeam::app
