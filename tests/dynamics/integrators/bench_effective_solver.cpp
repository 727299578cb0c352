// Times the effective-matrix solve strategies for docs/integrators.md: the paper's frame with
// burning mass (banded, simplicial factor) at 300 and 30,000 unknowns, and a 2-D grid of
// 30,000 unknowns for contrast (CHOLMOD goes supernodal). A program, not a test.
// Usage: integrators_bench_solver [frame|grid|set_matrix]
// set_matrix: the fastest step of set_matrix() alone (forming S, comparing it with the factored
// values and checking its symmetry) and of set_matrix() + solve(), at 100 and 1000 elements.
#include <Eigen/CholmodSupport>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "dynamics/integrators/effective_solver.h"
#include "frame_chain.h"

namespace {

using vmbeam::dyn::EffectiveSolver;
using vmbeam::dyn::RefactorPolicy;
using vmbeam::dyn::SolverOptions;
using vmbeam::dyn::SparseMatrix;
using Clock = std::chrono::steady_clock;

// S(t) = (1 - beta t) M_0 + c K on one pattern, with a fixed right-hand side.
struct Case {
  std::string name;
  SparseMatrix M0, K, zero;
  Eigen::VectorXd f;
  double omega_max_unit;  // omega_max of (K, M0)
};

Case frame_case(int n_el) {
  vmbeam::dyn::test::FrameChain frame(n_el, 0.0);
  Case c{"paper frame, " + std::to_string(frame.size()) + " unknowns",
         frame.mass(),
         frame.stiffness(),
         frame.damping(),
         frame.force(),
         frame.highest_frequency()};
  return c;
}

// 5-point grid Laplacian L (free boundary, singular) as K, M_0 = I + L/8 (SPD, consistent-like).
Case grid_case(int nx) {
  const int n = nx * nx;
  std::vector<Eigen::Triplet<double>> tl;
  auto id = [nx](int i, int j) { return i * nx + j; };
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < nx; ++j) {
      tl.emplace_back(id(i, j), id(i, j), 0.0);
      if (i + 1 < nx) {
        tl.insert(tl.end(), {{id(i, j), id(i, j), 1.0},
                             {id(i + 1, j), id(i + 1, j), 1.0},
                             {id(i, j), id(i + 1, j), -1.0},
                             {id(i + 1, j), id(i, j), -1.0}});
      }
      if (j + 1 < nx) {
        tl.insert(tl.end(), {{id(i, j), id(i, j), 1.0},
                             {id(i, j + 1), id(i, j + 1), 1.0},
                             {id(i, j), id(i, j + 1), -1.0},
                             {id(i, j + 1), id(i, j), -1.0}});
      }
    }
  SparseMatrix L(n, n);
  L.setFromTriplets(tl.begin(), tl.end());
  L.makeCompressed();
  SparseMatrix I = L;
  for (int j = 0; j < n; ++j)
    for (SparseMatrix::InnerIterator it(I, j); it; ++it) it.valueRef() = it.row() == j ? 1.0 : 0.0;
  Case c;
  c.name = "2-D grid, " + std::to_string(n) + " unknowns";
  c.M0 = I;
  c.M0.coeffs() += L.coeffs() / 8.0;
  c.K = L;
  c.K.coeffs() *= 1e12;
  c.zero = L;
  c.zero.coeffs().setZero();
  c.f = Eigen::VectorXd::LinSpaced(n, -1.0, 1.0);
  c.omega_max_unit = std::sqrt(8e12);  // lambda_max(L) < 8, M_0 >= I
  return c;
}

struct Result {
  double us_per_solve;
  long factorizations;
  double iterations_per_pcg;
  bool supernodal;
};

constexpr double kBeta = 0.36;  // the paper's mdot / m0, 1/s

// set_matrix + solve per step for S_k = M(k dt) + dt^2/4 K (Newmark average acceleration).
Result run(const Case& c, const SolverOptions& options, double dt, int steps) {
  EffectiveSolver solver(options);
  solver.analyze(c.M0);
  SparseMatrix M = c.M0;
  Eigen::VectorXd x(c.f.size());
  const double c_k = 0.25 * dt * dt;
  solver.set_matrix(1.0, M, 0.0, c.zero, c_k, c.K);
  solver.solve(c.f, x);  // first factorization and workspace, not timed
  solver.reset_stats();
  double seconds = 0.0;
  for (int k = 1; k <= steps; ++k) {
    M.coeffs() = (1.0 - kBeta * k * dt) * c.M0.coeffs();  // the system's business, not timed
    const auto t0 = Clock::now();
    solver.set_matrix(1.0, M, 0.0, c.zero, c_k, c.K);
    solver.solve(c.f, x);
    seconds += std::chrono::duration<double>(Clock::now() - t0).count();
  }
  const auto& st = solver.stats();
  return {1e6 * seconds / steps, st.factorizations,
          st.pcg_solves ? double(st.pcg_iterations) / st.pcg_solves : 0.0, solver.supernodal()};
}

// Eigen's own CholmodDecomposition: factorize + solve (which allocates its result) per step.
double run_eigen(const Case& c, double dt, int steps) {
  Eigen::CholmodDecomposition<SparseMatrix, Eigen::Lower> chol;
  SparseMatrix S = c.M0;
  const double c_k = 0.25 * dt * dt;
  chol.analyzePattern(S);
  Eigen::VectorXd x(c.f.size());
  double seconds = 0.0;
  for (int k = 1; k <= steps; ++k) {
    const double s = 1.0 - kBeta * k * dt;
    const auto t0 = Clock::now();
    S.coeffs() = s * c.M0.coeffs() + c_k * c.K.coeffs();
    chol.factorize(S);
    x = chol.solve(c.f);
    seconds += std::chrono::duration<double>(Clock::now() - t0).count();
  }
  return 1e6 * seconds / steps;
}

