cmake_minimum_required(VERSION 3.25)
project(ulel VERSION 0.1.0 DESCRIPTION "ULEL upper-limb exoskeleton therapy station" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(ULEL_BUILD_TESTS "Build the GoogleTest suites" ON)
option(ULEL_BUILD_BENCHMARKS "Build the Google Benchmark binaries" ON)
option(ULEL_BUILD_GUI "Build the Qt Widgets GUI and translations" ON)
option(ULEL_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(ULEL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ULEL_CHECK_RT_MALLOC "Define EIGEN_RUNTIME_NO_MALLOC so tests can assert that RT paths do not allocate" ON)

# ---- Project-wide options as INTERFACE targets, linked PRIVATE (fmt / cmake_template style) ----
add_library(ulel_warnings INTERFACE)
add_library(ulel::warnings ALIAS ulel_warnings)
target_compile_options(ulel_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Wnon-virtual-dtor
  -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion
  -Wformat=2 -Wimplicit-fallthrough
  $<$<BOOL:${ULEL_WARNINGS_AS_ERRORS}>:-Werror>)

add_library(ulel_sanitizers INTERFACE)
add_library(ulel::sanitizers ALIAS ulel_sanitizers)
if(ULEL_SANITIZE)
  target_compile_options(ulel_sanitizers INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                   -fno-sanitize-recover=undefined)
  target_link_options(ulel_sanitizers INTERFACE -fsanitize=address,undefined)
endif()

add_library(ulel_project_options INTERFACE)
add_library(ulel::project_options ALIAS ulel_project_options)
target_link_libraries(ulel_project_options INTERFACE ulel_warnings ulel_sanitizers)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(PkgConfig REQUIRED)

add_subdirectory(core)
add_subdirectory(hardware)
add_subdirectory(protocols)
add_subdirectory(database)
add_subdirectory(app)

if(ULEL_BUILD_TESTS OR ULEL_BUILD_BENCHMARKS)
  enable_testing()
  add_subdirectory(tests)
endif()
