# app/gui: the window. GLFW 3.3 and Dear ImGui 1.86 from Debian (libimgui-dev's static library
# already holds the GLFW and OpenGL3 backends; the OpenGL3 backend loads GL itself through
# libGL/GLX, which is right inside a GLFW/GLX window).
find_package(glfw3 3.3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(QS_IMGUI REQUIRED IMPORTED_TARGET imgui)
qs_app_library(quicksand_gui app/gui)
add_library(qs::gui ALIAS quicksand_gui)
target_link_libraries(quicksand_gui PUBLIC qs::view qs::io glfw PkgConfig::QS_IMGUI ${CMAKE_DL_LIBS}
                                           Threads::Threads)
target_link_libraries(quicksand PRIVATE qs::gui)
target_compile_definitions(quicksand PRIVATE QS_WITH_GUI=1)
