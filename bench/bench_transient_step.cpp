// Times one coupled axial + lateral step of the paper's burning rocket at 10 to 100,000 elements
// and counts the heap allocations inside the timed steps (docs/benchmark.md). A program, not a test.
//
// The allocation counter replaces malloc and friends with counting wrappers around glibc's
// (glibc manual, "Replacing malloc"), so calls from Eigen, CHOLMOD and libstdc++'s operator new
// are all seen. A counted allocation also calls vmbeam_counted_allocation(), a function
// that exists only so a debugger can stop there:
//   gdb -ex 'break vmbeam_counted_allocation' -ex run -ex bt --args vmbeam_bench --sizes 100
#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <numeric>
#include <string>
#include <vector>

#include "dynamics/axial_system.h"
#include "dynamics/integrators/make_integrator.h"
#include "dynamics/lateral_system.h"
#include "dynamics/rocket_loads.h"
#include "fem/body.h"
#include "fluid/flow_model.h"
#include "tests/support/counting_malloc.h"


namespace {

using namespace vmbeam;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// CPU time of the process (all threads), immune to the time slices other processes take.
double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

constexpr long kBatches = 10;  // timed batches per size

// The paper's uniform rocket (Meirovitch & Wesley Sec. 5.3; meshes/paper.toml), lb-in-s units.
constexpr double kLength = 100.0;        // in
constexpr double kE = 30.0e6;            // psi
constexpr double kArea = 7.53;           // in^2
constexpr double kI = 92.79;             // in^4
constexpr double kM0 = 0.011;            // lb s^2/in^2, all propellant (case_mass 0, 5.15)
constexpr double kBurnRate = 0.004;      // lb s/in^2 per s
constexpr double kDt = 1.0e-6;           // s, the paper deck's step
constexpr double kShapeAmplitude = 1e-3; // in, of the initial lateral parabola
constexpr int kQuadraturePoints = 5;     // the deck default

fluid::FlowModel paper_flow() {
  fluid::FlowModel flow;
  flow.pressure = std::make_shared<fluid::ConstantPressure>(2000.0);  // psi
  flow.nozzle = {36.4, 18.2};                                        // A_F, A_T in^2
  flow.thrust_model = fluid::NozzleCoefficient{0.236};               // k_N (6.8)
  flow.validate();
  return flow;
}

fem::Body paper_body(int elements) {
  fem::Section s;
  s.E = kE;
  s.area = kArea;
  s.I = kI;
  s.case_mass = 0.0;
  return fem::Body(fem::make_mesh({{kLength, elements, 1.0}}), {s},
                   {std::make_shared<fem::UniformGrain>(kM0, kBurnRate)}, {});
}

// Everything of one run in dependency order (the systems refer to the body and the loads).
struct Model {
  explicit Model(int elements)
      : body(paper_body(elements)),
        loads(body, paper_flow()),
        axial(body, fem::MassScheme::consistent, kQuadraturePoints, loads, false),
        lateral(body, fem::MassScheme::consistent, kQuadraturePoints, loads,
                dyn::LateralForceModel{}, false) {}
  Model(const Model&) = delete;
  Model& operator=(const Model&) = delete;

  fem::Body body;
  dyn::RocketLoads loads;
  dyn::AxialSystem axial;
  dyn::LateralSystem lateral;
};

// y = a ((2x/L)^2 - 1/3), theta = y_x: a parabola with zero mean, so the bending starts at once.
Eigen::VectorXd initial_lateral_shape(const fem::Mesh& mesh) {
  Eigen::VectorXd y(2 * mesh.node_count());
  for (int i = 0; i < mesh.node_count(); ++i) {
    const double s = 2.0 * mesh.x[i] / kLength;
    y[2 * i] = kShapeAmplitude * (s * s - 1.0 / 3.0);
    y[2 * i + 1] = kShapeAmplitude * 4.0 * s / kLength;
  }
  return y;
}

// The counter sees Eigen's and libstdc++'s allocations (else a zero would prove nothing).
bool counter_sees_allocations() {
  vmbeam::test::quiet_counting = true;
  vmbeam::test::allocations = 0;
  vmbeam::test::counting = true;
  const Eigen::VectorXd v = Eigen::VectorXd::LinSpaced(1000, 0.0, 1.0);
  const auto w = std::make_unique<std::vector<double>>(v.data(), v.data() + v.size());
  volatile double sink = v.sum() + w->back();
  vmbeam::test::counting = false;
  vmbeam::test::quiet_counting = false;
  static_cast<void>(sink);
  return vmbeam::test::allocations.load() >= 2;
}

struct Options {
  std::vector<int> sizes{10, 100, 1000, 10000, 100000};
  long steps = 0;           // 0: chosen from the warm-up to fill `seconds`
  double seconds = 1.0;     // timed wall time per size
  double calibration_seconds = 0.2;
  long min_steps = 20;
  bool json = false;
  dyn::RefactorPolicy refactor = dyn::RefactorPolicy::automatic;
  dyn::SolverBackend backend = dyn::SolverBackend::automatic;
};

const char* policy_name(dyn::RefactorPolicy p) {
  switch (p) {
    case dyn::RefactorPolicy::automatic: return "automatic";
    case dyn::RefactorPolicy::every_change: return "every-change";
    case dyn::RefactorPolicy::when_drifted: return "when-drifted";
  }
  return "?";
}

struct Result {
  int elements = 0;
  long dofs_axial = 0, dofs_lateral = 0;
  long warmup_steps = 0, steps = 0;
  double setup_seconds = 0.0;
  double seconds = 0.0, axial_seconds = 0.0, lateral_seconds = 0.0;
  double t_end = 0.0;
  long allocations = 0, steps_allocating = 0;
  dyn::SolverStats axial_solver, lateral_solver;  // over the timed steps
  bool finite = true;
  dyn::RefactorPolicy refactor = dyn::RefactorPolicy::automatic;  // as requested
  dyn::SolverBackend backend = dyn::SolverBackend::automatic;      // as requested

