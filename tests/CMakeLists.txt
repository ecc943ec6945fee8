# SPDX-License-Identifier: BSD-3-Clause
find_package(Catch2 2.13 REQUIRED)
include(Catch)
# One executable; the test files mirror src/'s layers (tests/model/ ... tests/cli/), each named
# after the unit it tests. Shared helpers: support.hpp, support/, config_faults.hpp.
add_executable(rrr-tests
               main.cpp
               app/test_fis_picture.cpp
               app/test_imported_controller.cpp
               app/test_pareto_tight_end.cpp
               app/test_per_actuator.cpp
               app/test_report.cpp
               app/test_report_files.cpp
               app/test_report_integral.cpp
               app/test_resume_inputs.cpp
               app/test_tune.cpp
               app/test_tune_any.cpp
               app/test_tune_checkpoint_faults.cpp
               app/test_tune_checkpoint_values.cpp
               app/test_tune_faults.cpp
               app/test_tune_fis_genes.cpp
               app/test_tune_fis_pid.cpp
               app/test_tune_rules_start.cpp
               app/test_tune_gains_by_type.cpp
               app/test_tune_infeasible.cpp
               app/test_tune_pareto.cpp
               app/test_tune_pareto_genes.cpp
               app/test_tune_per_actuator.cpp
               app/test_tune_problem.cpp
               app/test_tune_reference.cpp
               cli/test_checks.cpp
               cli/test_cli.cpp
               cli/test_cli_config.cpp
               cli/test_cli_process.cpp
               cli/test_fis_export_inputs.cpp
               cli/test_mpi.cpp
               cli/test_per_actuator_cli.cpp
               cli/test_pareto.cpp
               cli/test_search_needs.cpp
               cli/test_tune_names.cpp
               cli/test_work_bounds.cpp
               control/test_anti_windup.cpp
               control/test_control.cpp
               control/test_exact_centroid.cpp
               control/test_fis.cpp
               control/test_inference_no_grid.cpp
               control/test_inference_shapes.cpp
               control/test_inference_system.cpp
               control/test_sensing.cpp
               io/test_c_export.cpp
               io/test_c_export_fis.cpp
               io/test_c_export_schedule.cpp
               io/test_c_export_shapes.cpp
               io/test_config.cpp
               io/test_config_docs.cpp
               io/test_config_overrides.cpp
               io/test_config_schema.cpp
               io/test_config_walker.cpp
               io/test_control_config.cpp
               io/test_fis_inputs_config.cpp
               io/test_effective_set.cpp
               io/test_fis_export.cpp
               io/test_fis_import.cpp
               io/test_fis_import_limits.cpp
               io/test_fis_import_mutations.cpp
               io/test_fis_import_real.cpp
               io/test_fuzz_regressions.cpp
               io/test_integer_keys.cpp
               io/test_load_checks.cpp
               io/test_number_format.cpp
               io/test_output_files.cpp
               io/test_output_folder.cpp
               io/test_output_folder_plots.cpp
               io/test_output_folder_trees.cpp
               io/test_results.cpp
               io/test_torques_columns.cpp
               io/test_text_sink.cpp
               model/test_dynamics.cpp
               model/test_joint_acceleration.cpp
               model/test_kinematics.cpp
               model/test_solve3.cpp
               scripts/test_plot.cpp
               scripts/test_plot_folder.cpp
               scripts/test_scripts.cpp
               sim/test_allocation.cpp
               sim/test_control_terms.cpp
               sim/test_fis_inputs.cpp
               sim/test_fis_pid.cpp
               sim/test_huge_page_allocator.cpp
               sim/test_integrators.cpp
               sim/test_linear_combination.cpp
               sim/test_metrics.cpp
               sim/test_simulator.cpp
               sim/test_work_budget.cpp
               tuning/test_auglag.cpp
               tuning/test_exhaustive.cpp
               tuning/test_exhaustive_gains.cpp
               tuning/test_fis_genes.cpp
               tuning/test_fis_genes_config.cpp
               tuning/test_ga.cpp
               tuning/test_ga_operators.cpp
               tuning/test_gene_groups.cpp
               tuning/test_level1.cpp
               tuning/test_mf_gene_names.cpp
               tuning/test_pattern_search.cpp
               tuning/test_tuned_genes.cpp
               tuning/test_tuned_genes_pareto.cpp)
