# Examples: numbered tutorials, each an executable and a ctest smoke run.
function(twophase_sph_add_example dir name)
  add_executable(${name})
  twophase_sph_target_sources(${name} ${dir}/main.cpp)
  target_link_libraries(${name} PRIVATE twophase_sph::twophase_sph twophase_sph::backend twophase_sph_warnings)
  if(TARGET twophase_sph_hdf5)
    target_link_libraries(${name} PRIVATE twophase_sph_hdf5)
  endif()
endfunction()

twophase_sph_add_example(01_neighbour_density neighbour_density)
if(TWOPHASE_SPH_ENABLE_TESTS)
  add_test(NAME example_neighbour_density
           COMMAND neighbour_density --dx 0.02 --out ${CMAKE_CURRENT_BINARY_DIR}/example_neighbour_density)
  set_tests_properties(example_neighbour_density PROPERTIES LABELS "example")
  add_test(NAME example_neighbour_density_rejects_bad_dx COMMAND neighbour_density --dx -1)
  set_tests_properties(example_neighbour_density_rejects_bad_dx PROPERTIES
                       LABELS "example" PASS_REGULAR_EXPRESSION "--dx must be")
endif()

twophase_sph_add_example(02_dam_break_2d dam_break_2d)
if(TWOPHASE_SPH_ENABLE_TESTS)
  add_test(NAME example_dam_break_2d
           COMMAND dam_break_2d --dx 0.0146 --t-end 0.05 --out ${CMAKE_CURRENT_BINARY_DIR}/example_dam_break_2d)
  set_tests_properties(example_dam_break_2d PROPERTIES LABELS "example" ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=PASSIVE")
  add_test(NAME example_dam_break_2d_rejects_bad_input COMMAND dam_break_2d --cfl 2)
  set_tests_properties(example_dam_break_2d_rejects_bad_input PROPERTIES
                       LABELS "example" PASS_REGULAR_EXPRESSION "--cfl must be in")
endif()

twophase_sph_add_example(03_spheric_test2_3d spheric_test2_3d)
if(TWOPHASE_SPH_ENABLE_TESTS)
  add_test(NAME example_spheric_test2_3d
           COMMAND spheric_test2_3d --dx 0.06 --t-end 0.02 --data ${PROJECT_SOURCE_DIR}/tests/data/kleefsman_2005_heights.csv
                   --out ${CMAKE_CURRENT_BINARY_DIR}/example_spheric_test2_3d)
  set_tests_properties(example_spheric_test2_3d PROPERTIES LABELS "example" ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=PASSIVE")
endif()

# With HDF5: a run, a restart from its checkpoint, and an independent reader (h5py) on the series.
if(TWOPHASE_SPH_ENABLE_TESTS AND TARGET twophase_sph_hdf5)
  set(_db_dir ${CMAKE_CURRENT_BINARY_DIR}/example_dam_break_2d_restart)
  add_test(NAME example_dam_break_2d_first COMMAND dam_break_2d --dx 0.0146 --t-end 0.05 --output-every 0.025 --out ${_db_dir})
  add_test(NAME example_dam_break_2d_restart
           COMMAND dam_break_2d --dx 0.0146 --t-end 0.1 --output-every 0.025 --out ${_db_dir} --restart ${_db_dir}/checkpoint.h5)
  set_tests_properties(example_dam_break_2d_first PROPERTIES FIXTURES_SETUP db_first LABELS "example;hdf5")
  set_tests_properties(example_dam_break_2d_restart PROPERTIES FIXTURES_REQUIRED db_first FIXTURES_SETUP db_restart
                       LABELS "example;hdf5" PASS_REGULAR_EXPRESSION "restarting from")
  execute_process(COMMAND /usr/bin/python3 -c "import h5py, numpy" RESULT_VARIABLE _h5py_rc OUTPUT_QUIET ERROR_QUIET)
  if(_h5py_rc EQUAL 0)
    add_test(NAME example_dam_break_2d_snapshots_h5py
             COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/python/check_snapshots.py ${_db_dir} --expect 5)
    set_tests_properties(example_dam_break_2d_snapshots_h5py PROPERTIES FIXTURES_REQUIRED db_restart
                         LABELS "example;hdf5" PASS_REGULAR_EXPRESSION "check_snapshots: ok")
  endif()
endif()

twophase_sph_add_example(04_sand_dump_2d sand_dump_2d)
if(TWOPHASE_SPH_ENABLE_TESTS)
  add_test(NAME example_sand_dump_2d
           COMMAND sand_dump_2d --dx 0.01 --t-end 0.05 --out ${CMAKE_CURRENT_BINARY_DIR}/example_sand_dump_2d)
  set_tests_properties(example_sand_dump_2d PROPERTIES LABELS "example" ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=PASSIVE")
  add_test(NAME example_sand_dump_2d_rejects_bad_input COMMAND sand_dump_2d --alpha0 0.9)
  set_tests_properties(example_sand_dump_2d_rejects_bad_input PROPERTIES
                       LABELS "example" PASS_REGULAR_EXPRESSION "--alpha0 must be in")
endif()

twophase_sph_add_example(05_settling_column settling_column)
twophase_sph_add_example(06_sedimentation_column sedimentation_column)
if(TWOPHASE_SPH_ENABLE_TESTS)
  add_test(NAME example_settling_column
           COMMAND settling_column --dx 0.02 --times 0,0.1 --out ${CMAKE_CURRENT_BINARY_DIR}/example_settling_column)
  add_test(NAME example_sedimentation_column
           COMMAND sedimentation_column --dx 0.003 --t-end 60 --out ${CMAKE_CURRENT_BINARY_DIR}/example_sedimentation_column)
  set_tests_properties(example_settling_column example_sedimentation_column PROPERTIES
                       LABELS "example" ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=PASSIVE")
  add_test(NAME example_settling_column_rejects_bad_input COMMAND settling_column --alpha0 0.7)
  set_tests_properties(example_settling_column_rejects_bad_input PROPERTIES
                       LABELS "example" PASS_REGULAR_EXPRESSION "--alpha0 must be in")
endif()

# Decomposed runs (with MPI): the 2D dam break on 2 host ranks, and its bad-input message.
if(TWOPHASE_SPH_HAVE_MPI)
  twophase_sph_add_example(07_mpi_dam_break mpi_dam_break)
  target_link_libraries(mpi_dam_break PRIVATE twophase_sph_mpi)
  if(TWOPHASE_SPH_ENABLE_TESTS)
    set(_mpi_env "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=PASSIVE;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_btl_vader_single_copy_mechanism=none")
    add_test(NAME example_mpi_dam_break_np2
             COMMAND ${TWOPHASE_SPH_MPIEXEC} -np 2 --oversubscribe $<TARGET_FILE:mpi_dam_break> --dx 0.0146 --t-end 0.1
                     --output-every 0.05 --out ${CMAKE_CURRENT_BINARY_DIR}/example_mpi_dam_break)
    set_tests_properties(example_mpi_dam_break_np2 PROPERTIES LABELS "example;mpi" PROCESSORS 2 ENVIRONMENT "${_mpi_env}"
                         PASS_REGULAR_EXPRESSION "migrations; wrote front.csv")
    if(TARGET twophase_sph_hdf5)  # a 2-rank run's checkpoint continued on 3 ranks
      set_tests_properties(example_mpi_dam_break_np2 PROPERTIES FIXTURES_SETUP mpi_db_first)
      add_test(NAME example_mpi_dam_break_restart_np3
               COMMAND ${TWOPHASE_SPH_MPIEXEC} -np 3 --oversubscribe $<TARGET_FILE:mpi_dam_break> --dx 0.0146 --t-end 0.15
                       --output-every 0.05 --out ${CMAKE_CURRENT_BINARY_DIR}/example_mpi_dam_break_restart
                       --restart ${CMAKE_CURRENT_BINARY_DIR}/example_mpi_dam_break)
      set_tests_properties(example_mpi_dam_break_restart_np3 PROPERTIES LABELS "example;mpi" PROCESSORS 3
                           FIXTURES_REQUIRED mpi_db_first ENVIRONMENT "${_mpi_env}" PASS_REGULAR_EXPRESSION "restarting from")
    endif()
    add_test(NAME example_mpi_dam_break_rejects_bad_input
             COMMAND ${TWOPHASE_SPH_MPIEXEC} -np 2 --oversubscribe $<TARGET_FILE:mpi_dam_break> --dim 4)
    set_tests_properties(example_mpi_dam_break_rejects_bad_input PROPERTIES LABELS "example;mpi" ENVIRONMENT "${_mpi_env}"
                         PASS_REGULAR_EXPRESSION "--dim must be in")
  endif()
endif()

twophase_sph_add_example(08_lock_exchange lock_exchange)
if(TWOPHASE_SPH_ENABLE_TESTS)
  add_test(NAME example_lock_exchange
           COMMAND lock_exchange --dx 0.02 --t-end 0.3 --fit-from 0.1 --out ${CMAKE_CURRENT_BINARY_DIR}/example_lock_exchange)
  set_tests_properties(example_lock_exchange PROPERTIES LABELS "example" ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=PASSIVE"
                       PASS_REGULAR_EXPRESSION "Fr = ")
  add_test(NAME example_lock_exchange_rejects_bad_input COMMAND lock_exchange --alpha-lock 0.9)
  set_tests_properties(example_lock_exchange_rejects_bad_input PROPERTIES
                       LABELS "example" PASS_REGULAR_EXPRESSION "--alpha-lock must be in")
endif()
include(${PROJECT_SOURCE_DIR}/python/plot_tests.cmake)
