# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.25)
project(rrr-sim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
option(RRR_WERROR "Treat warnings as errors" OFF)
option(RRR_BUILD_TESTS "Build the Catch2 test suite" ON)
option(RRR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RRR_TSAN "Build with ThreadSanitizer (scripts/test.sh --tsan)" OFF)
option(RRR_FUZZ "Build the libFuzzer targets (clang only; see scripts/fuzz.sh)" OFF)
# Every rrr-sim process pays the dynamic loader for its shared libraries before it does any
# work: SUNDIALS' two integrator libraries, yaml-cpp and the C++ runtime were about a quarter
# of `rrr-sim --version` (docs/performance.md). Debian's -dev packages ship their static
# archives, so rrr-sim links them in; NLopt (C, shared only in Debian), libm and libc stay
# shared. The sanitizer builds keep the shared C++ runtime their run-time libraries expect.
option(RRR_STATIC_DEPS "Link SUNDIALS, yaml-cpp and the C++ runtime into rrr-sim statically" ON)

# All dependencies come from Debian's packages (scripts/setup.sh installs them).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6.4 REQUIRED)
find_package(NLopt 2.7 REQUIRED)
find_package(yaml-cpp 0.7 REQUIRED)
# A target with the property RRR_SHARED_DEPS (the Python module, a shared object, which cannot
# hold Debian's non-PIC archives) links the shared libraries instead, whatever RRR_STATIC_DEPS.
set(RRR_SHARED_HEAD "$<BOOL:$<TARGET_PROPERTY:RRR_SHARED_DEPS>>")
if(RRR_STATIC_DEPS)
  set(RRR_SUNDIALS_LINK static)
  # SUNDIALS 6.4's export links its static dense linear solver to the *shared* dense matrix
  # (SUNDIALSTargets.cmake); the static one it needs is linked anyway, but a link that keeps
  # every listed library (the sanitizer build's) would load the shared one after all.
  set_property(TARGET SUNDIALS::sunlinsoldense_static PROPERTY INTERFACE_LINK_LIBRARIES
               "$<LINK_ONLY:-lm>;SUNDIALS::sunmatrixdense_static")
  # yaml-cpp's CMake package exports the shared library only; its archive sits beside it
  # (searched there alone, so that another installation's archive is never mixed in).
  get_target_property(RRR_YAML_CPP_SHARED yaml-cpp LOCATION)
  get_filename_component(RRR_YAML_CPP_DIR "${RRR_YAML_CPP_SHARED}" DIRECTORY)
  find_library(RRR_YAML_CPP_ARCHIVE NAMES libyaml-cpp.a HINTS "${RRR_YAML_CPP_DIR}"
               NO_DEFAULT_PATH REQUIRED)
  add_library(rrr_yaml_cpp INTERFACE)
  target_link_libraries(rrr_yaml_cpp INTERFACE
                        "$<IF:${RRR_SHARED_HEAD},yaml-cpp,${RRR_YAML_CPP_ARCHIVE}>")
  target_include_directories(rrr_yaml_cpp SYSTEM INTERFACE
                             $<TARGET_PROPERTY:yaml-cpp,INTERFACE_INCLUDE_DIRECTORIES>)
else()
  set(RRR_SUNDIALS_LINK shared)
  add_library(rrr_yaml_cpp INTERFACE)
  target_link_libraries(rrr_yaml_cpp INTERFACE yaml-cpp)
endif()
find_package(CLI11 2.1 REQUIRED)
find_package(Threads REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic)
if(RRR_WERROR)
  add_compile_options(-Werror)
endif()
if(RRR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(RRR_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
if(RRR_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/python.cmake)

# The embedded default config is configs/paper.yaml itself, so the two can never differ.
file(READ ${CMAKE_SOURCE_DIR}/configs/paper.yaml RRR_PAPER_YAML)
configure_file(${CMAKE_SOURCE_DIR}/src/io/embedded_config.cpp.in
               ${CMAKE_BINARY_DIR}/generated/embedded_config.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${CMAKE_SOURCE_DIR}/configs/paper.yaml)

# The page of `rrr-sim report` is share/report/report.html with its script's six parts joined
# in (in this order: they share one scope), compiled in as raw string pieces (each under ISO
# C++'s 65536-character limit for one literal).
set(RRR_REPORT_PARTS base time_plots viewer xy_plot tune front)
file(READ ${CMAKE_SOURCE_DIR}/share/report/report.html RRR_REPORT_HTML)
set(RRR_REPORT_SCRIPT "")
set(RRR_REPORT_FILES ${CMAKE_SOURCE_DIR}/share/report/report.html)
foreach(RRR_PART ${RRR_REPORT_PARTS})
  file(READ ${CMAKE_SOURCE_DIR}/share/report/${RRR_PART}.js RRR_PART_TEXT)
  string(APPEND RRR_REPORT_SCRIPT "${RRR_PART_TEXT}")
  list(APPEND RRR_REPORT_FILES ${CMAKE_SOURCE_DIR}/share/report/${RRR_PART}.js)
endforeach()
string(REPLACE "/* @RRR_REPORT_SCRIPT@ */" "${RRR_REPORT_SCRIPT}" RRR_REPORT_HTML
       "${RRR_REPORT_HTML}")
string(LENGTH "${RRR_REPORT_HTML}" RRR_REPORT_LENGTH)
set(RRR_REPORT_PIECES "")
foreach(RRR_AT RANGE 0 ${RRR_REPORT_LENGTH} 30000)
  string(SUBSTRING "${RRR_REPORT_HTML}" ${RRR_AT} 30000 RRR_PIECE)
  string(APPEND RRR_REPORT_PIECES "R\"rrr_html(${RRR_PIECE})rrr_html\",\n")
endforeach()
configure_file(${CMAKE_SOURCE_DIR}/src/io/report_template.cpp.in
               ${CMAKE_BINARY_DIR}/generated/report_template.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${RRR_REPORT_FILES})

# One library per layer; dependencies flow one way: model -> control -> sim -> tuning -> io -> app.
add_library(rrr_model src/model/kinematics.cpp src/model/forward_kinematics.cpp src/model/workspace.cpp
                      src/model/joint_acceleration.cpp
                      src/model/dynamics.cpp)
target_include_directories(rrr_model PUBLIC include)
target_link_libraries(rrr_model PUBLIC Eigen3::Eigen)

add_library(rrr_control src/control/trajectory.cpp src/control/reference.cpp
                        src/control/fis.cpp src/control/inference_system.cpp
                        src/control/inference_system_eval.cpp
                        src/control/membership.cpp src/control/exact_centroid.cpp
                        src/control/hedge.cpp
                        src/control/sampled_defuzzifier.cpp
                        src/control/controllers.cpp src/control/control_law.cpp
                        src/control/scheduled_pid.cpp src/control/fis_ranges.cpp
                        src/control/sensing.cpp)
target_link_libraries(rrr_control PUBLIC rrr_model)

add_library(rrr_sim src/sim/simulator.cpp src/sim/right_hand_side.cpp src/sim/integrators.cpp
                    src/sim/linear_combination.cpp src/sim/metrics.cpp
                    src/sim/huge_page_allocator.cpp)
set(RRR_SUNDIALS_TARGETS "")
foreach(lib arkode cvode nvecserial sunmatrixdense sunlinsoldense sunnonlinsolfixedpoint)
  list(APPEND RRR_SUNDIALS_TARGETS
       "$<IF:${RRR_SHARED_HEAD},SUNDIALS::${lib}_shared,SUNDIALS::${lib}_${RRR_SUNDIALS_LINK}>")
endforeach()
target_link_libraries(rrr_sim PUBLIC rrr_control PRIVATE ${RRR_SUNDIALS_TARGETS})

add_library(rrr_tuning src/tuning/level1.cpp src/tuning/ga.cpp src/tuning/breakpoint_problem.cpp
                       src/tuning/threaded_evaluator.cpp src/tuning/nlopt_search.cpp
                       src/tuning/scenario.cpp src/tuning/caching_evaluator.cpp
                       src/tuning/ga_operators.cpp src/tuning/auglag.cpp
                       src/tuning/tuned_genes.cpp src/tuning/pattern_search.cpp
                       src/tuning/actuator_genes.cpp
                       src/tuning/mf_genes.cpp src/tuning/rule_genes.cpp)
target_link_libraries(rrr_tuning PUBLIC rrr_sim NLopt::nlopt Threads::Threads)
# The MPI backend of the tuning's evaluator, when MPI is there (Debian: libopenmpi-dev).
find_package(MPI COMPONENTS CXX QUIET)
option(RRR_MPI "Build the MPI evaluator when MPI is found" ON)
if(MPI_CXX_FOUND AND RRR_MPI)
  # Only a module links Open MPI; rrr-sim loads it when a launcher started it, so that a plain
  # process does not load Open MPI's libraries (include/rrr/tuning/mpi_transport.hpp).
  include(GNUInstallDirs)
  set(RRR_MPI_MODULE_DIR ${CMAKE_INSTALL_LIBDIR}/rrr-sim)
  file(RELATIVE_PATH RRR_MPI_MODULE_FROM_BIN /${CMAKE_INSTALL_BINDIR} /${RRR_MPI_MODULE_DIR})
  add_library(rrr_mpi MODULE src/tuning/mpi_transport.cpp)
  target_include_directories(rrr_mpi PRIVATE include)
  target_link_libraries(rrr_mpi PRIVATE MPI::MPI_CXX)
  set_target_properties(rrr_mpi PROPERTIES PREFIX "" OUTPUT_NAME rrr-sim-mpi
                                           LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  target_sources(rrr_tuning PRIVATE src/tuning/mpi_evaluator.cpp)
  set_source_files_properties(src/tuning/mpi_evaluator.cpp PROPERTIES COMPILE_DEFINITIONS
                              RRR_MPI_MODULE_FROM_BIN="${RRR_MPI_MODULE_FROM_BIN}")
  target_link_libraries(rrr_tuning PUBLIC ${CMAKE_DL_LIBS})
  target_compile_definitions(rrr_tuning PUBLIC RRR_HAVE_MPI)
  message(STATUS "rrr-sim: MPI found, building the MPI evaluator")
endif()

add_library(rrr_io
            src/io/actuator_config.cpp
            src/io/actuator_tuning.cpp
            src/io/c_export.cpp
            src/io/c_export_header.cpp
            src/io/config_check_names.cpp
            src/io/config_check_work.cpp
            src/io/config_checks.cpp
            src/io/config_checks_control.cpp
            src/io/config_genes.cpp
            src/io/config_keys.cpp
            src/io/config_overrides.cpp
            src/io/config_read_archive.cpp
            src/io/config_reader.cpp
            src/io/config_walker.cpp
            src/io/config_writer.cpp
            src/io/csv.cpp
            src/io/fis_export.cpp
            src/io/fis_import.cpp
            src/io/fis_import_common.cpp
            src/io/fis_import_fis.cpp
            src/io/fis_import_fll.cpp
            src/io/make_trajectory.cpp
            src/io/model_overrides.cpp src/io/fis_inputs.cpp
            src/io/output_files.cpp
            src/io/output_folder.cpp
            src/io/output_lock.cpp
            src/io/output_manifest.cpp
            src/io/output_paths.cpp
            src/io/output_writes.cpp
            src/io/report_folder.cpp
            src/io/results.cpp
            src/io/search_needs.cpp
            src/io/summary_json.cpp
            src/io/text_sink.cpp
            src/io/tuned_parameters.cpp
            ${CMAKE_BINARY_DIR}/generated/report_template.cpp
            ${CMAKE_BINARY_DIR}/generated/embedded_config.cpp)
target_link_libraries(rrr_io PUBLIC rrr_tuning rrr_yaml_cpp)
target_compile_definitions(rrr_io PUBLIC RRR_VERSION="${PROJECT_VERSION}")

# The application: one assembly step from a validated config, `run` and `tune` over it.
add_library(rrr_app src/app/assembly.cpp src/app/run_controller.cpp src/app/level1.cpp
                    src/app/control_terms.cpp
                    src/app/summary_table.cpp src/app/run.cpp src/app/run_tables.cpp src/app/tune.cpp src/app/pareto.cpp
                    src/app/tune/history.cpp src/app/tune/checkpoint.cpp
                    src/app/tune/evaluator_backend.cpp src/app/tune/search_ga.cpp
                    src/app/tune/search_nlopt.cpp src/app/tune/progress.cpp
                    src/app/tune/tuned_files.cpp
                    src/app/fis_picture.cpp src/app/report.cpp src/app/report/view_run.cpp
                    src/app/report/run_page.cpp src/app/report/tune_pages.cpp
                    src/app/report/controller_notes.cpp src/app/report/tune_start.cpp
                    src/app/tune_subject.cpp)
target_link_libraries(rrr_app PUBLIC rrr_io)

add_executable(rrr-sim src/cli/main.cpp src/cli/cmd_run.cpp src/cli/cmd_tune.cpp src/cli/interrupt.cpp src/cli/cmd_workspace.cpp src/cli/cmd_kinematics.cpp
                       src/cli/cmd_fis.cpp src/cli/fis_points.cpp src/cli/cmd_config.cpp src/cli/cmd_report.cpp)
target_link_libraries(rrr-sim PRIVATE rrr_app CLI11::CLI11)
set(RRR_STATIC_RUNTIME OFF)
if(RRR_STATIC_DEPS AND NOT RRR_SANITIZE AND NOT RRR_TSAN AND NOT RRR_FUZZ)
  set(RRR_STATIC_RUNTIME ON)
  # The MPI module's interface is a table of C functions (mpi_transport.hpp): no C++ object
  # crosses into the module, which links its own shared C++ runtime.
  target_link_options(rrr-sim PRIVATE -static-libstdc++ -static-libgcc)
endif()
if(TARGET rrr_mpi)
  add_dependencies(rrr-sim rrr_mpi)
endif()

if(RRR_PYTHON_BUILD)
  add_subdirectory(python)
endif()

# Benchmarks (Google Benchmark) are built when the library is there; never part of the tests.
# scripts/setup.sh turns them off (and on with --test).
option(RRR_BUILD_BENCH "Build the kernel benchmarks rrr-bench (when Google Benchmark is found)" ON)
if(RRR_BUILD_BENCH)
  find_package(benchmark QUIET)
endif()
if(RRR_BUILD_BENCH AND benchmark_FOUND)
  add_executable(rrr-bench bench/bench.cpp bench/bench_controllers.cpp bench/bench_fis_inputs.cpp)
  target_link_libraries(rrr-bench PRIVATE rrr_app benchmark::benchmark)
endif()

if(RRR_FUZZ)
  foreach(target config set csv fis fll)
    add_executable(fuzz_${target} tests/fuzz/fuzz_${target}.cpp)
    target_link_libraries(fuzz_${target} PRIVATE rrr_app)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

if(RRR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# `cmake --install`, the man page, bash completion and `cpack -G DEB`.
include(cmake/install.cmake)
