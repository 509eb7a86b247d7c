# app/: the program, one library per job (docs/design.md). Each folder's library links only what
# that job needs; libraries come from Debian's packages (scripts/deps installs them).
#   sim/      simulation make/advance, procedure control, live parameters, measurement: core only
#   io/       scenario files, checkpoints, the specimen cache, CSV, VTK, PNG, atomic files
#   view/     the quantity table, the scene builder, picking (needs render/)
#   headless/ the OSMesa context and the frame recorder
#   gui/      the window: GLFW + Dear ImGui, the physics thread, panels, plots, keys
#   study/    several runs side by side: ensembles of realisations and the validation report
#   cli/      the command line, one file per subcommand (the quicksand executable)
find_package(CLI11 CONFIG REQUIRED)
find_package(tomlplusplus REQUIRED)
if(QS_WITH_VTK)
  find_package(VTK REQUIRED COMPONENTS IOXML IOXMLParser CommonCore CommonDataModel)
endif()

function(qs_app_library name dir)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${dir}/*.cpp)
  add_library(${name} STATIC ${srcs})
  target_include_directories(${name} PUBLIC ${CMAKE_SOURCE_DIR})
endfunction()

# ---- sim: no files, no GL ----
qs_app_library(quicksand_sim app/sim)
add_library(qs::sim ALIAS quicksand_sim)
target_link_libraries(quicksand_sim PUBLIC qs::core)

# ---- io ----
file(GLOB QS_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/io/*.cpp)
if(NOT QS_WITH_VTK)
  list(REMOVE_ITEM QS_IO_SOURCES ${CMAKE_SOURCE_DIR}/app/io/vtk_writer.cpp)
endif()
if(NOT QS_WITH_RENDER)  # PNG frames need the renderer's image
  list(REMOVE_ITEM QS_IO_SOURCES ${CMAKE_SOURCE_DIR}/app/io/png_writer.cpp)
endif()
add_library(quicksand_io STATIC ${QS_IO_SOURCES})
add_library(qs::io ALIAS quicksand_io)
target_include_directories(quicksand_io PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(quicksand_io PUBLIC qs::sim tomlplusplus::tomlplusplus)
target_compile_definitions(quicksand_io PRIVATE QS_ASSETS_DIR="${CMAKE_SOURCE_DIR}/assets")
# The engine's source hash, for the packed-specimen cache key (cmake/engine_hash.cmake).
file(GLOB QS_ENGINE_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/core/*.cpp ${CMAKE_SOURCE_DIR}/core/*.h)
set(QS_ENGINE_HASH_H ${CMAKE_BINARY_DIR}/generated/engine_hash.h)
add_custom_command(OUTPUT ${QS_ENGINE_HASH_H} ${CMAKE_BINARY_DIR}/generated/engine_hash.stamp
                   COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_SOURCE_DIR}/core -DOUT=${QS_ENGINE_HASH_H}
                           -P ${CMAKE_SOURCE_DIR}/cmake/engine_hash.cmake
                   COMMAND ${CMAKE_COMMAND} -E touch ${CMAKE_BINARY_DIR}/generated/engine_hash.stamp
                   DEPENDS ${QS_ENGINE_FILES} ${CMAKE_SOURCE_DIR}/cmake/engine_hash.cmake)
add_custom_target(quicksand_engine_hash DEPENDS ${CMAKE_BINARY_DIR}/generated/engine_hash.stamp)
add_dependencies(quicksand_io quicksand_engine_hash)
target_include_directories(quicksand_io PRIVATE ${CMAKE_BINARY_DIR}/generated)
if(QS_WITH_VTK)
  target_link_libraries(quicksand_io PUBLIC ${VTK_LIBRARIES})
  target_compile_definitions(quicksand_io PUBLIC QS_HAVE_VTK=1)
else()
  target_compile_definitions(quicksand_io PUBLIC QS_HAVE_VTK=0)
endif()

# ---- bench/: the bed benchmark against LAMMPS and the renderer's benchmark ----
file(GLOB QS_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*.cpp)
if(NOT QS_WITH_RENDER)
  list(REMOVE_ITEM QS_BENCH_SOURCES ${CMAKE_SOURCE_DIR}/bench/render_bench.cpp)
endif()
add_library(quicksand_bench STATIC ${QS_BENCH_SOURCES})
add_library(qs::bench ALIAS quicksand_bench)
target_include_directories(quicksand_bench PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(quicksand_bench PUBLIC qs::sim)
if(QS_WITH_MPI)
  target_link_libraries(quicksand_bench PUBLIC qs::dist)  # the bench under mpirun
endif()

# ---- study: ensembles and the validation, over child runs of the program ----
qs_app_library(quicksand_study app/study)
add_library(qs::study ALIAS quicksand_study)
target_link_libraries(quicksand_study PUBLIC qs::io)

# ---- cli: the program ----
file(GLOB QS_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/cli/*.cpp)
add_executable(quicksand ${QS_CLI_SOURCES})
target_link_libraries(quicksand PRIVATE qs::study qs::io qs::bench CLI11::CLI11)
if(QS_WITH_MPI)
  target_link_libraries(quicksand PRIVATE qs::dist)
endif()
