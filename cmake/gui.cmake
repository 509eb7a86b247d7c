# The window (app/cli_gui.cpp, app/gui_*.cpp, app/glfw_context.cpp, app/sim_thread.cpp): GLFW 3.3
# and Dear ImGui 1.86 from Debian (libimgui-dev's static library already holds the GLFW and
# OpenGL3 backends; the OpenGL3 backend loads GL itself through libGL/GLX, which is right inside
# a GLFW/GLX window). Linked into qs::app, which holds every app/*.cpp.
find_package(glfw3 3.3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(QS_IMGUI REQUIRED IMPORTED_TARGET imgui)
target_link_libraries(quicksand_app PUBLIC glfw PkgConfig::QS_IMGUI ${CMAKE_DL_LIBS} Threads::Threads)
target_compile_definitions(quicksand_app PUBLIC QS_WITH_GUI=1)