target_include_directories(rrr-tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rrr-tests PRIVATE rrr_app Catch2::Catch2 ${CMAKE_DL_LIBS})
catch_discover_tests(rrr-tests)
target_compile_definitions(rrr-tests PRIVATE
  RRR_SIM_BINARY="$<TARGET_FILE:rrr-sim>"
  RRR_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp")
# How rrr-sim was linked, for the test that checks what it loads (CMakeLists.txt).
if(RRR_STATIC_DEPS)
  target_compile_definitions(rrr-tests PRIVATE RRR_STATIC_DEPS)
endif()
if(RRR_STATIC_RUNTIME)
  target_compile_definitions(rrr-tests PRIVATE RRR_STATIC_RUNTIME)
endif()
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp)
add_dependencies(rrr-tests rrr-sim)
# The slow tests (minutes), opt-in, label `slow`: the exhaustive proofs of the tune on three
# cases here, the whole kill sweep below.
option(RRR_SLOW_TESTS "register the slow tests: the exhaustive tuning proofs, the whole kill sweep (ctest -L slow)" OFF)
if(RRR_SLOW_TESTS)
  add_test(NAME tuning.exhaustive COMMAND rrr-tests "[exhaustive]")
  set_tests_properties(tuning.exhaustive PROPERTIES LABELS slow)
endif()

