// `vmbeam run`: the FE transient, written through the deck's output sinks and summary.json.
#include <fmt/core.h>

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>

#include "apps/field_sampling.h"
#include "apps/input_error.h"
#include "apps/interrupt.h"
#include "apps/model_builder.h"
#include "apps/output_folder.h"
#include "apps/output_sinks.h"
#include "apps/progress_bar.h"
#include "apps/transient_setup.h"
#include "apps/verbs.h"

namespace vmbeam::app {

int verb_run(const Deck& deck, const VerbOptions& opt) {
  TransientSetup setup(deck);
  // From before the staging folder exists until after the commit, an interrupt is a request
  // that the loops below poll, so the folder is always removed.
  const InterruptGuard interrupts;
  OutputFolder folder(opt.output());
  const auto sinks = transient_sinks(deck, folder, setup.body());
  ProgressBar bar(deck.solver.t_end, !opt.json);
  ElongationTracker tracker(setup.static_elongation());

  const auto start = std::chrono::steady_clock::now();
  const auto output = [&](const dyn::TransientView& raw) {
    const dyn::TransientView v = framed_view(raw, deck.output.frame);
    for (const auto& sink : sinks) sink->observe(v);
    // The elongation is the same in either frame (a rigid translation cancels).
    tracker.add(v.t, (*v.u)[v.u->size() - 1] - (*v.u)[0]);
    bar.update(v.t);
  };
  dyn::TransientStats stats;
  try {
    stats = setup.run({output, [&] { return interrupts.requested(); }});
  } catch (const dyn::StopRequested&) {
    interrupts.throw_if_requested();  // the request was the interrupt's: report it as one
    throw;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  bar.finish();

  nlohmann::json j = setup.summary(stats);
  j["wall_time_s"] = wall;
  j["elongation"] = tracker.json();
  for (const auto& sink : sinks) sink->close();
  folder.write_json("summary.json", j);
  interrupts.throw_if_requested();
  folder.commit();
  if (opt.json) {
    fmt::print("{}\n", j.dump());
  } else {
    fmt::print("Transient {} to t = {:g}: {} steps ({} elements), {:.3g} s wall\n",
               deck.solver.method, deck.solver.t_end, stats.steps,
               setup.body().mesh().element_count(), wall);
    fmt::print("  elongation min {:.6g}, max {:.6g} (static {:.6g})\n",
               j["elongation"]["min"].get<double>(), j["elongation"]["max"].get<double>(),
               setup.static_elongation());
    print_periods(j["elongation"]);
    fmt::print("  wrote {}/{} and summary.json\n", folder.path(), file_list(sinks));
  }
  return 0;
}

}  // namespace vmbeam::app
