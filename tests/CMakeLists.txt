# Tests: Catch2 unit tests on the configured device system, compile-fail tests, header
# self-containment, and an install-and-consume test.

# --- Catch2: v2 single header (Debian, or staged by scripts/stage_deps.sh) or v3 -------------
add_library(twophase_sph_catch INTERFACE)
if(TWOPHASE_SPH_DEPS_DIR AND EXISTS "${TWOPHASE_SPH_DEPS_DIR}/include/catch2/catch.hpp")
  set(_catch_v2_dir "${TWOPHASE_SPH_DEPS_DIR}/include")
else()
  find_package(Catch2 QUIET)
  if(NOT Catch2_FOUND)
    message(FATAL_ERROR "Tests need Catch2 (apt-get install catch2), or -DTWOPHASE_SPH_DEPS_DIR=<folder from scripts/stage_deps.sh>")
  endif()
  if(Catch2_VERSION VERSION_GREATER_EQUAL 3)
    target_link_libraries(twophase_sph_catch INTERFACE Catch2::Catch2WithMain)
    target_compile_definitions(twophase_sph_catch INTERFACE TWOPHASE_SPH_CATCH2_V3)
  else()
    get_target_property(_catch_v2_dir Catch2::Catch2 INTERFACE_INCLUDE_DIRECTORIES)
  endif()
endif()
if(_catch_v2_dir)
  add_library(twophase_sph_catch_main STATIC support/catch_main.cpp)
  target_include_directories(twophase_sph_catch_main SYSTEM PUBLIC ${_catch_v2_dir})
  target_compile_features(twophase_sph_catch_main PUBLIC cxx_std_20)
  target_link_libraries(twophase_sph_catch INTERFACE twophase_sph_catch_main)
endif()
target_include_directories(twophase_sph_catch INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)

# --- unit tests: one executable per test file, registered on every backend ------------------
# OMP: registered with 1, 2 and 4 threads (races and reductions show up as thread-count effects).
function(twophase_sph_add_unit_test source)
  get_filename_component(name ${source} NAME_WE)
  get_filename_component(area ${source} DIRECTORY)
  get_filename_component(area ${area} NAME)
  set(target ${area}_${name})
  add_executable(${target})
  twophase_sph_target_sources(${target} ${source})
  target_link_libraries(${target} PRIVATE twophase_sph::twophase_sph twophase_sph::backend twophase_sph_catch
                        twophase_sph_warnings)
  if(TWOPHASE_SPH_BACKEND STREQUAL "OMP")
    foreach(threads 1 2 4)
      add_test(NAME ${target}_omp${threads} COMMAND ${target})
      set_tests_properties(${target}_omp${threads} PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=${threads};OMP_WAIT_POLICY=PASSIVE" LABELS "unit")
    endforeach()
  else()
    add_test(NAME ${target} COMMAND ${target})
    set_tests_properties(${target} PROPERTIES LABELS "unit")
  endif()
endfunction()

file(GLOB_RECURSE _unit_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*/test_*.cpp)
foreach(t IN LISTS _unit_tests)
  file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR} ${t})
  twophase_sph_add_unit_test(${rel})
endforeach()

