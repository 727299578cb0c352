// Times one coupled axial + lateral step with non-uniform grains (tapered, table, end-burner
// and the port grain of meshes/port_grain.toml, whose M(t) is refilled by quadrature split at
// its stations) beside the paper's uniform grain, at 100 and 1,000 elements, and counts heap allocations inside the
// timed steps (docs/benchmark.md, "Non-uniform grains"). A program, not a test.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "dynamics/axial_system.h"
#include "dynamics/integrators/make_integrator.h"
#include "dynamics/lateral_system.h"
#include "dynamics/rocket_loads.h"
#include "fem/body.h"
#include "fem/end_burner_grain.h"
#include "fem/port_grain.h"
#include "fem/structural_matrices.h"
#include "fem/table_grain.h"
#include "fem/tapered_grain.h"
#include "fluid/flow_model.h"
#include "fluid/port_burn.h"
#include "tests/support/counting_malloc.h"

namespace {

using namespace vmbeam;
using Clock = std::chrono::steady_clock;

constexpr double kLength = 100.0, kE = 30.0e6, kArea = 7.53, kI = 92.79;  // the paper's body
constexpr double kDt = 1.0e-6;
constexpr int kQuadraturePoints = 5;
constexpr long kBatches = 10;

// The paper's case (meshes/paper.toml): uniform grain, 2000 psi, A_F 36.4, A_T 18.2.
struct Uniform {
  static fluid::FlowModel flow() {
    fluid::FlowModel f;
    f.pressure = std::make_shared<fluid::ConstantPressure>(2000.0);
    f.nozzle = {36.4, 18.2};
    f.thrust_model = fluid::NozzleCoefficient{0.236};
    return f;
  }
  static fem::Body body(int n) {
    return fem::Body(fem::make_mesh({{kLength, n, 1.0}}), {{kE, kArea, kI, 0.0}},
                     {std::make_shared<fem::UniformGrain>(0.011, 0.004)}, {});
  }
};

// meshes/port_grain.toml: the burn integrated once, the transient given m_prop(x, t), the
// equilibrium pressure and the port's areas at the nozzle and the closure.
struct Port {
  std::shared_ptr<const fem::PortGrain> grain;
  std::shared_ptr<const fluid::PressureHistory> pressure;
  // As the deck builds it: about 32 station intervals on every m-th element node of n elements.
  explicit Port(int n) {
    const fluid::PortGrainGeometry g{-50.0, 50.0, 5.0, 2.5, 1.632e-4, 0.0267, 0.35, fluid::BurnEnds::none};
    const fluid::GasProperties gas;
    fluid::PortBurnOptions options;
    const fem::Mesh mesh = fem::make_mesh({{kLength, n, 1.0}});
    const std::size_t every = std::max(1, n / options.stations);
    for (std::size_t i = 0; i < mesh.x.size(); i += every) options.station_points.push_back(mesh.x[i]);
    if (options.station_points.back() != mesh.x.back()) options.station_points.push_back(mesh.x.back());
    const fluid::PortBurn burn(g, gas, 4.0, fluid::ideal_characteristic_velocity(gas), nullptr, options);
    const fluid::PortBurnHistory h = burn.integrate();
    fem::PortGrainHistory f;
    f.stations = h.stations;
    f.dt = h.dt;
    f.radius = h.radius;
    f.radius_rate = h.radius_rate;
    f.face_aft = h.face_aft;
    f.face_aft_rate = h.face_aft_rate;
    f.face_fwd = h.face_fwd;
    f.face_fwd_rate = h.face_fwd_rate;
    f.burned_out = h.burned_out;
    grain = std::make_shared<fem::PortGrain>(g.outer_radius, g.density, std::move(f));
    pressure = std::make_shared<fluid::TabulatedPressure>(h.times, h.chamber_pressure);
  }
  fluid::FlowModel flow() const {
    fluid::FlowModel f;
    f.pressure = pressure;
    f.nozzle = {std::numbers::pi * 2.5 * 2.5, 4.0};
    f.thrust_model = fluid::NozzleCoefficient{0.236};
    auto g = grain;
    f.flow_area_history = [g](double t) { const double r = g->port_radius(-50.0, t); return std::numbers::pi * r * r; };
    f.closure_flow_area_history = [g](double t) { const double r = g->port_radius(50.0, t); return std::numbers::pi * r * r; };
    return f;
  }
  fem::Body body(int n) const {
    return fem::Body(fem::make_mesh({{kLength, n, 1.0}}), {{kE, kArea, kI, 0.002}}, {grain}, {});
  }
};

struct Model {
  Model(fem::Body b, fluid::FlowModel flow)
      : body(std::move(b)), loads(body, std::move(flow)),
        line_mass(std::make_shared<fem::LineMassSampler>(body, kQuadraturePoints)),
        axial(body, fem::MassScheme::consistent, kQuadraturePoints, loads, false, line_mass),
        lateral(body, fem::MassScheme::consistent, kQuadraturePoints, loads, dyn::LateralForceModel{}, false,
                line_mass) {}
  fem::Body body;
  dyn::RocketLoads loads;
  std::shared_ptr<fem::LineMassSampler> line_mass;  // shared by both fields, as the deck's set-up does
  dyn::AxialSystem axial;
  dyn::LateralSystem lateral;
};

// CPU time of this thread: immune to the time slices other processes take on a shared machine.
double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

struct Result {
  double us_per_step = 0.0, us_axial = 0.0, us_lateral = 0.0;
  double cpu_us_per_step = 0.0;  // the least CPU time per step over the batches
  long steps = 0, allocations = 0;
};

// The least disturbed of kBatches batches, as vmbeam_bench; t0 is the start time (the port
// grain is timed mid-burn too, where the port has grown and its stations cut elements).
Result time_steps(Model& m, double t0, double seconds) {
  dyn::IntegratorParameters parameters;
  auto ia = dyn::make_integrator("newmark", m.axial, parameters);
  auto il = dyn::make_integrator("newmark", m.lateral, parameters);
  const Eigen::VectorXd ua0 = Eigen::VectorXd::Zero(m.axial.size());
  ia->initialize(t0, ua0, ua0);
  m.lateral.couple(m.axial, ia->u());
  Eigen::VectorXd y0 = Eigen::VectorXd::Zero(m.lateral.size());
  for (Eigen::Index i = 0; i < y0.size(); i += 2) y0[i] = 1e-3 * std::pow(double(i) / double(y0.size()) - 0.5, 2);
  il->initialize(t0, y0, Eigen::VectorXd::Zero(m.lateral.size()));
  double t = t0;
  auto step = [&](double& sa, double& sl) {
    double ta = t, tl = t;
    const auto c0 = Clock::now();
    ia->step(ta, kDt);
    const auto c1 = Clock::now();
    il->step(tl, kDt);
    const auto c2 = Clock::now();
    t = ta;
    sa = std::chrono::duration<double>(c1 - c0).count();
    sl = std::chrono::duration<double>(c2 - c1).count();
  };
  double sa = 0.0, sl = 0.0;
  const auto cal = Clock::now();
  long calibration = 0;
  while (calibration < 5 || std::chrono::duration<double>(Clock::now() - cal).count() < 0.2) {
    step(sa, sl);
    ++calibration;
  }
  const double per = std::chrono::duration<double>(Clock::now() - cal).count() / calibration;
  const long steps = std::max(50L, std::lround(seconds / per));
  Result r;
  r.us_per_step = std::numeric_limits<double>::infinity();
  r.cpu_us_per_step = std::numeric_limits<double>::infinity();
  vmbeam::test::quiet_counting = true;
  vmbeam::test::allocations = 0;
  vmbeam::test::counting = true;
  for (long b = 0; b < kBatches; ++b) {
    const long batch = steps / kBatches;
    double total = 0.0, ta = 0.0, tl = 0.0;
    const double cpu0 = cpu_seconds();
    for (long k = 0; k < batch; ++k) {
      step(sa, sl);
      ta += sa;
      tl += sl;
      total += sa + sl;
    }
    r.cpu_us_per_step = std::min(r.cpu_us_per_step, 1e6 * (cpu_seconds() - cpu0) / batch);
    if (1e6 * total / batch < r.us_per_step) {
      r.us_per_step = 1e6 * total / batch;
      r.us_axial = 1e6 * ta / batch;
      r.us_lateral = 1e6 * tl / batch;
    }
    r.steps += batch;
  }
  vmbeam::test::counting = false;
  vmbeam::test::quiet_counting = false;
  r.allocations = vmbeam::test::allocations.load();
  return r;
}

// The mass refill alone, as a step does it: the line mass sampled once (the shared
// sampler), then M(t) of both fields from it; the least CPU time per refill over kBatches.
double time_refill(const fem::Body& body, double t0, double seconds) {
  fem::LineMassSampler sampler(body, kQuadraturePoints);
  fem::StructuralMatrices axial(body, fem::Field::axial, fem::MassScheme::consistent, kQuadraturePoints);
  fem::StructuralMatrices lateral(body, fem::Field::lateral, fem::MassScheme::consistent, kQuadraturePoints);
  fem::SparseMatrix Ma = axial.assembler().zero_matrix(), Ml = lateral.assembler().zero_matrix();
  double t = t0;
  auto refill = [&] {
    t += kDt;
    if (axial.mass_is_separable()) {  // no Gauss-point values (dyn::FieldSystem::update_mass)
      axial.fill_mass(t, Ma);
      lateral.fill_mass(t, Ml);
    } else {
      const std::span<const double> m = sampler.at(t);
      axial.fill_mass(t, m, Ma);
      lateral.fill_mass(t, m, Ml);
    }
  };
  const double c0 = cpu_seconds();
  long calibration = 0;
  while (calibration < 5 || cpu_seconds() - c0 < 0.05) {
    refill();
    ++calibration;
  }
  const long batch = std::max(20L, std::lround(seconds / kBatches / ((cpu_seconds() - c0) / calibration)));
  double best = std::numeric_limits<double>::infinity();
  for (long b = 0; b < kBatches; ++b) {
    const double c = cpu_seconds();
    for (long k = 0; k < batch; ++k) refill();
    best = std::min(best, 1e6 * (cpu_seconds() - c) / batch);
  }
  return best;
}

// The grains timed beside the uniform one on the paper's flow: the tapered grain of
// meshes/tapered.toml (two burnout times: quadrature, one breakpoint), the same taper burning
// out at once (separable: the precomputed refill), a table grain and an end-burner
// (quadrature, its front crossing elements as the steps run); the uniform grain first when
// asked for.
struct Kind {
  const char* name;
  const char* key;
  std::shared_ptr<const fem::Grain> grain;
};

std::vector<Kind> grain_kinds(bool with_uniform) {
  std::vector<Kind> kinds;
  if (with_uniform) kinds.push_back({"uniform (paper)", "uniform", std::make_shared<fem::UniformGrain>(0.011, 0.004)});
  kinds.push_back({"tapered (reference)", "tapered", std::make_shared<fem::TaperedGrain>(-50.0, 50.0, 0.014, 0.006, 2.5, 3.0)});
  kinds.push_back({"tapered, one burnout", "tapered-one",
                   std::make_shared<fem::TaperedGrain>(-50.0, 50.0, 0.014, 0.006, 2.75, 2.75)});
  kinds.push_back({"table", "table",
                   std::make_shared<fem::TableGrain>(std::vector<double>{-50.0, -12.5, 20.0, 50.0},
                                                     std::vector<double>{0.0, 1.0, 3.0},
                                                     std::vector<std::vector<double>>{{0.014, 0.012, 0.008, 0.006},
                                                                                      {0.008, 0.007, 0.005, 0.004},
                                                                                      {0.0, 0.0, 0.0, 0.0}},
                                                     -50.0, 50.0)});
  kinds.push_back({"end-burner", "end-burner", std::make_shared<fem::EndBurnerGrain>(-50.0, 50.0, 0.011, fem::BurnFace::aft, 50.0)});
  return kinds;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"vmbeam_bench_grains: one coupled step with the port grain beside the uniform grain"};
  std::vector<int> sizes{100, 1000};
  double seconds = 1.0;
  app.add_option("--sizes", sizes, "element counts");
  app.add_option("--seconds", seconds, "timed wall time per case");
  std::vector<std::string> only;
  app.add_option("--grains", only,
                 "time only these cases (uniform, tapered, tapered-one, table, end-burner, port); the "
                 "uniform grain is always timed, for the ratio")
      ->delimiter(',');
  // Shell-friendly case names, checked before anything runs.
  const std::vector<std::string> known{"uniform", "tapered", "tapered-one", "table", "end-burner", "port"};
  app.callback([&] {
    for (const std::string& g : only)
      if (std::find(known.begin(), known.end(), g) == known.end())
        throw CLI::ValidationError("--grains", "unknown case '" + g + "'");
  });
  bool refill_only = false;
  app.add_flag("--refill", refill_only, "time only the mass refill of a step (sampler and both fields' M(t))");
  auto selected = [&](const char* key) { return only.empty() || std::find(only.begin(), only.end(), key) != only.end(); };
  CLI11_PARSE(app, argc, argv);
  if (refill_only) {
    std::printf("%9s  %-22s %10s\n", "elements", "grain", "refill us");
    for (int n : sizes) {
      const std::vector<Kind> kinds = grain_kinds(true);
      for (std::size_t i = 0; i < kinds.size(); ++i) {
        if (i > 0 && !selected(kinds[i].key)) continue;
        const fem::Body b(fem::make_mesh({{kLength, n, 1.0}}), {{kE, kArea, kI, 0.001}}, {kinds[i].grain}, {});
        std::printf("%9d  %-22s %10.3f\n", n, kinds[i].name, time_refill(b, 0.0, seconds));
      }
      if (!selected("port")) continue;
      const Port port(n);
      for (double t0 : {0.0, 0.5 * port.grain->web_burnout_time()}) {
        const fem::Body b = port.body(n);
        std::printf("%9d  %-22s %10.3f\n", n, t0 == 0.0 ? "port, t = 0" : "port, mid-burn", time_refill(b, t0, seconds));
      }
    }
    return 0;
  }
  std::printf("%9s  %-22s %10s %10s %10s %8s %10s %9s %7s\n", "elements", "grain", "us/step", "axial us",
              "lateral us", "ratio", "cpu us", "cpu ratio", "allocs");
  for (int n : sizes) {
    Model uniform(Uniform::body(n), Uniform::flow());
    const Result u = time_steps(uniform, 0.0, seconds);
    std::printf("%9d  %-22s %10.2f %10.2f %10.2f %8s %10.2f %9s %7ld\n", n, "uniform (paper)", u.us_per_step,
                u.us_axial, u.us_lateral, "1", u.cpu_us_per_step, "1", u.allocations);
    const std::vector<Kind> kinds = grain_kinds(false);  // on the paper's flow
    for (const Kind& kind : kinds) {
      if (!selected(kind.key)) continue;
      Model m(fem::Body(fem::make_mesh({{kLength, n, 1.0}}), {{kE, kArea, kI, 0.001}}, {kind.grain}, {}),
              Uniform::flow());
      const Result p = time_steps(m, 0.0, seconds);
      std::printf("%9d  %-22s %10.2f %10.2f %10.2f %8.3f %10.2f %9.3f %7ld\n", n, kind.name, p.us_per_step,
                  p.us_axial, p.us_lateral, p.us_per_step / u.us_per_step, p.cpu_us_per_step,
                  p.cpu_us_per_step / u.cpu_us_per_step, p.allocations);
    }
    if (!selected("port")) continue;
    const Port port(n);  // integrates the burn once (about half a second)
    for (double t0 : {0.0, 0.5 * port.grain->web_burnout_time()}) {
      Model m(port.body(n), port.flow());
      const Result p = time_steps(m, t0, seconds);
      const std::string label = t0 == 0.0 ? "port, t = 0" : "port, mid-burn";
      std::printf("%9d  %-22s %10.2f %10.2f %10.2f %8.3f %10.2f %9.3f %7ld\n", n, label.c_str(), p.us_per_step,
                  p.us_axial, p.us_lateral, p.us_per_step / u.us_per_step, p.cpu_us_per_step,
                  p.cpu_us_per_step / u.cpu_us_per_step, p.allocations);
    }
  }
  return 0;
}
