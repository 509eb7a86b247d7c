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
