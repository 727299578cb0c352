# VMBEAM_MPI: `vmbeam sweep` shares its cases among the ranks of an MPI job. ON when an MPI
# (Debian: libopenmpi-dev) is found, so the build never needs one; OFF builds the serial sweep.
find_package(MPI COMPONENTS CXX QUIET)
option(VMBEAM_MPI "Share the cases of vmbeam sweep among MPI ranks" ${MPI_CXX_FOUND})
if(VMBEAM_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "VMBEAM_MPI is ON but no MPI was found (Debian: apt-get install libopenmpi-dev openmpi-bin)")
endif()
message(STATUS "vmbeam: MPI sweep ${VMBEAM_MPI}")
