# Benchmark executables: each writes CSV. Small sizes run as ctest smoke tests.
add_executable(neighbour_benchmark)
twophase_sph_target_sources(neighbour_benchmark neighbours/neighbour_benchmark.cpp)
target_link_libraries(neighbour_benchmark PRIVATE twophase_sph::twophase_sph twophase_sph::backend twophase_sph_warnings)
if(TWOPHASE_SPH_ENABLE_TESTS)
  add_test(NAME benchmark_neighbours_smoke
           COMMAND neighbour_benchmark --sizes 10000 --repeats 2 --out ${CMAKE_CURRENT_BINARY_DIR}/smoke.csv)
  set_tests_properties(benchmark_neighbours_smoke PROPERTIES LABELS "benchmark")
endif()

add_executable(dam_break_3d_benchmark)
twophase_sph_target_sources(dam_break_3d_benchmark dam_break_3d/dam_break_3d_benchmark.cpp)
target_link_libraries(dam_break_3d_benchmark PRIVATE twophase_sph::twophase_sph twophase_sph::backend twophase_sph_warnings)
if(TWOPHASE_SPH_ENABLE_TESTS)
  add_test(NAME benchmark_dam_break_3d_smoke
           COMMAND dam_break_3d_benchmark --dx 0.05 --h-over-dx 1.3 --steps 3 --warmup 1
                   --out ${CMAKE_CURRENT_BINARY_DIR}/dam_break_3d_smoke.csv)
  set_tests_properties(benchmark_dam_break_3d_smoke PROPERTIES LABELS "benchmark" ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=PASSIVE")
  # --help prints the options and runs nothing; a key without its value is refused by name
  add_test(NAME benchmark_dam_break_3d_help COMMAND dam_break_3d_benchmark --help)
  set_tests_properties(benchmark_dam_break_3d_help PROPERTIES LABELS "benchmark"
                       PASS_REGULAR_EXPRESSION "--cells-per-support 1,2 cells per support radius"
                       FAIL_REGULAR_EXPRESSION "particle-steps/s")
  add_test(NAME benchmark_dam_break_3d_missing_value COMMAND dam_break_3d_benchmark --dx 0.05 --steps)
  set_tests_properties(benchmark_dam_break_3d_missing_value PROPERTIES LABELS "benchmark"
                       PASS_REGULAR_EXPRESSION "error: --steps needs a value")
endif()

add_executable(accuracy_benchmark)
twophase_sph_target_sources(accuracy_benchmark accuracy/accuracy_benchmark.cpp)
target_link_libraries(accuracy_benchmark PRIVATE twophase_sph::twophase_sph twophase_sph::backend twophase_sph_warnings)
# the dam-break case reads Martin & Moyce's table from tests/data ($TWOPHASE_SPH_TEST_DATA overrides)
target_compile_definitions(accuracy_benchmark PRIVATE TWOPHASE_SPH_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
if(TWOPHASE_SPH_ENABLE_TESTS)
  add_test(NAME benchmark_accuracy_smoke
           COMMAND accuracy_benchmark --cases poiseuille,dam_break --resolutions 10 --h-over-dx 1.3
                   --integrators predictor_corrector,symplectic
                   --out ${CMAKE_CURRENT_BINARY_DIR}/accuracy_smoke.csv)
  set_tests_properties(benchmark_accuracy_smoke PROPERTIES LABELS "benchmark" ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=PASSIVE")
  add_test(NAME benchmark_accuracy_help COMMAND accuracy_benchmark --help)
  set_tests_properties(benchmark_accuracy_help PROPERTIES LABELS "benchmark"
                       PASS_REGULAR_EXPRESSION "--cases settling,poiseuille,hydrostatic,dam_break")
  add_test(NAME benchmark_accuracy_stray_word COMMAND accuracy_benchmark poiseuille)
  set_tests_properties(benchmark_accuracy_stray_word PROPERTIES LABELS "benchmark"
                       PASS_REGULAR_EXPRESSION "error: 'poiseuille' is not an option")
endif()

add_executable(scaling_benchmark)
twophase_sph_target_sources(scaling_benchmark scaling/scaling_benchmark.cpp)
target_link_libraries(scaling_benchmark PRIVATE twophase_sph::twophase_sph twophase_sph::backend twophase_sph_warnings)
if(TWOPHASE_SPH_ENABLE_TESTS)
  add_test(NAME benchmark_scaling_smoke
           COMMAND scaling_benchmark --n-target 5000 --steps 2 --warmup 1
                   --out ${CMAKE_CURRENT_BINARY_DIR}/scaling_smoke.csv)
  set_tests_properties(benchmark_scaling_smoke PROPERTIES LABELS "benchmark" ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=PASSIVE")
  # bad input is refused with a message naming the argument and what is allowed
  add_test(NAME benchmark_scaling_bad_dim COMMAND scaling_benchmark --dim 4)
  set_tests_properties(benchmark_scaling_bad_dim PROPERTIES LABELS "benchmark"
                       PASS_REGULAR_EXPRESSION "error: --dim must be 2 or 3")
  add_test(NAME benchmark_scaling_bad_physics COMMAND scaling_benchmark --physics single_phase,three_phase)
  set_tests_properties(benchmark_scaling_bad_physics PROPERTIES LABELS "benchmark"
                       PASS_REGULAR_EXPRESSION "error: --physics must be a list of single_phase, two_phase, two_phase_full, got 'three_phase'")
endif()

# A/B builds of the 3D benchmark (benchmarks/NOTES.md): the same source compiled with other
# neighbour-loop settings, for comparisons on a GPU. Off by default: four more heavy translation
# units that no test needs; `scripts/gpu.sh prebuild profile` (preset cuda-sm90-variants) turns them on.
if(TWOPHASE_SPH_BENCHMARK_VARIANTS)
  # The same 3D benchmark with batched neighbour visits (8 per thread: tps::neighbour_visits<8>, chosen
  # in the benchmark's source from DAM_BREAK_3D_NEIGHBOUR_BATCH), for A/B on a GPU.
  add_executable(dam_break_3d_benchmark_batched)
  twophase_sph_target_sources(dam_break_3d_benchmark_batched dam_break_3d/dam_break_3d_benchmark.cpp)
  target_compile_definitions(dam_break_3d_benchmark_batched PRIVATE DAM_BREAK_3D_NEIGHBOUR_BATCH=8)
  target_link_libraries(dam_break_3d_benchmark_batched PRIVATE twophase_sph::twophase_sph twophase_sph::backend
                        twophase_sph_warnings)

  # The same 3D benchmark with the passes launched by the library's own kernel under
  # __launch_bounds__(256, B) (tps::pass_launch<B>, chosen in the source from DAM_BREAK_3D_PASS_MIN_BLOCKS): B = 3 and
  # 4 resident blocks per SM, i.e. at most 80 and 64 registers per thread, for A/B on a GPU.
  foreach(_blocks 3 4)
    add_executable(dam_break_3d_benchmark_lb${_blocks})
    twophase_sph_target_sources(dam_break_3d_benchmark_lb${_blocks} dam_break_3d/dam_break_3d_benchmark.cpp)
    target_compile_definitions(dam_break_3d_benchmark_lb${_blocks} PRIVATE DAM_BREAK_3D_PASS_MIN_BLOCKS=${_blocks})
    target_link_libraries(dam_break_3d_benchmark_lb${_blocks} PRIVATE twophase_sph::twophase_sph twophase_sph::backend
                          twophase_sph_warnings)
  endforeach()

  # The same 3D benchmark compiled with nvcc's --use_fast_math (approximate division, square root
  # and transcendentals, denormals flushed to zero) on the device: an A/B bound on what the IEEE
  # arithmetic of the pair loops costs (benchmarks/NOTES.md). CUDA builds only.
  if(TWOPHASE_SPH_BACKEND STREQUAL "CUDA")
    add_executable(dam_break_3d_benchmark_fastmath)
    twophase_sph_target_sources(dam_break_3d_benchmark_fastmath dam_break_3d/dam_break_3d_benchmark.cpp)
    target_compile_options(dam_break_3d_benchmark_fastmath PRIVATE $<$<COMPILE_LANGUAGE:CUDA>:--use_fast_math>)
    target_link_libraries(dam_break_3d_benchmark_fastmath PRIVATE twophase_sph::twophase_sph twophase_sph::backend
                          twophase_sph_warnings)
  endif()
endif()

# Measured ceilings (stream, cached gather, FP32 multiply-add) that benchmarks/roofline/roofline.py reads.
add_executable(ceilings_benchmark)
twophase_sph_target_sources(ceilings_benchmark ceilings/ceilings_benchmark.cpp)
target_link_libraries(ceilings_benchmark PRIVATE twophase_sph::twophase_sph twophase_sph::backend twophase_sph_warnings)
if(TWOPHASE_SPH_ENABLE_TESTS)
  add_test(NAME benchmark_ceilings_smoke
           COMMAND ceilings_benchmark --stream-mb 8 --fma-chain 64 --repeats 1
                   --out ${CMAKE_CURRENT_BINARY_DIR}/ceilings_smoke.csv)
  set_tests_properties(benchmark_ceilings_smoke PROPERTIES LABELS "benchmark" ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=PASSIVE")
  add_test(NAME benchmark_ceilings_bad_input COMMAND ceilings_benchmark --stream-mb 0)
  set_tests_properties(benchmark_ceilings_bad_input PROPERTIES LABELS "benchmark"
                       PASS_REGULAR_EXPRESSION "error: --stream-mb must be in")
endif()
