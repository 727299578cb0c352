# vmbeam_bench: the time per coupled axial + lateral step of the paper's rocket against the
# element count, and the heap allocations inside a step (docs/benchmark.md). The executable
# replaces malloc to count allocations, so it links nothing that must keep glibc's own.
add_executable(vmbeam_bench bench_transient_step.cpp ${PROJECT_SOURCE_DIR}/tests/support/counting_malloc.cpp)
target_link_libraries(vmbeam_bench
  PRIVATE vmbeam_dynamics CLI11::CLI11 nlohmann_json::nlohmann_json vmbeam_warnings)

# vmbeam_banded_floor: LAPACK's band routines called directly on the same matrices, the floor
# that vmbeam_bench's step is read against (bench/run_solver_bench.sh runs both).
add_executable(vmbeam_banded_floor bench_banded_floor.cpp)
target_link_libraries(vmbeam_banded_floor
  PRIVATE vmbeam_dynamics CLI11::CLI11 LAPACK::LAPACK vmbeam_warnings)
