# render/: the OpenGL 3.3 renderer (no GL library linked: entry points come from the context);
# app/view (the scene builder, the quantity table, picking) and app/headless (the OSMesa context,
# the frame recorder) on top of it.
file(GLOB QS_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/render/*.cpp)
add_library(quicksand_render STATIC ${QS_RENDER_SOURCES})
add_library(qs::render ALIAS quicksand_render)
# Eigen only: the scene is plain data; app/view turns core state into it.
target_link_libraries(quicksand_render PUBLIC Eigen3::Eigen)
target_include_directories(quicksand_render PUBLIC ${CMAKE_SOURCE_DIR})

find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_path(QS_STB_INCLUDE stb/stb_image_write.h REQUIRED)
target_include_directories(quicksand_io PRIVATE ${QS_STB_INCLUDE})
# The canvas's TrueType text (render/canvas.cpp) comes from the same package.
target_include_directories(quicksand_render PRIVATE ${QS_STB_INCLUDE})

qs_app_library(quicksand_view app/view)
add_library(qs::view ALIAS quicksand_view)
target_link_libraries(quicksand_view PUBLIC qs::sim qs::render)

qs_app_library(quicksand_headless app/headless)
add_library(qs::headless ALIAS quicksand_headless)
target_link_libraries(quicksand_headless PUBLIC qs::view qs::io PkgConfig::OSMESA)

target_link_libraries(quicksand_bench PUBLIC qs::headless)
target_link_libraries(quicksand PRIVATE qs::headless)
target_compile_definitions(quicksand PRIVATE QS_WITH_RENDER=1)