# --- compile-fail tests: each must fail to compile with its static_assert message -------------
# The first line of each file is `// expect: <regular expression of the diagnostic>`.
file(GLOB _compile_fail CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/*.cpp)
foreach(src IN LISTS _compile_fail)
  get_filename_component(name ${src} NAME_WE)
  file(STRINGS ${src} _expect LIMIT_COUNT 1 REGEX "^// expect: ")
  string(REGEX REPLACE "^// expect: " "" _expect "${_expect}")
  add_executable(compile_fail_${name} EXCLUDE_FROM_ALL)
  twophase_sph_target_sources(compile_fail_${name} ${src})
  target_link_libraries(compile_fail_${name} PRIVATE twophase_sph::twophase_sph twophase_sph::backend)
  add_test(NAME compile_fail_${name}
           COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target compile_fail_${name})
  set_tests_properties(compile_fail_${name} PROPERTIES PASS_REGULAR_EXPRESSION "${_expect}" LABELS "compile")
endforeach()

# --- header self-containment: every public header compiles on its own -------------------------
file(GLOB_RECURSE _headers CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/include
     ${PROJECT_SOURCE_DIR}/include/twophase_sph/*.hpp)
if(NOT TWOPHASE_SPH_HAVE_MPI)
  list(FILTER _headers EXCLUDE REGEX "^twophase_sph/mpi/")
endif()
set(_hsc_sources)
foreach(h IN LISTS _headers)
  string(MAKE_C_IDENTIFIER ${h} id)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/headers_self_contained/${id}.cpp)
  file(CONFIGURE OUTPUT ${out} CONTENT "#include \"${h}\"\n#include \"${h}\"\n")
  list(APPEND _hsc_sources ${out})
endforeach()
add_library(headers_self_contained OBJECT)
twophase_sph_target_sources(headers_self_contained ${_hsc_sources})
target_link_libraries(headers_self_contained PRIVATE twophase_sph::twophase_sph twophase_sph::backend twophase_sph_warnings)
if(TARGET twophase_sph_hdf5)
  target_link_libraries(headers_self_contained PRIVATE twophase_sph_hdf5)
endif()
if(TARGET twophase_sph_mpi)
  target_link_libraries(headers_self_contained PRIVATE twophase_sph_mpi)
endif()

# --- HDF5 snapshots, XDMF and checkpoints (read back with h5py and, if present, ParaView) ------
include(io_hdf5.cmake)

# --- install-and-consume: install to a scratch prefix, build tests/consumer with find_package -
if(NOT TWOPHASE_SPH_BACKEND STREQUAL "CUDA")
  add_test(NAME consumer_find_package
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${CMAKE_BINARY_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer -DBACKEND=${TWOPHASE_SPH_BACKEND}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
  set_tests_properties(consumer_find_package PROPERTIES LABELS "install" PASS_REGULAR_EXPRESSION "consumer: ok")
endif()

# --- validation: physics against references (label validation; `full` = long versions) -------
file(GLOB _validation CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/validation/test_*.cpp)
foreach(src IN LISTS _validation)
  get_filename_component(name ${src} NAME_WE)
  set(target validation_${name})
  add_executable(${target})
  twophase_sph_target_sources(${target} ${src})
  target_link_libraries(${target} PRIVATE twophase_sph::twophase_sph twophase_sph::backend twophase_sph_catch
                        twophase_sph_warnings)
  target_compile_definitions(${target} PRIVATE TWOPHASE_SPH_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  if(TARGET twophase_sph_hdf5)
    target_link_libraries(${target} PRIVATE twophase_sph_hdf5)
  endif()
  add_test(NAME ${target} COMMAND ${target} "~[full]")
  set_tests_properties(${target} PROPERTIES LABELS "validation" ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=PASSIVE")
  file(STRINGS ${src} _has_full REGEX "\\[full\\]")
  if(_has_full)
    add_test(NAME ${target}_full COMMAND ${target} "[full]")
    set_tests_properties(${target}_full PROPERTIES LABELS "full" ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=PASSIVE")
  endif()
endforeach()

# --- MPI: decomposed runs on 1, 2, 3 and 4 host ranks against the single-process run ---------
# Each tests/mpi/test_*.cpp is one executable run under mpiexec with every rank count (label
# `mpi`; oversubscribed, one OpenMP thread per rank). Root may run mpiexec in containers.
if(TWOPHASE_SPH_HAVE_MPI)
  # a Catch2 main that initialises MPI (plain C++, never nvcc)
  add_library(twophase_sph_mpi_catch_main STATIC support/mpi_catch_main.cpp)
  target_compile_features(twophase_sph_mpi_catch_main PUBLIC cxx_std_20)
  target_include_directories(twophase_sph_mpi_catch_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_link_libraries(twophase_sph_mpi_catch_main PUBLIC twophase_sph_mpi)
  if(_catch_v2_dir)
    target_include_directories(twophase_sph_mpi_catch_main SYSTEM PUBLIC ${_catch_v2_dir})
  else()
    target_link_libraries(twophase_sph_mpi_catch_main PUBLIC Catch2::Catch2)
    target_compile_definitions(twophase_sph_mpi_catch_main PUBLIC TWOPHASE_SPH_CATCH2_V3)
  endif()
  file(GLOB _mpi_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mpi/test_*.cpp)
  foreach(src IN LISTS _mpi_tests)
    get_filename_component(name ${src} NAME_WE)
    set(target mpi_${name})
    add_executable(${target})
    twophase_sph_target_sources(${target} ${src})
    target_link_libraries(${target} PRIVATE twophase_sph::twophase_sph twophase_sph::backend twophase_sph_mpi_catch_main
                          twophase_sph_warnings)
    if(TARGET twophase_sph_hdf5)
      target_link_libraries(${target} PRIVATE twophase_sph_hdf5)
    endif()
    foreach(ranks 1 2 3 4)
      add_test(NAME ${target}_np${ranks}
               COMMAND ${TWOPHASE_SPH_MPIEXEC} -np ${ranks} --oversubscribe $<TARGET_FILE:${target}>)
      set_tests_properties(${target}_np${ranks} PROPERTIES LABELS "mpi" PROCESSORS ${ranks}
        ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=PASSIVE;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_btl_vader_single_copy_mechanism=none")
    endforeach()
  endforeach()
  # ParaView opens the 3-rank run's <base>.xdmf as one data set holding every particle once
  find_program(TWOPHASE_SPH_PVPYTHON pvpython)
  if(TARGET mpi_test_distributed_output AND TWOPHASE_SPH_PVPYTHON)
    set_tests_properties(mpi_test_distributed_output_np3 PROPERTIES FIXTURES_SETUP mpi_output_np3)
    add_test(NAME mpi_output_paraview_check
             COMMAND ${TWOPHASE_SPH_PVPYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python/check_distributed_xdmf.py
                     mpi_output_test_np3/dam.xdmf --particles mpi_output_test_np3/expected_particles.txt --times 2)
    set_tests_properties(mpi_output_paraview_check PROPERTIES FIXTURES_REQUIRED mpi_output_np3 LABELS "mpi;io"
                         PASS_REGULAR_EXPRESSION "check_distributed_xdmf: ok" TIMEOUT 120)
  endif()
endif()
