cmake_minimum_required(VERSION 3.20)
project(quicksand VERSION 0.1.0 LANGUAGES CXX)

# Release by default; determinism forbids fused multiply-add contraction and fast-math.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(QS_BUILD_TESTS "Build the GoogleTest suite" ON)
option(QS_NATIVE "Tune for the build machine (-march=native)" OFF)
option(QS_WITH_RENDER "Build the OpenGL renderer, the OSMesa path and the window" ON)
option(QS_WITH_VTK "Write ParaView files with VTK" ON)

# -fno-math-errno lets sqrt compile to one instruction; it changes no result.
add_compile_options(-Wall -Wextra -ffp-contract=off -fno-fast-math -fno-math-errno)
if(QS_NATIVE)
  add_compile_options(-march=native)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(Threads REQUIRED)

# ---- core: the engine (Eigen + standard library only) ----
file(GLOB QS_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/core/*.cpp)
add_library(quicksand_core STATIC ${QS_CORE_SOURCES})
add_library(qs::core ALIAS quicksand_core)
target_include_directories(quicksand_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(quicksand_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)
target_compile_definitions(quicksand_core PUBLIC EIGEN_DONT_PARALLELIZE)
# The SIMD loops of the pair pass, the sphere splits and their locating (contact_force.cpp,
# sphere_split_lanes.cpp, pore_volume.cpp) compute both sides of each choice and keep one;
# -fno-trapping-math lets the compiler do so in vector lanes. It changes no value: floating-point
# exceptions are masked, and the unkept side's infinities are never used.
set_source_files_properties(${CMAKE_SOURCE_DIR}/core/contact_force.cpp
                            ${CMAKE_SOURCE_DIR}/core/sphere_split_lanes.cpp
                            ${CMAKE_SOURCE_DIR}/core/pore_volume.cpp
                            PROPERTIES COMPILE_OPTIONS -fno-trapping-math)

include(cmake/dist.cmake)
include(cmake/app.cmake)
if(QS_WITH_RENDER)
  include(cmake/render.cmake)
  include(cmake/gui.cmake)
endif()

if(QS_BUILD_TESTS)
  enable_testing()
  include(cmake/tests.cmake)
endif()
