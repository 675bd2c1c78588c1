# twophase_sph_mpi.cmake: optional MPI support for the headers twophase_sph/mpi/ (domain
# decomposition over ranks).
#
#   include(cmake/twophase_sph_mpi.cmake)
#
# runs find_package(MPI COMPONENTS CXX) and, if MPI is found, creates the INTERFACE target
# `twophase_sph_mpi` (MPI's include directories and libraries only: FindMPI's compile options,
# such as -pthread, are not valid nvcc options, so they are not forwarded to CUDA sources) and
# sets TWOPHASE_SPH_HAVE_MPI, TWOPHASE_SPH_MPIEXEC (the launcher) in the including scope.
# Without MPI nothing else happens and the MPI tests and examples are not built.
include_guard(GLOBAL)

find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE)
  set(TWOPHASE_SPH_HAVE_MPI ON)
  set(TWOPHASE_SPH_MPIEXEC ${MPIEXEC_EXECUTABLE})
  add_library(twophase_sph_mpi INTERFACE)
  target_include_directories(twophase_sph_mpi SYSTEM INTERFACE ${MPI_CXX_INCLUDE_DIRS})
  target_link_libraries(twophase_sph_mpi INTERFACE ${MPI_CXX_LIBRARIES})
  message(STATUS "twophase_sph: MPI ${MPI_CXX_VERSION} found (${MPIEXEC_EXECUTABLE}): decomposed runs enabled")
else()
  set(TWOPHASE_SPH_HAVE_MPI OFF)
  message(STATUS "twophase_sph: MPI not found (apt-get install libopenmpi-dev openmpi-bin): no decomposed runs")
endif()
