# app/: the program. Libraries come from Debian's packages (scripts/deps installs them).
find_package(CLI11 CONFIG REQUIRED)
find_package(tomlplusplus REQUIRED)
if(QS_WITH_VTK)
  find_package(VTK REQUIRED COMPONENTS IOXML IOXMLParser CommonCore CommonDataModel)
endif()

file(GLOB QS_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/*.cpp)
list(REMOVE_ITEM QS_APP_SOURCES ${CMAKE_SOURCE_DIR}/app/main.cpp)
if(NOT QS_WITH_RENDER)  # the headless frame path needs render/ and OSMesa (cmake/render.cmake)
  list(FILTER QS_APP_SOURCES EXCLUDE REGEX "/(osmesa_context|png_writer|frame_recorder|render_bench|scene_builder|glfw_context|gui_[a-z_]+)\\.cpp$")
endif()
if(NOT QS_WITH_VTK)
  list(REMOVE_ITEM QS_APP_SOURCES ${CMAKE_SOURCE_DIR}/app/vtk_writer.cpp)
endif()
add_library(quicksand_app STATIC ${QS_APP_SOURCES})
add_library(qs::app ALIAS quicksand_app)
# The engine's source hash, for the packed-specimen cache key (cmake/engine_hash.cmake).
file(GLOB QS_ENGINE_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/core/*.cpp ${CMAKE_SOURCE_DIR}/core/*.h)
set(QS_ENGINE_HASH_H ${CMAKE_BINARY_DIR}/generated/engine_hash.h)
add_custom_command(OUTPUT ${QS_ENGINE_HASH_H} ${CMAKE_BINARY_DIR}/generated/engine_hash.stamp
                   COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_SOURCE_DIR}/core -DOUT=${QS_ENGINE_HASH_H}
                           -P ${CMAKE_SOURCE_DIR}/cmake/engine_hash.cmake
                   COMMAND ${CMAKE_COMMAND} -E touch ${CMAKE_BINARY_DIR}/generated/engine_hash.stamp
                   DEPENDS ${QS_ENGINE_FILES} ${CMAKE_SOURCE_DIR}/cmake/engine_hash.cmake)
add_custom_target(quicksand_engine_hash DEPENDS ${CMAKE_BINARY_DIR}/generated/engine_hash.stamp)
add_dependencies(quicksand_app quicksand_engine_hash)
target_include_directories(quicksand_app PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(quicksand_app PUBLIC qs::core CLI11::CLI11 tomlplusplus::tomlplusplus)
target_compile_definitions(quicksand_app PRIVATE QS_ASSETS_DIR="${CMAKE_SOURCE_DIR}/assets")
if(QS_WITH_VTK)
  target_link_libraries(quicksand_app PUBLIC ${VTK_LIBRARIES})
  target_compile_definitions(quicksand_app PUBLIC QS_HAVE_VTK=1)
else()
  target_compile_definitions(quicksand_app PUBLIC QS_HAVE_VTK=0)
endif()

add_executable(quicksand ${CMAKE_SOURCE_DIR}/app/main.cpp)
target_link_libraries(quicksand PRIVATE qs::app)
