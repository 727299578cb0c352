// Times the lateral step of the paper's rocket with and without the gas's Coriolis term and
// follower end loads (docs/flow_terms.md Sec. 7). A program, not a test.
//
// The lateral field alone is stepped (its axial partner is initialized once and held, so the
// dynamic P stays that of t = 0): what is compared is the lateral update (M(t), K_G, and the
// Coriolis or follower refill) and its solve (banded Cholesky, or banded LU when the system
// declares itself non-symmetric). CPU time per step, best of several batches.
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <cstdlib>
#include <limits>
#include <memory>
#include <string>

#include "dynamics/axial_system.h"
#include "dynamics/integrators/make_integrator.h"
#include "dynamics/lateral_system.h"
#include "dynamics/rocket_loads.h"
#include "fem/body.h"
#include "fluid/flow_model.h"
#include "fluid/pressure_history.h"

namespace {

using namespace vmbeam;

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

struct Variant {
  const char* name;
  bool coriolis, follower;
};

double time_per_step(int elements, const Variant& v, long steps, int batches, std::string& backend) {
  const fem::Body body(fem::make_mesh({{100.0, elements, 1.0}}), {{30.0e6, 7.53, 92.79, 0.0}},
                       {std::make_shared<fem::UniformGrain>(0.011, 0.004)}, {});
  fluid::FlowModel flow;
  flow.pressure = std::make_shared<fluid::ConstantPressure>(2000.0);
  flow.nozzle = {36.4, 18.2};
  flow.distributed.coriolis = v.coriolis;
  const dyn::RocketLoads loads(body, flow);
  dyn::AxialSystem axial(body, fem::MassScheme::consistent, 5, loads, false);
  dyn::LateralSystem lateral(body, fem::MassScheme::consistent, 5, loads, {true, false, v.follower}, false);
  auto ia = dyn::make_integrator("newmark", axial);
  auto il = dyn::make_integrator("newmark", lateral);
  const Eigen::VectorXd za = Eigen::VectorXd::Zero(axial.size());
  ia->initialize(0.0, za, za);
  lateral.couple(axial, ia->u());
  Eigen::VectorXd y0 = Eigen::VectorXd::Zero(lateral.size());
  for (Eigen::Index i = 0; i < y0.size(); i += 2) y0[i] = 1e-3 * std::sin(0.1 * double(i));
  il->initialize(0.0, y0, Eigen::VectorXd::Zero(lateral.size()));
  double t = 0.0, best = std::numeric_limits<double>::infinity();
  for (int b = 0; b < batches; ++b) {
    const double c0 = cpu_seconds();
    for (long k = 0; k < steps; ++k) il->step(t, 1e-6);
    best = std::min(best, (cpu_seconds() - c0) / double(steps));
  }
  const auto s = il->solver_stats().backend;
  backend = s == dyn::SolverBackend::banded_lu ? "banded-lu"
            : s == dyn::SolverBackend::banded_cholesky ? "banded-cholesky"
                                                        : "other";
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  const int elements = argc > 1 ? std::atoi(argv[1]) : 100;
  const long steps = argc > 2 ? std::atol(argv[2]) : 2000;
  if (argc > 3 || elements < 2 || steps < 1) {
    std::fprintf(stderr, "usage: %s [ELEMENTS >= 2 (default 100)] [STEPS >= 1 per batch (default 2000)]\n", argv[0]);
    return 2;
  }
  const Variant variants[] = {{"symmetric (terms off)", false, false},
                              {"Coriolis 2 m_F v y_xt", true, false},
                              {"follower end loads", false, true},
                              {"Coriolis + follower", true, true}};
  std::printf("lateral step, %d elements, %ld steps per batch, best of 7 batches (CPU time)\n", elements, steps);
  for (const Variant& v : variants) {
    std::string backend;
    const double s = time_per_step(elements, v, steps, 7, backend);
    std::printf("  %-24s %-16s %8.2f us/step\n", v.name, backend.c_str(), 1e6 * s);
  }
  return 0;
}
