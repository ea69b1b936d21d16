# One GoogleTest executable per module, every test registered with CTest and
# labelled: "unit" by default, "integration" for the app-level suites, and
# additionally "slow" for tests whose suite name starts with "Slow", and "vcan" for
# tests whose suite name starts with "Vcan" (they need AF_CAN and vcan0/vcan1 and
# skip with a message elsewhere; run them under ../shared/tools/vcan-vm).
include(GoogleTest)
find_package(GTest REQUIRED)

# Every test's timeout (120 s, 600 s for the slow ones) is multiplied by this whole number. The dev preset
# raises it: Debug code under AddressSanitizer and UndefinedBehaviorSanitizer runs several times slower.
set(ULEL_TEST_TIMEOUT_SCALE 1 CACHE STRING "Multiplier (a whole number >= 1) for every test's timeout")
if(NOT ULEL_TEST_TIMEOUT_SCALE MATCHES "^[1-9][0-9]*$")
  message(FATAL_ERROR "ULEL_TEST_TIMEOUT_SCALE must be a whole number >= 1, not '${ULEL_TEST_TIMEOUT_SCALE}'")
endif()
math(EXPR ULEL_TEST_TIMEOUT_S "120 * ${ULEL_TEST_TIMEOUT_SCALE}")
math(EXPR ULEL_SLOW_TEST_TIMEOUT_S "600 * ${ULEL_TEST_TIMEOUT_SCALE}")

# Tests that take minutes only under the sanitizers (Debug + ASan/UBSan, the dev preset): there they are
# labelled "slow" too, with the slow timeout, so `ctest --preset dev` (which leaves the slow label out) stays
# within its time; `ctest --preset dev -L slow` runs them. Measured in the dev build on the 2-core machine:
# the online estimator's gain tests and the experiment scripts 150-600 s each, the estimator loop 173 s.
set(ULEL_SANITIZER_SLOW_TESTS
    "^EstimatorOnline\\.(Gain|Converges|InformationStep)" "^AdaptiveController\\.EstimatorLoop" "^CliExperiments\\.")

# ulel_add_test_suite(<target> LABEL <unit|integration|gui> LIBS <libs...> [SOURCES <files...>] [OWN_MAIN])
# Sources: SOURCES if given, else every *_test.cpp in the calling folder. OWN_MAIN: the sources bring
# their own main() (the GUI tests make a QApplication first), so gtest_main is not linked.
function(ulel_add_test_suite target)
  cmake_parse_arguments(ARG "OWN_MAIN" "LABEL" "LIBS;SOURCES" ${ARGN})
  if(ARG_SOURCES)
    set(sources ${ARG_SOURCES})
  else()
    file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
  endif()
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gmock ulel::project_options)
  if(NOT ARG_OWN_MAIN)
    target_link_libraries(${target} PRIVATE GTest::gtest_main)
  endif()
  gtest_add_tests(TARGET ${target} SOURCES ${sources} TEST_LIST tests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  foreach(t IN LISTS tests)
    set(sanitizer_slow FALSE)
    if(ULEL_SANITIZE)
      foreach(pattern IN LISTS ULEL_SANITIZER_SLOW_TESTS)
        if(t MATCHES "${pattern}")
          set(sanitizer_slow TRUE)
        endif()
      endforeach()
    endif()
    if(t MATCHES "^Slow" OR sanitizer_slow)
      set_tests_properties(${t} PROPERTIES LABELS "${ARG_LABEL};slow" TIMEOUT ${ULEL_SLOW_TEST_TIMEOUT_S})
    elseif(t MATCHES "^Vcan" OR t MATCHES "^\\*/Vcan")
      set_tests_properties(${t} PROPERTIES LABELS "${ARG_LABEL};vcan" TIMEOUT ${ULEL_SLOW_TEST_TIMEOUT_S}
                                            RESOURCE_LOCK vcan0 SKIP_REGULAR_EXPRESSION "vcan test skipped")
    else()
      set_tests_properties(${t} PROPERTIES LABELS "${ARG_LABEL}" TIMEOUT ${ULEL_TEST_TIMEOUT_S})
    endif()
  endforeach()
endfunction()

if(ULEL_BUILD_TESTS)
  foreach(module core hardware protocols database app spasm gui)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
      add_subdirectory(${module})
    endif()
  endforeach()
endif()
if(ULEL_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
