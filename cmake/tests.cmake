# tests/: one GoogleTest binary per source folder, every *_test.cpp in it, linking only what it
# tests.
find_package(GTest REQUIRED)
include(GoogleTest)

function(qs_test_binary name dir)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/${dir}/*_test.cpp)
  if(NOT srcs)
    return()
  endif()
  add_executable(${name} ${srcs})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE QS_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                             QS_BINARY_DIR="${CMAKE_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endfunction()

qs_test_binary(core_tests core qs::core)
qs_test_binary(sim_tests sim qs::io)      # the procedures, run from scenario files
qs_test_binary(io_tests io qs::io)
qs_test_binary(study_tests study qs::study)
qs_test_binary(cli_tests cli qs::io)      # runs build/quicksand
add_dependencies(cli_tests quicksand)
if(QS_WITH_RENDER)
  qs_test_binary(render_tests render qs::render qs::headless qs::bench)
  qs_test_binary(view_tests view qs::view)
  qs_test_binary(headless_tests headless qs::headless)
  add_dependencies(headless_tests quicksand)  # the film test runs build/quicksand
  qs_test_binary(gui_tests gui qs::gui qs::headless)  # the window test runs build/quicksand gui under xvfb-run
  add_dependencies(gui_tests quicksand)
endif()
# dist/: one binary run under mpirun at 1, 2, 3 and 4 ranks (tests/dist/main.cpp starts MPI);
# every rank count must give the one-process bits. One OpenMP thread per rank: the ranks share
# the two cores.
if(QS_WITH_MPI)
  file(GLOB QS_DIST_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/dist/*.cpp)
  add_executable(dist_tests ${QS_DIST_TEST_SOURCES})
  target_link_libraries(dist_tests PRIVATE qs::dist qs::io GTest::gtest)
  target_compile_definitions(dist_tests PRIVATE QS_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                QS_BINARY_DIR="${CMAKE_BINARY_DIR}")
  foreach(ranks 1 2 3 4)
    add_test(NAME Dist.Ranks${ranks}
             COMMAND ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe
                     ${MPIEXEC_NUMPROC_FLAG} ${ranks} $<TARGET_FILE:dist_tests>)
    set_tests_properties(Dist.Ranks${ranks} PROPERTIES TIMEOUT 900 PROCESSORS 2
                         ENVIRONMENT "OMP_NUM_THREADS=1")
  endforeach()
endif()
# `quicksand run` under mpirun: the pour (the packing into water), the coupled cyclic test with
# a checkpoint written on 4 ranks and resumed on 3, 2 and 1, and sand boiling through its
# injection, each the one-process run's bytes.
if(QS_WITH_MPI)
  set(QS_RUN_SHARED ${CMAKE_SOURCE_DIR}/tests/dist/run_shared.sh $<TARGET_FILE:quicksand>)
  add_test(NAME Dist.RunPacking COMMAND ${QS_RUN_SHARED} packing 0.04 2 4)
  add_test(NAME Dist.RunCyclicTorsion COMMAND ${QS_RUN_SHARED} demo 0.05 2 3 4 -- 0.06)
  add_test(NAME Dist.RunSandBoiling COMMAND ${QS_RUN_SHARED} sand-boiling 0.03 2 3)
  # The demo specimen boiling with its solves stopped at 5 iterations (most steps' then stop
  # short of the tolerance), through the injection's start (a new model, dealt anew): still the
  # one-process bytes, and told alike.
  add_test(NAME Dist.RunCappedSolvesAreTold COMMAND ${QS_RUN_SHARED} demo 0.03 2)
  set_tests_properties(Dist.RunCappedSolvesAreTold PROPERTIES ENVIRONMENT
                       "QS_SET=scenario.procedure=sand-boiling water.solver_max_iterations=5;QS_CAPPED=1")
  set_tests_properties(Dist.RunPacking Dist.RunCyclicTorsion Dist.RunSandBoiling
                       Dist.RunCappedSolvesAreTold PROPERTIES TIMEOUT 900 PROCESSORS 2)
endif()
