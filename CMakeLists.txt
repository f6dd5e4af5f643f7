cmake_minimum_required(VERSION 3.20)
project(tiltsim VERSION 0.2.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TILTSIM_BUILD_TESTS "Build the test suite" ON)
option(TILTSIM_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks (bench/)" OFF)
option(TILTSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TILTSIM_FUZZ "Build the libFuzzer harness fuzz/fuzz_config.cpp (clang++; ASan + UBSan)" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
include(GNUInstallDirs)

# Warnings, and the floating-point rules that keep results reproducible: no fused multiply-add
# contraction, never fast-math. Linked privately so nothing leaks into dependents' flags.
add_library(tiltsim_options INTERFACE)
target_compile_options(tiltsim_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  -ffp-contract=off -fno-fast-math)
if(TILTSIM_SANITIZE)
  target_compile_options(tiltsim_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                   -fno-sanitize-recover=all)
  target_link_options(tiltsim_options INTERFACE -fsanitize=address,undefined)
endif()
if(TILTSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TILTSIM_FUZZ needs clang++ (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage instrumentation for libFuzzer everywhere; the fuzzer's main is linked into the
  # harness only (fuzz/CMakeLists.txt).
  target_compile_options(tiltsim_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                                                   -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(tiltsim_options INTERFACE -fsanitize=address,undefined)
endif()

add_library(tiltsim_core STATIC
  # core/
  src/core/frames.cpp
  src/core/printable.cpp
  src/core/random.cpp
  # model/
  src/model/actuators.cpp
  src/model/allocation.cpp
  src/model/plane_search.cpp
  src/model/wrench_allocation.cpp
  src/model/ground.cpp
  src/model/paper_dynamics.cpp
  src/model/rigid_body.cpp
  src/model/rotor_drag.cpp
  src/model/rotor_gyro.cpp
  src/model/vehicle_model.cpp
  src/model/wind.cpp
  # control/
  src/control/feedforward_memo.cpp
  src/control/full_pose_controller.cpp
  src/control/operating_point.cpp
  src/control/paper_controller.cpp
  src/control/reference.cpp
  # trim/
  src/trim/envelope.cpp
  src/trim/independent_trim.cpp
  src/trim/trim.cpp
  src/trim/trim_equations.cpp
  src/trim/trim_schedule.cpp
  # sim/
  src/sim/divergence.cpp
  src/sim/faults.cpp
  src/sim/feedback.cpp
  src/sim/integrators.cpp
  src/sim/metrics.cpp
  src/sim/scenario.cpp
  src/sim/simulation.cpp
  src/sim/step_warnings.cpp
  src/sim/time_grid.cpp
  # io/
  src/io/csv_diff.cpp
  src/io/csv_reader.cpp
  src/io/csv_writer.cpp
  src/io/envelope_csv.cpp
  src/io/file_identity.cpp
  src/io/input_file.cpp
  src/io/document_writer.cpp
  src/io/output_estimate.cpp
  src/io/output_file.cpp
  src/io/run_summary.cpp
  src/io/timeseries.cpp
  # config/
  src/config/input_guard.cpp
  src/config/input_hash.cpp
  src/config/loader.cpp
  src/config/feedback_keys.cpp
  src/config/model_keys.cpp
  src/config/number_syntax.cpp
  src/config/overrides.cpp
  src/config/scenario_document.cpp
  src/config/schema.cpp
  src/config/section_reader.cpp
  src/config/yaml_reader.cpp
)
add_library(tiltsim::core ALIAS tiltsim_core)
set_target_properties(tiltsim_core PROPERTIES EXPORT_NAME core)  # tiltsim::core when installed too
target_compile_features(tiltsim_core PUBLIC cxx_std_17)
# The version header is generated from project(VERSION) above, the version's one source.
configure_file(include/tiltsim/core/version.hpp.in
               ${PROJECT_BINARY_DIR}/include/tiltsim/core/version.hpp @ONLY)
# Public headers under include/tiltsim/<subsystem>/ (and the generated one in the build tree);
# private ones beside their sources in src/, seen by the build only.
target_include_directories(tiltsim_core
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
         $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
# yaml-cpp and fmt are private: no public header includes them (the static library still needs
# them at link time; cmake/tiltsimConfig.cmake.in finds them for an installed package). The
# warning and floating-point flags are for this build only, never exported.
target_link_libraries(tiltsim_core PUBLIC Eigen3::Eigen
                                   PRIVATE yaml-cpp fmt::fmt $<BUILD_INTERFACE:tiltsim_options>)
if(TILTSIM_SANITIZE OR TILTSIM_FUZZ)
  target_link_options(tiltsim_core INTERFACE -fsanitize=address,undefined)
endif()

add_executable(tiltsim
  src/cli/main.cpp
  src/cli/batch_command.cpp
  src/cli/batch_jobs.cpp
  src/cli/batch_workers.cpp
  src/cli/diff_command.cpp
  src/cli/envelope_command.cpp
  src/cli/exit_code.cpp
  src/cli/help_text.cpp
  src/cli/progress.cpp
  src/cli/run_arguments.cpp
  src/cli/run_command.cpp
  src/cli/schema_command.cpp
  src/cli/signal_cleanup.cpp
  src/cli/trim_command.cpp
  src/cli/validate_command.cpp
)
target_link_libraries(tiltsim PRIVATE tiltsim_core CLI11::CLI11 fmt::fmt tiltsim_options)

# Installation (cmake --install), the CMake package (find_package(tiltsim)) and the Debian
# package (cpack -G DEB): cmake/install.cmake, cmake/packaging.cmake.
include(cmake/install.cmake)
include(cmake/packaging.cmake)

if(TILTSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(fuzz)

if(TILTSIM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
