// The banded floor: what refilling, factoring and solving the rocket's two effective matrices
// costs per step when LAPACK is called directly (dpttrf/dpttrs for the tridiagonal axial
// matrix, dpbtrf/dpbtrs for the lateral band), against which vmbeam_bench's coupled step is
// read (docs/benchmark.md, "The linear solver and the banded floor"). A program, not a test.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <memory>
#include <vector>

#include "dynamics/axial_system.h"
#include "dynamics/lateral_system.h"
#include "dynamics/rocket_loads.h"
#include "fem/body.h"
#include "fluid/flow_model.h"
#include "numerics/banded_factor.h"

extern "C" {
void dpttrf_(const int* n, double* d, double* e, int* info);
void dpttrs_(const int* n, const int* nrhs, const double* d, const double* e, double* b,
             const int* ldb, int* info);
void dpbtrf_(const char* uplo, const int* n, const int* kd, double* ab, const int* ldab, int* info,
             std::size_t uplo_len);
void dpbtrs_(const char* uplo, const int* n, const int* kd, const int* nrhs, const double* ab,
             const int* ldab, double* b, const int* ldb, int* info, std::size_t uplo_len);
}

namespace {

using namespace vmbeam;
using Clock = std::chrono::steady_clock;

// The body, loads and step of bench_transient_step.cpp (the paper's uniform rocket, Sec. 5.3).
constexpr double kDt = 1.0e-6;

fem::Body paper_body(int elements) {
  fem::Section s;
  s.E = 30.0e6;
  s.area = 7.53;
  s.I = 92.79;
  s.case_mass = 0.0;
  return fem::Body(fem::make_mesh({{100.0, elements, 1.0}}), {s},
                   {std::make_shared<fem::UniformGrain>(0.011, 0.004)}, {});
}

fluid::FlowModel paper_flow() {
  fluid::FlowModel flow;
  flow.pressure = std::make_shared<fluid::ConstantPressure>(2000.0);
  flow.nozzle = {36.4, 18.2};
  flow.thrust_model = fluid::NozzleCoefficient{0.236};
  flow.validate();
  return flow;
}

// The lower band (LAPACK's "L" band storage, ldab = kd + 1) of a symmetric sparse matrix.
std::vector<double> lower_band(const dyn::SparseMatrix& A, int kd) {
  const int n = static_cast<int>(A.rows());
  std::vector<double> band(static_cast<std::size_t>(kd + 1) * n, 0.0);
  for (int j = 0; j < n; ++j) {
    for (dyn::SparseMatrix::InnerIterator it(A, j); it; ++it) {
      const int i = static_cast<int>(it.row());
      if (i >= j && i - j <= kd) band[static_cast<std::size_t>(j) * (kd + 1) + (i - j)] = it.value();
    }
  }
  return band;
}

struct Row {
  int elements = 0;
  long steps = 0;
  double us_axial = 0.0, us_lateral = 0.0;
  double us() const { return us_axial + us_lateral; }
  double us_kernel = 0.0;  // the same work through numerics::BandedFactor's own kernels
};

// Each step refills S = s M + c K with a mass scale s that changes every step (the burn),
// factors it and solves one right-hand side, for both fields; the fastest of 10 batches.
Row run(int elements, double seconds) {
  fem::Body body = paper_body(elements);
  dyn::RocketLoads loads(body, paper_flow());
  dyn::AxialSystem axial(body, fem::MassScheme::consistent, 5, loads, false);
  dyn::LateralSystem lateral(body, fem::MassScheme::consistent, 5, loads, dyn::LateralForceModel{}, false);
  axial.update(0.0);
  const Eigen::VectorXd u0 = Eigen::VectorXd::Zero(axial.size());
  lateral.couple(axial, u0);
  lateral.update(0.0);
  const double c_k = 0.25 * kDt * kDt;  // average-acceleration Newmark's beta dt^2

  const int na = static_cast<int>(axial.size());
  const std::vector<double> Ma = lower_band(axial.mass(), 1), Ka = lower_band(axial.stiffness(), 1);
  std::vector<double> d(na), e(std::max(na - 1, 1)), ba(na, 1.0), xa(na);
  const int nl = static_cast<int>(lateral.size());
  const int kd = 3, ldab = kd + 1;
  const std::vector<double> Ml = lower_band(lateral.mass(), kd), Kl = lower_band(lateral.stiffness(), kd);
  std::vector<double> ab(Ml.size()), bl(nl, 1.0), xl(nl);

  double s = 1.0;
  int info = 0;
  const int one = 1;
  auto axial_step = [&] {
    for (int j = 0; j < na; ++j) d[j] = s * Ma[2 * j] + c_k * Ka[2 * j];
    for (int j = 0; j + 1 < na; ++j) e[j] = s * Ma[2 * j + 1] + c_k * Ka[2 * j + 1];
    dpttrf_(&na, d.data(), e.data(), &info);
    std::copy(ba.begin(), ba.end(), xa.begin());
    dpttrs_(&na, &one, d.data(), e.data(), xa.data(), &na, &info);
  };
  auto lateral_step = [&] {
    const std::size_t m = ab.size();
    for (std::size_t k = 0; k < m; ++k) ab[k] = s * Ml[k] + c_k * Kl[k];
    dpbtrf_("L", &nl, &kd, ab.data(), &ldab, &info, 1);
    std::copy(bl.begin(), bl.end(), xl.begin());
    dpbtrs_("L", &nl, &kd, &one, ab.data(), &ldab, xl.data(), &nl, &info, 1);
  };

  // Calibration (and warm-up) sets the step count for about `seconds` of timing.
  const auto t0 = Clock::now();
  long calibration = 0;
  while (calibration < 20 || std::chrono::duration<double>(Clock::now() - t0).count() < 0.1) {
    s *= 1.0 - 1e-7;
    axial_step();
    lateral_step();
    ++calibration;
  }
  const double per_step = std::chrono::duration<double>(Clock::now() - t0).count() / calibration;
  Row r;
  r.elements = elements;
  r.steps = std::max(20L, static_cast<long>(seconds / per_step));
  const long batches = 10, batch = std::max(2L, r.steps / batches);
  r.steps = batch * batches;
  double best_axial = std::numeric_limits<double>::infinity(), best_lateral = best_axial;
  for (long b = 0; b < batches; ++b) {
    double ta = 0.0, tl = 0.0;
    for (long k = 0; k < batch; ++k) {
      s *= 1.0 - 1e-7;
      const auto c0 = Clock::now();
      axial_step();
      const auto c1 = Clock::now();
      lateral_step();
      const auto c2 = Clock::now();
      ta += std::chrono::duration<double>(c1 - c0).count();
      tl += std::chrono::duration<double>(c2 - c1).count();
    }
    if (ta + tl < best_axial + best_lateral) {
      best_axial = ta;
      best_lateral = tl;
    }
  }
  if (info != 0) std::fprintf(stderr, "vmbeam_banded_floor: LAPACK info %d\n", info);

  // The same refill, factorization and solve through vmbeam's band kernels (S formed on the
  // sparse pattern, as the effective solver does, then copied to the band).
  dyn::SparseMatrix Sa = axial.mass(), Sl = lateral.mass();
  numerics::BandedFactor fa, fl;
  fa.analyze(Sa, numerics::BandedFactor::Kind::tridiagonal);
  fl.analyze(Sl, numerics::BandedFactor::Kind::cholesky);
  Eigen::VectorXd rhs_a = Eigen::VectorXd::Ones(na), rhs_l = Eigen::VectorXd::Ones(nl);
  Eigen::VectorXd sol_a(na), sol_l(nl);
  auto form = [&](dyn::SparseMatrix& S, const dyn::SparseMatrix& M, const dyn::SparseMatrix& K) {
    double* v = S.valuePtr();
    const double* m = M.valuePtr();
    const double* k = K.valuePtr();
    for (Eigen::Index p = 0; p < S.nonZeros(); ++p) v[p] = s * m[p] + c_k * k[p];
  };
  double best_kernel = std::numeric_limits<double>::infinity();
  for (long b = 0; b < batches; ++b) {
    const auto c0 = Clock::now();
    for (long k = 0; k < batch; ++k) {
      s *= 1.0 - 1e-7;
      form(Sa, axial.mass(), axial.stiffness());
      if (fa.factorize(Sa) != 0) std::fprintf(stderr, "vmbeam_banded_floor: axial pivot\n");
      fa.solve(rhs_a, sol_a);
      form(Sl, lateral.mass(), lateral.stiffness());
      if (fl.factorize(Sl) != 0) std::fprintf(stderr, "vmbeam_banded_floor: lateral pivot\n");
      fl.solve(rhs_l, sol_l);
    }
    best_kernel = std::min(best_kernel, std::chrono::duration<double>(Clock::now() - c0).count());
  }
  r.us_axial = 1e6 * best_axial / batch;
  r.us_lateral = 1e6 * best_lateral / batch;
  r.us_kernel = 1e6 * best_kernel / batch;
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> sizes{10, 100, 1000, 10000, 100000};
  double seconds = 1.0;
  CLI::App app{"The banded floor: LAPACK's refill + factor + solve of the rocket's two effective matrices per step"};
  app.add_option("--sizes", sizes, "element counts, comma-separated")->delimiter(',')->check(CLI::PositiveNumber);
  app.add_option("--seconds", seconds, "timed wall time per size")->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);
  std::printf("Banded floor: per step, refill S = s M + c K, factor and solve, axial (dpttrf/dpttrs) and "
              "lateral (dpbtrf/dpbtrs, kd = 3); fastest of 10 batches. kernel us: the same through "
              "numerics::BandedFactor's own L D L^T kernels\n");
  std::printf("%9s %10s %10s %10s %10s %14s %12s\n", "elements", "steps", "us/step", "axial us", "lateral us",
              "ns/elem-step", "kernel us");
  for (int n : sizes) {
    const Row r = run(n, seconds);
    std::printf("%9d %10ld %10.3f %10.3f %10.3f %14.2f %12.3f\n", r.elements, r.steps, r.us(), r.us_axial,
                r.us_lateral, 1e3 * r.us() / r.elements, r.us_kernel);
    std::fflush(stdout);
  }
  return 0;
}
