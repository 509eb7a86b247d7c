# render/: the OpenGL 3.3 renderer (no GL library linked: entry points come from the context),
# the OSMesa context and the PNG writer in app/ (linked into quicksand_app here).
file(GLOB QS_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/render/*.cpp)
add_library(quicksand_render STATIC ${QS_RENDER_SOURCES})
add_library(qs::render ALIAS quicksand_render)
# Eigen only: the scene is plain data; app/scene_builder turns core state into it.
target_link_libraries(quicksand_render PUBLIC Eigen3::Eigen)
target_include_directories(quicksand_render PUBLIC ${CMAKE_SOURCE_DIR})

find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_path(QS_STB_INCLUDE stb/stb_image_write.h REQUIRED)

target_link_libraries(quicksand_app PUBLIC qs::render PkgConfig::OSMESA)
target_include_directories(quicksand_app PRIVATE ${QS_STB_INCLUDE})
target_compile_definitions(quicksand_app PUBLIC QS_WITH_RENDER=1)