# The installed tool and the Debian package (scripts run by bash; they reuse this build).
add_test(NAME install.prefix
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/tmp/install)
add_test(NAME install.deb
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deb_test.sh ${CMAKE_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/tmp/deb)
add_test(NAME scripts.figures
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/plot_figures_test.py $<TARGET_FILE:rrr-sim>
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/tmp/figures)
# LICENSE, the SPDX headers and the machine-readable copyright file.
add_test(NAME license COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/license_test.sh ${CMAKE_SOURCE_DIR})
# scripts/setup.sh waits for apt's and dpkg's locks (a scratch apt state: needs root).
add_test(NAME scripts.setup_lock
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/setup_lock_test.sh ${CMAKE_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/tmp/setup-lock)
set_tests_properties(scripts.setup_lock PROPERTIES SKIP_RETURN_CODE 77)
# The README's first command and plot.py on a fresh Debian 12 (debootstrap, a clean clone, apt's
# locks held for 30 s): root, network, ~20 min on 2 cores; opt-in (docs/setup.md).
option(RRR_NEWCOMER_TEST "register the fresh-machine test (tests/newcomer_test.sh, label slow)" OFF)
if(RRR_NEWCOMER_TEST)
  add_test(NAME scripts.newcomer
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/newcomer_test.sh
                   ${CMAKE_CURRENT_BINARY_DIR}/tmp/newcomer ${CMAKE_SOURCE_DIR})
  set_tests_properties(scripts.newcomer PROPERTIES LABELS slow SKIP_RETURN_CODE 77 TIMEOUT 5400)
endif()
add_test(NAME scripts.animation
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/animation_test.py $<TARGET_FILE:rrr-sim>
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/tmp/animation)

# A tune killed (SIGKILL, by strace's fault injection) at its file renames resumes to the
# uninterrupted run's files: a few renames of a plain, a --pareto and an NLopt tune here;
# every rename with -DRRR_SLOW_TESTS=ON (label slow), or tests/kill_sweep.sh RRR_SIM DIR --full.
add_test(NAME tune.kill_sweep
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kill_sweep.sh $<TARGET_FILE:rrr-sim>
                 ${CMAKE_CURRENT_BINARY_DIR}/tmp/kill-sweep)
if(RRR_SLOW_TESTS)
  add_test(NAME tune.kill_sweep.full
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kill_sweep.sh $<TARGET_FILE:rrr-sim>
                   ${CMAKE_CURRENT_BINARY_DIR}/tmp/kill-sweep-full --full)
  set_tests_properties(tune.kill_sweep.full PROPERTIES LABELS slow)
endif()

# The documentation against the program: docs/files.md's columns are the written headers, and
# every command README.md and docs/ show runs (tests/docs/*.py say what each checks and skips).
add_test(NAME docs.files
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs/files_test.py $<TARGET_FILE:rrr-sim>
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/tmp/docs-files)
# Imported controllers against the peer tools (tests/peers/fis_peers.py; 77 = peer missing).
foreach(peer fuzzylite octave debian)
  add_test(NAME peers.fis.${peer}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/peers/fis_peers.py $<TARGET_FILE:rrr-sim>
                   ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/tmp/peers-${peer} ${peer})
  set_tests_properties(peers.fis.${peer} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()
# A tuned system (tuned.fis, tuned.fll) read by the peers with tuned.yaml's surface.
foreach(peer fuzzylite octave)
  add_test(NAME peers.tuned.${peer}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/peers/tuned_peers.py $<TARGET_FILE:rrr-sim>
                   ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/tmp/peers-tuned-${peer} ${peer})
  set_tests_properties(peers.tuned.${peer} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()
add_test(NAME docs.commands
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs/commands_test.py $<TARGET_FILE:rrr-sim>
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/tmp/docs-commands)
# Every rrr-sim message the documents quote (as `"..."`) is in the source.
add_test(NAME docs.messages
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs/messages_test.py ${CMAKE_SOURCE_DIR})
# docs/performance.md's counts of right-hand sides and steps are today's.
add_test(NAME docs.performance_counts
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs/performance_counts_test.py $<TARGET_FILE:rrr-sim>
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/tmp/docs-performance-counts)
# Every figure README.md states is reproduced by `rrr-sim run`, an input, or a dated one-off.
add_test(NAME docs.readme_figures
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs/readme_figures_test.py $<TARGET_FILE:rrr-sim>
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/tmp/docs-readme-figures)

# `rrr-sim report`'s page in a real browser: Node's test runner, playwright-core (tests/report/,
# installed by scripts/setup.sh --test) and Debian's chromium. Screenshots stay in
# tmp/report/screenshots/.
find_program(RRR_NODE node)
if(RRR_NODE)
  add_test(NAME report.browser
           COMMAND ${RRR_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/report/report.test.mjs
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  # Without chromium or playwright-core (and not under CI) the tests print this and skip:
  # ctest then reads the test as skipped, not passed.
  set(RRR_REPORT_SKIPPED "report browser tests skipped: ")
  set_tests_properties(report.browser PROPERTIES ENVIRONMENT
    "RRR_SIM=$<TARGET_FILE:rrr-sim>;RRR_SCRATCH=${CMAKE_CURRENT_BINARY_DIR}/tmp/report"
    SKIP_REGULAR_EXPRESSION "${RRR_REPORT_SKIPPED}")
  # The skip itself: with no browser where RRR_CHROMIUM points, the tests say they skipped.
  add_test(NAME report.browser_skip
           COMMAND ${RRR_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/report/report.test.mjs
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(report.browser_skip PROPERTIES ENVIRONMENT
    "RRR_SIM=$<TARGET_FILE:rrr-sim>;RRR_SCRATCH=${CMAKE_CURRENT_BINARY_DIR}/tmp/report-skip;RRR_CHROMIUM=${CMAKE_CURRENT_BINARY_DIR}/no-chromium;CI=false"
    PASS_REGULAR_EXPRESSION "${RRR_REPORT_SKIPPED}")
elseif("$ENV{CI}" STREQUAL "true")
  message(FATAL_ERROR "rrr-sim: node not found (CI=true): scripts/setup.sh --test installs it")
else()
  message(STATUS "rrr-sim: node not found, the report's browser tests are not registered")
endif()

# The Python module's tests (tests/python/), when the module is built.
if(RRR_PYTHON_BUILD)
  add_subdirectory(python)
endif()