  double best_batch_seconds_per_step = 0.0;
  double cpu_seconds = 0.0;  // process CPU time of the timed steps

  /// The figure: wall time per step of the least disturbed batch.
  double us_per_step() const { return 1e6 * best_batch_seconds_per_step; }
  double us_per_step_mean() const { return 1e6 * seconds / steps; }
  double us_per_step_cpu() const { return 1e6 * cpu_seconds / steps; }
  double element_steps_per_second() const { return elements / best_batch_seconds_per_step; }
  double factorizations_per_step() const {
    return double(axial_solver.factorizations + lateral_solver.factorizations) / steps;
  }
  double pcg_iterations_per_step() const {
    return double(axial_solver.pcg_iterations + lateral_solver.pcg_iterations) / steps;
  }
  double allocations_per_step() const { return double(allocations) / steps; }
};

dyn::SolverStats difference(const dyn::SolverStats& after, const dyn::SolverStats& before) {
  dyn::SolverStats d;
  d.solves = after.solves - before.solves;
  d.factorizations = after.factorizations - before.factorizations;
  d.direct_solves = after.direct_solves - before.direct_solves;
  d.pcg_solves = after.pcg_solves - before.pcg_solves;
  d.pcg_iterations = after.pcg_iterations - before.pcg_iterations;
  d.backend = after.backend;
  return d;
}

Result run_size(int elements, const Options& opt) {
  Result r;
  r.elements = elements;
  r.refactor = opt.refactor;
  r.backend = opt.backend;
  const auto t_setup = Clock::now();
  Model model(elements);
  // Staggered as run_transient(): the axial step first, then the lateral one, which sees
  // P = EA u_x of the new axial state through couple() (5.10-5.11).
  dyn::IntegratorParameters parameters;  // beta 1/4, gamma 1/2: average acceleration
  parameters.options.solver.refactor = opt.refactor;
  parameters.options.solver.backend = opt.backend;
  auto ia = dyn::make_integrator("newmark", model.axial, parameters);
  auto il = dyn::make_integrator("newmark", model.lateral, parameters);
  const Eigen::VectorXd ua0 = Eigen::VectorXd::Zero(model.axial.size());
  ia->initialize(0.0, ua0, ua0);
  model.lateral.couple(model.axial, ia->u());
  il->initialize(0.0, initial_lateral_shape(model.body.mesh()),
                 Eigen::VectorXd::Zero(model.lateral.size()));
  r.setup_seconds = seconds_since(t_setup);
  r.dofs_axial = model.axial.size();
  r.dofs_lateral = model.lateral.size();

  double t = 0.0;
  auto step = [&] {
    double ta = t, tl = t;
    ia->step(ta, kDt);
    il->step(tl, kDt);
    t = ta;
  };

  // Warm-up: caches and the first refactorizations after the initial M solve; then a short
  // calibration run whose cost per step sets the timed step count.
  for (; r.warmup_steps < 3; ++r.warmup_steps) step();
  const auto t_cal = Clock::now();
  long calibration = 0;
  while (calibration < 3 || (seconds_since(t_cal) < opt.calibration_seconds && calibration < 5000)) {
    step();
    ++calibration;
  }
  const double cal_per_step = seconds_since(t_cal) / calibration;
  r.warmup_steps += calibration;
  long steps = opt.steps;
  if (steps <= 0) steps = std::max(opt.min_steps, std::lround(opt.seconds / cal_per_step));
  const long batches = std::min(kBatches, steps);

  // Timed in batches: on a shared machine the least disturbed batch is the figure (as
  // Python's timeit takes the minimum), the mean and the CPU time show the disturbance.
  const dyn::SolverStats a0 = ia->solver_stats(), l0 = il->solver_stats();
  const double cpu0 = cpu_seconds();
  r.best_batch_seconds_per_step = std::numeric_limits<double>::infinity();
  vmbeam::test::allocations = 0;
  vmbeam::test::counting = true;
  for (long b = 0; b < batches; ++b) {
    const long batch = steps / batches + (b < steps % batches ? 1 : 0);
    double batch_seconds = 0.0;
    for (long k = 0; k < batch; ++k) {
      const long before = vmbeam::test::allocations.load(std::memory_order_relaxed);
      double ta = t, tl = t;
      const auto c0 = Clock::now();
      ia->step(ta, kDt);
      const auto c1 = Clock::now();
      il->step(tl, kDt);
      const auto c2 = Clock::now();
      t = ta;
      const double sa = std::chrono::duration<double>(c1 - c0).count();
      const double sl = std::chrono::duration<double>(c2 - c1).count();
      r.axial_seconds += sa;
      r.lateral_seconds += sl;
      batch_seconds += sa + sl;
      if (vmbeam::test::allocations.load(std::memory_order_relaxed) != before) ++r.steps_allocating;
    }
    r.best_batch_seconds_per_step = std::min(r.best_batch_seconds_per_step, batch_seconds / batch);
  }
  vmbeam::test::counting = false;
  r.cpu_seconds = cpu_seconds() - cpu0;
  r.allocations = vmbeam::test::allocations.load();
  r.steps = steps;
  r.seconds = r.axial_seconds + r.lateral_seconds;
  r.t_end = t;
  r.axial_solver = difference(ia->solver_stats(), a0);
  r.lateral_solver = difference(il->solver_stats(), l0);
  r.finite = ia->u().allFinite() && il->u().allFinite();
  return r;
}

nlohmann::json to_json(const Result& r) {
  auto solver = [&](const dyn::SolverStats& s) {
    return nlohmann::json{{"backend", std::string(dyn::backend_name(s.backend))},
                          {"solves", s.solves},
                          {"factorizations", s.factorizations},
                          {"direct_solves", s.direct_solves},
                          {"pcg_solves", s.pcg_solves},
                          {"pcg_iterations", s.pcg_iterations}};
  };
  return nlohmann::json{{"elements", r.elements},
                        {"dofs", r.dofs_axial + r.dofs_lateral},
                        {"dofs_axial", r.dofs_axial},
                        {"dofs_lateral", r.dofs_lateral},
                        {"method", "newmark"},
                        {"refactor", policy_name(r.refactor)},
                        {"backend_requested", std::string(dyn::backend_name(r.backend))},
                        {"dt", kDt},
                        {"setup_seconds", r.setup_seconds},
                        {"warmup_steps", r.warmup_steps},
                        {"steps", r.steps},
                        {"t_end", r.t_end},
                        {"seconds", r.seconds},
                        {"us_per_step", r.us_per_step()},
                        {"us_per_step_mean", r.us_per_step_mean()},
                        {"us_per_step_cpu", r.us_per_step_cpu()},
                        {"us_axial", 1e6 * r.axial_seconds / r.steps},
                        {"us_lateral", 1e6 * r.lateral_seconds / r.steps},
                        {"element_steps_per_second", r.element_steps_per_second()},
                        {"factorizations_per_step", r.factorizations_per_step()},
                        {"pcg_iterations_per_step", r.pcg_iterations_per_step()},
                        {"allocations_per_step", r.allocations_per_step()},
                        {"steps_allocating", r.steps_allocating},
                        {"axial_solver", solver(r.axial_solver)},
                        {"lateral_solver", solver(r.lateral_solver)},
                        {"finite", r.finite}};
}

void print_header(const Options& opt) {
  std::printf("Coupled axial + lateral Newmark (beta 1/4, gamma 1/2) step of the paper's uniform "
              "rocket, dt = %g s, consistent mass, refactor policy %s, solver backend %s\n", kDt,
              policy_name(opt.refactor), std::string(dyn::backend_name(opt.backend)).c_str());
  std::printf("us/step: wall time of the fastest of %ld batches; mean and cpu: over all timed "
              "steps; axial and lateral: mean wall time of each field's step\n", kBatches);
  std::printf("%9s %8s %8s %10s %10s %10s %10s %10s %13s %9s %8s %10s", "elements", "dofs",
              "steps", "us/step", "mean us", "cpu us", "axial us", "lateral us", "elem-steps/s",
              "fact/step", "PCG/step", "alloc/step");
  std::printf("  backends (axial / lateral)");
  std::printf("\n");
}

void print_row(const Result& r) {
  std::printf("%9d %8ld %8ld %10.2f %10.2f %10.2f %10.2f %10.2f %13.4g %9.3f %8.3f %10.3g  %s / %s%s\n",
              r.elements, r.dofs_axial + r.dofs_lateral, r.steps, r.us_per_step(),
              r.us_per_step_mean(), r.us_per_step_cpu(), 1e6 * r.axial_seconds / r.steps,
              1e6 * r.lateral_seconds / r.steps, r.element_steps_per_second(),
              r.factorizations_per_step(), r.pcg_iterations_per_step(), r.allocations_per_step(),
              std::string(dyn::backend_name(r.axial_solver.backend)).c_str(),
              std::string(dyn::backend_name(r.lateral_solver.backend)).c_str(),
              r.finite ? "" : "  (not finite!)");
  std::fflush(stdout);
}

// Least-squares slope of log(time per step) against log(elements): 1 is linear cost.
double log_log_slope(const std::vector<Result>& rs) {
  std::vector<double> x, y;
  for (const Result& r : rs) {
    x.push_back(std::log(double(r.elements)));
    y.push_back(std::log(r.us_per_step()));
  }
  const double n = double(x.size());
  const double mx = std::accumulate(x.begin(), x.end(), 0.0) / n;
  const double my = std::accumulate(y.begin(), y.end(), 0.0) / n;
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
  }
  return sxy / sxx;
}

