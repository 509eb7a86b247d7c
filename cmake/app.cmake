# app/: the program. Libraries come from Debian's packages (scripts/deps installs them).
find_package(CLI11 CONFIG REQUIRED)

file(GLOB QS_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/*.cpp)
list(REMOVE_ITEM QS_APP_SOURCES ${CMAKE_SOURCE_DIR}/app/main.cpp)
add_library(quicksand_app STATIC ${QS_APP_SOURCES})
add_library(qs::app ALIAS quicksand_app)
target_link_libraries(quicksand_app PUBLIC qs::core CLI11::CLI11)

add_executable(quicksand ${CMAKE_SOURCE_DIR}/app/main.cpp)
target_link_libraries(quicksand PRIVATE qs::app)
