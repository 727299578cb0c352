# vmbeam sweep: the study file's expansion (unit), the program on small studies (cli), and the
# same study under mpirun -n 2 against the serial run (cli, when built with MPI).
vmbeam_add_test(sweep_study_tests LABEL unit SOURCES test_study.cpp LIBS vmbeam_app nlohmann_json::nlohmann_json)

vmbeam_add_test(sweep_cli_tests LABEL cli SOURCES test_sweep_cli.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(sweep_cli_tests PRIVATE VMBEAM_EXE="$<TARGET_FILE:vmbeam>")
add_dependencies(sweep_cli_tests vmbeam)

# Not under the sanitizers (scripts/sanitize.sh): the MPI runtime is not instrumented and hooks
# the allocator itself; the Release suite runs it.
if(VMBEAM_MPI AND NOT VMBEAM_SANITIZE)
  vmbeam_add_test(sweep_mpi_tests LABEL cli SOURCES test_sweep_mpi.cpp LIBS nlohmann_json::nlohmann_json)
  target_compile_definitions(sweep_mpi_tests PRIVATE VMBEAM_EXE="$<TARGET_FILE:vmbeam>"
                             VMBEAM_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  add_dependencies(sweep_mpi_tests vmbeam)
endif()