void print_footer(const std::vector<Result>& rs) {
  long allocating = 0;
  for (const Result& r : rs) allocating += r.steps_allocating;
  std::printf("steps that allocated: %ld\n", allocating);
  if (rs.size() < 2) return;
  std::printf("slope of log(us/step) vs log(elements): %.3f overall", log_log_slope(rs));
  for (std::size_t i = 1; i < rs.size(); ++i) {
    const std::vector<Result> pair{rs[i - 1], rs[i]};
    std::printf("%s %d-%d: %.3f", i == 1 ? "; by pair" : ",", rs[i - 1].elements, rs[i].elements,
                log_log_slope(pair));
  }
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  CLI::App app{"Times the coupled axial + lateral Newmark step of the paper's burning rocket"};
  app.add_option("--sizes", opt.sizes, "element counts, comma-separated")->delimiter(',')
      ->check(CLI::PositiveNumber);
  app.add_option("--steps", opt.steps, "timed steps per size (default: from the warm-up, to fill --seconds)")
      ->check(CLI::PositiveNumber);
  app.add_option("--seconds", opt.seconds, "timed wall time per size when --steps is not given")
      ->check(CLI::PositiveNumber);
  app.add_option("--calibration-seconds", opt.calibration_seconds,
                 "wall time of the untimed run that estimates the cost per step")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--min-steps", opt.min_steps, "fewest timed steps per size")->check(CLI::PositiveNumber);
  const std::map<std::string, dyn::RefactorPolicy> policies{
      {"automatic", dyn::RefactorPolicy::automatic},
      {"every-change", dyn::RefactorPolicy::every_change},
      {"when-drifted", dyn::RefactorPolicy::when_drifted}};
  std::string policy = "automatic";
  app.add_option("--refactor", policy, "effective solver's refactor policy: automatic | every-change | when-drifted")
      ->check(CLI::IsMember({"automatic", "every-change", "when-drifted"}));
  const std::map<std::string, dyn::SolverBackend> backends{
      {"automatic", dyn::SolverBackend::automatic}, {"cholmod", dyn::SolverBackend::cholmod},
      {"banded-lu", dyn::SolverBackend::banded_lu}, {"klu", dyn::SolverBackend::klu}};
  std::string backend = "automatic";
  app.add_option("--backend", backend,
                 "effective solver's backend: automatic (LAPACK band routines for these banded "
                 "matrices) | cholmod | banded-lu | klu (the last two for comparison)")
      ->check(CLI::IsMember({"automatic", "cholmod", "banded-lu", "klu"}));
  app.add_flag("--json", opt.json, "one JSON line per size instead of the table");
  CLI11_PARSE(app, argc, argv);
  opt.refactor = policies.at(policy);
  opt.backend = backends.at(backend);

  if (!counter_sees_allocations()) {
    std::fprintf(stderr, "vmbeam_bench: the allocation counter does not see malloc\n");
    return 1;
  }
  try {
    std::vector<Result> results;
    if (!opt.json) print_header(opt);
    for (int n : opt.sizes) {
      results.push_back(run_size(n, opt));
      if (opt.json) {
        std::cout << to_json(results.back()).dump() << std::endl;
      } else {
        print_row(results.back());
      }
    }
    if (!opt.json) print_footer(results);
    for (const Result& r : results)
      if (!r.finite) return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vmbeam_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
