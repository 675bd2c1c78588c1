# A tiny downstream project: what a user writes to use an installed twophase_sph.
cmake_minimum_required(VERSION 3.25)
project(twophase_sph_consumer LANGUAGES CXX)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
find_package(twophase_sph 0.1 REQUIRED)
set(BACKEND "OMP" CACHE STRING "thrust device system")
twophase_sph_setup_backend(${BACKEND})
add_executable(consumer main.cpp)
twophase_sph_target_sources(consumer)
target_link_libraries(consumer PRIVATE twophase_sph::twophase_sph twophase_sph::backend)
# A drag law and a sediment pressure of the user's own (rowe_richardson_zaki_drag.hpp,
# power_law_contact_pressure.hpp) in tps::two_phase, checked on a settling column.
add_executable(user_closures user_closures.cpp)
twophase_sph_target_sources(user_closures)
target_link_libraries(user_closures PRIVATE twophase_sph::twophase_sph twophase_sph::backend)