// A direct solve with an unchanged factor: the floor of any strategy.
double run_solve_only(const Case& c, double dt, int steps) {
  EffectiveSolver solver;
  solver.analyze(c.M0);
  Eigen::VectorXd x(c.f.size());
  solver.set_matrix(1.0, c.M0, 0.0, c.zero, 0.25 * dt * dt, c.K);
  solver.solve(c.f, x);
  const auto t0 = Clock::now();
  for (int k = 0; k < steps; ++k) solver.solve(c.f, x);
  return 1e6 * std::chrono::duration<double>(Clock::now() - t0).count() / steps;
}

// The fastest single step of set_matrix() alone and of set_matrix() + solve() (M changes every
// step, so S differs from the factor and is checked), in microseconds: on a shared machine the
// minimum over many steps is the cost without the time slices other processes take.
struct FastestStep {
  double set_matrix_us, step_us;
};
FastestStep fastest_step(const Case& c, double dt, int steps) {
  SolverOptions every;
  every.refactor = RefactorPolicy::every_change;
  EffectiveSolver solver(every);
  solver.analyze(c.M0);
  SparseMatrix M = c.M0;
  Eigen::VectorXd x(c.f.size());
  const double c_k = 0.25 * dt * dt;
  solver.set_matrix(1.0, M, 0.0, c.zero, c_k, c.K);
  solver.solve(c.f, x);
  FastestStep best{1e300, 1e300};
  for (int k = 1; k <= steps; ++k) {
    M.coeffs() = (1.0 - kBeta * k * dt) * c.M0.coeffs();
    const auto t0 = Clock::now();
    solver.set_matrix(1.0, M, 0.0, c.zero, c_k, c.K);
    const auto t1 = Clock::now();
    solver.solve(c.f, x);
    const auto t2 = Clock::now();
    best.set_matrix_us = std::min(best.set_matrix_us, 1e6 * std::chrono::duration<double>(t1 - t0).count());
    best.step_us = std::min(best.step_us, 1e6 * std::chrono::duration<double>(t2 - t0).count());
  }
  return best;
}

int set_matrix_report() {
  std::printf("fastest step of set_matrix() and of set_matrix() + solve(), S = M(t) + dt^2/4 K,\n"
              "dt = 1e-6, refactor every change\n");
  for (int n_el : {100, 1000}) {
    const Case c = frame_case(n_el);
    const FastestStep r = fastest_step(c, 1e-6, n_el == 100 ? 100000 : 10000);
    std::printf("  %4d elements (%ld unknowns, nnz %ld): set_matrix %.3f us, set_matrix + solve %.2f us\n",
                n_el, long(c.f.size()), long(c.M0.nonZeros()), r.set_matrix_us, r.step_us);
  }
  return 0;
}

void line(const std::string& label, const Result& r) {
  std::printf("    %-40s %9.1f us  %5ld factorizations", label.c_str(), r.us_per_solve,
              r.factorizations);
  if (r.iterations_per_pcg > 0) std::printf("  %.2f it/PCG solve", r.iterations_per_pcg);
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  const std::string only = argc > 1 ? argv[1] : "";  // "frame" or "grid" to run one family
  if (only == "set_matrix") return set_matrix_report();
  std::printf(
      "Newmark S = M(t) + dt^2/4 K, M(t) = (1 - %.2f t) M_0; time per step of "
      "set_matrix + solve\n",
      kBeta);
  std::vector<Case> cases;
  if (only != "grid") {
    cases.push_back(frame_case(99));
    cases.push_back(frame_case(9999));
  }
  if (only != "frame") cases.push_back(grid_case(173));
  for (const Case& c : cases) {
    const bool grid = c.name.find("grid") != std::string::npos;
    const int steps = c.f.size() < 1000 ? 4000 : (grid ? 50 : 200);
    std::printf("\n%s, nnz %ld, %d steps\n", c.name.c_str(), long(c.M0.nonZeros()), steps);
    for (double dt : {1e-6, 1e-5, 1e-4}) {
      SolverOptions every;
      every.refactor = RefactorPolicy::every_change;
      const Result r = run(c, every, dt, steps);
      std::printf("  dt = %g (mass change %.1e per step, omega_max dt = %.3g, %s factor)\n", dt,
                  kBeta * dt, c.omega_max_unit * dt, r.supernodal ? "supernodal" : "simplicial");
      std::printf("    %-40s %9.1f us\n", "solve only, unchanged factor (floor)",
                  run_solve_only(c, dt, steps));
      std::printf("    %-40s %9.1f us\n", "Eigen factorize + solve (allocating)",
                  run_eigen(c, dt, steps));
      line("refactor every step + solve2", r);
      for (int after : {1, 2, 3, 5}) {
        SolverOptions pcg;
        pcg.refactor = RefactorPolicy::when_drifted;
        pcg.refactor_after_iterations = after;
        line("PCG, refactor after " + std::to_string(after) + " iterations",
             run(c, pcg, dt, steps));
      }
      for (int interval : {10, 100}) {
        SolverOptions pcg;
        pcg.refactor = RefactorPolicy::when_drifted;
        pcg.refactor_interval = interval;
        pcg.refactor_after_iterations = 100;
        pcg.max_pcg_iterations = 100;
        line("PCG, refactor every " + std::to_string(interval) + " steps", run(c, pcg, dt, steps));
      }
    }
  }
  return 0;
}
