cmake_minimum_required(VERSION 3.25)
project(placegraph VERSION 0.1.0 DESCRIPTION "Shared topological-semantic maps for robot fleets"
        LANGUAGES C CXX)

option(PLACEGRAPH_BUILD_TESTS "Build the unit and integration tests" ON)
option(PLACEGRAPH_BUILD_BENCH "Build the benchmarks" ON)
# The libFuzzer targets of tests/fuzz/ (clang only; the fuzz preset turns this on in its own build).
option(PLACEGRAPH_BUILD_FUZZ "Build the libFuzzer targets (placegraph-fuzz-*)" OFF)

set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(SQLite3 REQUIRED)
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(OpenSSL REQUIRED)  # the subject CN of a DDS Security certificate
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs ml)
find_program(FASTDDSGEN fastddsgen REQUIRED)

if(PLACEGRAPH_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
endif()

# placegraph_add_test(<name> SOURCES <files...> LIBS <targets...> [LABELS <labels...>]
#                     [DEPENDS <programs...>] [DOMAIN <dds domain>] [TIMEOUT <s>])
# One gtest executable registered with ctest. DOMAIN gives the test its own DDS domain
# (PLACEGRAPH_TEST_DOMAIN) so tests run in parallel; DEPENDS names the programs it starts.
function(placegraph_add_test name)
  if(NOT PLACEGRAPH_BUILD_TESTS)
    return()
  endif()
  cmake_parse_arguments(ARG "" "TIMEOUT;DOMAIN" "SOURCES;LIBS;LABELS;DEPENDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_features(${name} PRIVATE cxx_std_20)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  add_test(NAME ${name} COMMAND ${name})
  if(ARG_DEPENDS)
    add_dependencies(${name} ${ARG_DEPENDS})
  endif()
  placegraph_set_test_environment(${name} "${ARG_DOMAIN}" "${ARG_TIMEOUT}" "${ARG_LABELS}")
endfunction()

# The properties placegraph_add_test gives its test, for tests registered with add_test directly
# (several runs of one binary): DDS domain (default 50), timeout in s (default 120), labels.
function(placegraph_set_test_environment test domain timeout labels)
  if(NOT domain)
    set(domain 50)
  endif()
  if(NOT timeout)
    set(timeout 120)
  endif()
  set_tests_properties(${test} PROPERTIES
    TIMEOUT ${timeout}
    LABELS "${labels}"
    ENVIRONMENT "PLACEGRAPH_TEST_DOMAIN=${domain};PLACEGRAPH_SOURCE_DIR=${PROJECT_SOURCE_DIR};PLACEGRAPH_BINARY_DIR=${PROJECT_BINARY_DIR};FASTRTPS_DEFAULT_PROFILES_FILE=${PROJECT_SOURCE_DIR}/deploy/dds/fastdds_loopback.xml;CYCLONEDDS_URI=file://${PROJECT_SOURCE_DIR}/deploy/dds/cyclonedds_loopback.xml;PLACEGRAPH_LOOPBACK_ONLY=1")
endfunction()

# Every library target: C++20 and repository-root include paths ("service/core/status.h").
function(placegraph_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_compile_features(${name} PUBLIC cxx_std_20)
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_LIBS} PRIVATE ${ARG_PRIVATE_LIBS})
endfunction()

add_subdirectory(service)
add_subdirectory(storage)
add_subdirectory(client)
if(PLACEGRAPH_BUILD_TESTS)
  add_subdirectory(tests)
  # Every #include points down the layers of ARCHITECTURE.md; the second test shows the check fails
  # on one that does not.
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME architecture_layers
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/deploy/check-layers.py ${PROJECT_SOURCE_DIR})
  add_test(NAME architecture_layers_self_test
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/deploy/check_layers_test.py)
  set_tests_properties(architecture_layers architecture_layers_self_test PROPERTIES LABELS unit TIMEOUT 60)
endif()
if(PLACEGRAPH_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(PLACEGRAPH_BUILD_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
