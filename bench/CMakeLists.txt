# vmbeam_bench: the time per coupled axial + lateral step of the paper's rocket against the
# element count, and the heap allocations inside a step (docs/benchmark.md). The executable
# replaces malloc to count allocations, so it links nothing that must keep glibc's own.
add_executable(vmbeam_bench bench_transient_step.cpp ${PROJECT_SOURCE_DIR}/tests/support/counting_malloc.cpp)
target_link_libraries(vmbeam_bench
  PRIVATE vmbeam_dynamics CLI11::CLI11 nlohmann_json::nlohmann_json vmbeam_warnings)
target_include_directories(vmbeam_bench PRIVATE ${PROJECT_SOURCE_DIR})  # tests/support/counting_malloc.h

# vmbeam_bench_grains: the step with the port grain beside the uniform grain at 100 and 1,000
# elements (docs/benchmark.md, "Non-uniform grains"); counts allocations the same way.
add_executable(vmbeam_bench_grains bench_grain_step.cpp ${PROJECT_SOURCE_DIR}/tests/support/counting_malloc.cpp)
target_link_libraries(vmbeam_bench_grains
  PRIVATE vmbeam_dynamics CLI11::CLI11 vmbeam_warnings)
target_include_directories(vmbeam_bench_grains PRIVATE ${PROJECT_SOURCE_DIR})  # tests/support/counting_malloc.h

# vmbeam_banded_floor: LAPACK's band routines called directly on the same matrices, the floor
# that vmbeam_bench's step is read against (bench/run_solver_bench.sh runs both).
add_executable(vmbeam_banded_floor bench_banded_floor.cpp)
target_link_libraries(vmbeam_banded_floor
  PRIVATE vmbeam_dynamics CLI11::CLI11 LAPACK::LAPACK vmbeam_warnings)

# vmbeam_bench_flow_terms: the lateral step with and without the Coriolis term and follower
# end loads (docs/flow_terms.md Sec. 7).
add_executable(vmbeam_bench_flow_terms bench_flow_terms.cpp)
target_link_libraries(vmbeam_bench_flow_terms PRIVATE vmbeam_dynamics vmbeam_warnings)
