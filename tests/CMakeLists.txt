find_package(Catch2 2 REQUIRED)
include(Catch)

add_executable(tiltsim_tests
  support/main.cpp
  support/test_support.hpp
  support/model_test_support.hpp
  unit/config/test_input_guard.cpp
  unit/config/test_key_tables.cpp
  unit/config/test_loader.cpp
  unit/config/test_loader_text.cpp
  unit/config/test_model_keys.cpp
  unit/config/test_input_hash.cpp
  unit/config/test_number_syntax.cpp
  unit/config/test_overrides.cpp
  unit/control/test_full_pose_controller.cpp
  unit/control/test_paper_controller.cpp
  unit/control/test_reference.cpp
  unit/core/test_enum_names.cpp
  unit/core/test_fnv1a.cpp
  unit/core/test_frames.cpp
  unit/core/test_printable.cpp
  unit/core/test_random.cpp
  unit/io/test_csv_diff.cpp
  unit/io/test_csv_writer.cpp
  unit/io/test_document_writer.cpp
  unit/io/test_file_identity.cpp
  unit/io/test_output_estimate.cpp
  unit/io/test_output_file.cpp
  unit/io/test_run_summary.cpp
  unit/model/test_actuator_models.cpp
  unit/model/test_actuators.cpp
  unit/model/test_allocation.cpp
  unit/model/test_wrench_allocation.cpp
  unit/model/test_ground.cpp
  unit/model/test_paper_dynamics.cpp
  unit/model/test_rigid_body.cpp
  unit/model/test_rotor_gyro.cpp
  unit/model/test_wind.cpp
  unit/sim/test_divergence.cpp
  unit/sim/test_fast_paths.cpp
  unit/sim/test_faults.cpp
  unit/sim/test_feedback.cpp
  unit/sim/test_integrators.cpp
  unit/sim/test_metrics.cpp
  unit/sim/test_simulation.cpp
  unit/sim/test_step_warnings.cpp
  unit/trim/test_independent_trim.cpp
  unit/trim/test_trim.cpp
)
# Unit tests see the private headers (src/) and the shared fixtures (support/).
target_include_directories(tiltsim_tests PRIVATE ${PROJECT_SOURCE_DIR}/src support)
target_link_libraries(tiltsim_tests PRIVATE tiltsim_core yaml-cpp fmt::fmt Catch2::Catch2 tiltsim_options)
target_compile_definitions(tiltsim_tests PRIVATE
  TILTSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The duplicate-key check is linear (a hash set): 10^5 keys take about a second in Release, a
# linear search over the keys seen would take 15 s of CPU or more (minutes under a sanitizer), so
# that test has a timeout of its own (the other unit tests keep CTest's default).
set(TILTSIM_LINEAR_TIME_TEST "a map with 100000 keys is checked for duplicates in linear time")
if(TILTSIM_SANITIZE OR CMAKE_BUILD_TYPE STREQUAL "Debug")
  set(TILTSIM_LINEAR_TIME_LIMIT 60)  # [s] unoptimised or instrumented: several times slower
else()
  set(TILTSIM_LINEAR_TIME_LIMIT 10)  # [s]
endif()
catch_discover_tests(tiltsim_tests TEST_SPEC "~${TILTSIM_LINEAR_TIME_TEST}"
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
catch_discover_tests(tiltsim_tests TEST_SPEC "${TILTSIM_LINEAR_TIME_TEST}"
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                     PROPERTIES TIMEOUT ${TILTSIM_LINEAR_TIME_LIMIT})

# The no-allocation check replaces the global operator new, so it has an executable of its own:
# nothing else in a test binary is counted or slowed by it.
add_executable(tiltsim_no_allocation_tests support/main.cpp unit/sim/test_no_allocation.cpp)
target_include_directories(tiltsim_no_allocation_tests PRIVATE ${PROJECT_SOURCE_DIR}/src support)
target_link_libraries(tiltsim_no_allocation_tests PRIVATE tiltsim_core fmt::fmt Catch2::Catch2 tiltsim_options)
target_compile_definitions(tiltsim_no_allocation_tests PRIVATE
  TILTSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(tiltsim_no_allocation_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# Command-line tests run the real binary (tests/cli/basics_test.sh).
add_test(NAME cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/basics_test.sh $<TARGET_FILE:tiltsim>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# Batch workflows through the real binary and scripts (each prints "N passed, M failed").
foreach(name set diff summary sweep plot progress batch batch_faults abort inputs feedback)
  add_test(NAME ${name} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/${name}_test.sh $<TARGET_FILE:tiltsim>
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()

# Output files: clashes, links, temporaries, modes, devices, ulimit -f, signals (outputs_test.sh).
add_test(NAME outputs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/outputs_test.sh $<TARGET_FILE:tiltsim>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# Golden regression test per shipped scenario (tests/golden/settings.sh lists them and the tolerance).
foreach(scenario hover roll_hover paper_pitch18 open_loop_climb)
  add_test(NAME golden_${scenario}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/golden_test.sh $<TARGET_FILE:tiltsim> ${scenario}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()
add_test(NAME cli_trim COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/trim_test.sh $<TARGET_FILE:tiltsim>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME cli_independent_tilts
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/independent_tilts_test.sh $<TARGET_FILE:tiltsim>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# Verification suite (tests/verification): cases with independent references, asserted by
# tiltsim_verification and printed by verification_report (docs/model.md).
add_library(tiltsim_verification_cases STATIC verification/verification_cases.cpp)
target_link_libraries(tiltsim_verification_cases PUBLIC tiltsim_core PRIVATE tiltsim_options)
target_include_directories(tiltsim_verification_cases PUBLIC support)
target_compile_definitions(tiltsim_verification_cases PRIVATE TILTSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(tiltsim_verification
  support/main.cpp
  verification/test_free_fall.cpp
  verification/test_linear_drag.cpp
  verification/test_tumbling_brick.cpp
  verification/test_convergence.cpp
  verification/test_actuator_response.cpp
  verification/test_every_model.cpp
  verification/test_full_pose.cpp
  verification/test_wind.cpp
)
target_link_libraries(tiltsim_verification PRIVATE tiltsim_verification_cases Catch2::Catch2 tiltsim_options)
target_compile_definitions(tiltsim_verification PRIVATE TILTSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(tiltsim_verification TEST_PREFIX "verification: " WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

add_executable(verification_report verification/verification_report.cpp)
target_link_libraries(verification_report PRIVATE tiltsim_verification_cases fmt::fmt tiltsim_options)

# Command-line checks of the model-fidelity features (tests/cli/model_test.sh).
add_test(NAME cli_model COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/model_test.sh $<TARGET_FILE:tiltsim>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_subdirectory(bad_inputs)
add_subdirectory(integrity)

# Installation and packaging (tests/install/): `cmake --install` into a temporary prefix and the
# consumer example built against it; the Debian packages (cpack -G DEB, extracted with
# dpkg-deb -x, never installed); the bash completion against every subcommand's --help.
add_test(NAME install COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh
         $<TARGET_FILE:tiltsim> ${PROJECT_BINARY_DIR} ${CMAKE_CXX_COMPILER}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME deb COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/deb_test.sh
         $<TARGET_FILE:tiltsim> ${PROJECT_BINARY_DIR} ${CMAKE_CXX_COMPILER}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(deb PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME completion COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/completion_test.sh
         $<TARGET_FILE:tiltsim> WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# Debian's python3, where python3-jsonschema and python3-yaml install (another python3 may come
# first on PATH).
if(EXISTS /usr/bin/python3)
  set(TILTSIM_TEST_PYTHON /usr/bin/python3)
else()
  set(TILTSIM_TEST_PYTHON python3)
endif()
# The JSON Schemas (schemas/, `tiltsim schema`): committed = generated, shipped files validate,
# bad-input cases about keys, types and ranges fail (python3-jsonschema; skipped without it).
add_test(NAME schema COMMAND ${TILTSIM_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/schema/schema_test.py
                             $<TARGET_FILE:tiltsim> ${PROJECT_SOURCE_DIR}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(schema PROPERTIES SKIP_RETURN_CODE 77)
