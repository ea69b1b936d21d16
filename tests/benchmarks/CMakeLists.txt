# Every bench_*.cpp here becomes its own Google Benchmark binary. They are not
# CTest tests (speed is never asserted in a test); run them with
#   cmake --build --preset release --target benchmarks && build/release/tests/benchmarks/bench_<name>
find_package(benchmark REQUIRED)
pkg_check_modules(KDL REQUIRED IMPORTED_TARGET orocos-kdl)
add_custom_target(benchmarks)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src IN LISTS bench_sources)
  get_filename_component(name ${src} NAME_WE)
  if((name STREQUAL "bench_recorder" OR name STREQUAL "bench_login") AND NOT TARGET ulel_database)
    continue()  # needs ulel::database
  endif()
  # The GUI's benchmarks: ulel::gui, their own main() with a QApplication (offscreen).
  if(name STREQUAL "bench_review" OR name MATCHES "^bench_gui_")
    if(TARGET ulel_gui)
      add_executable(${name} ${src})
      target_link_libraries(${name} PRIVATE ulel::gui benchmark::benchmark ulel::project_options)
      add_dependencies(benchmarks ${name})
    endif()
    continue()
  endif()
  add_executable(${name} ${src})
  if(name STREQUAL "bench_recorder" OR name STREQUAL "bench_login")
    target_link_libraries(${name} PRIVATE ulel::database)
  endif()
  target_link_libraries(${name} PRIVATE ulel::core ulel::hardware PkgConfig::KDL
                                        benchmark::benchmark benchmark::benchmark_main ulel::project_options)
  add_dependencies(benchmarks ${name})
endforeach()
