# libFuzzer targets, built only by the fuzz preset (clang; every library compiled with
# -fsanitize=fuzzer-no-link,address,undefined): placegraph-fuzz-<what>. ctest (label fuzz) runs
# each for PLACEGRAPH_FUZZ_SECONDS from its seeds, and replays the crashes once found
# (regressions/<what>/); bench/fuzz/run.sh runs them for longer.
set(PLACEGRAPH_FUZZ_SECONDS 4 CACHE STRING "seconds each fuzz target runs under ctest")
add_custom_target(placegraph_fuzzers)

set(seed_root ${CMAKE_CURRENT_BINARY_DIR}/seeds)
set(corpus_root ${CMAKE_CURRENT_BINARY_DIR}/corpus)
set(crash_root ${CMAKE_CURRENT_BINARY_DIR}/crashes)
file(MAKE_DIRECTORY ${crash_root})
# A new regressions/<what>/ folder registers its test at the next build.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regressions)

# placegraph_add_fuzzer(<what> SOURCES <files...> LIBS <targets...>)
# Seeds: corpus/<what>/ (committed, hand-made) and what placegraph-fuzz-seeds writes for <what>.
function(placegraph_add_fuzzer what)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  set(name placegraph-fuzz-${what})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_compile_features(${name} PRIVATE cxx_std_20)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(placegraph_fuzzers ${name})

  file(MAKE_DIRECTORY ${corpus_root}/${what} ${seed_root}/${what})
  set(seeds ${seed_root}/${what})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${what})
    list(APPEND seeds ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${what})
  endif()
  # New inputs go to the build tree's corpus (first directory), never to the sources.
  add_test(NAME fuzz_${what}
    COMMAND ${name} -max_total_time=${PLACEGRAPH_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
            -print_final_stats=1 -artifact_prefix=${crash_root}/${what}- ${corpus_root}/${what} ${seeds})
  set_tests_properties(fuzz_${what} PROPERTIES LABELS fuzz TIMEOUT 120)
  set(regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${what})
  if(EXISTS ${regressions})
    # -runs=0: every input once, no new ones; fails on the first that still crashes.
    add_test(NAME fuzz_${what}_regressions COMMAND ${name} -runs=0 ${regressions})
    set_tests_properties(fuzz_${what}_regressions PROPERTIES LABELS fuzz TIMEOUT 120)
  endif()
endfunction()

placegraph_library(placegraph_fuzz_accepted_sample
  SOURCES accepted_sample.cc
  PUBLIC_LIBS placegraph_validation placegraph_transport_api)

placegraph_add_fuzzer(validation SOURCES validation_fuzz.cc LIBS placegraph_fuzz_accepted_sample)
placegraph_add_fuzzer(fastdds-ingest SOURCES fastdds_ingest_fuzz.cc
  LIBS placegraph_fuzz_accepted_sample placegraph_transport_fastdds)
placegraph_add_fuzzer(cyclonedds-ingest SOURCES cyclonedds_ingest_fuzz.cc
  LIBS placegraph_fuzz_accepted_sample placegraph_transport_cyclonedds)
placegraph_add_fuzzer(daemon-config SOURCES daemon_config_fuzz.cc LIBS placegraph_daemon)
placegraph_add_fuzzer(snapshot SOURCES snapshot_fuzz.cc LIBS placegraph_snapshot)
placegraph_add_fuzzer(run-file SOURCES run_file_fuzz.cc LIBS placegraph_run_file)
placegraph_add_fuzzer(observation-file SOURCES observation_file_fuzz.cc LIBS placegraph_observation_file)
placegraph_add_fuzzer(json SOURCES json_fuzz.cc LIBS placegraph_json)

# The seeds, written by the product's own encoders each build.
add_executable(placegraph-fuzz-seeds write_seeds.cc)
target_link_libraries(placegraph-fuzz-seeds PRIVATE placegraph_transport_fastdds placegraph_transport_cyclonedds
  placegraph_snapshot placegraph_run_file placegraph_daemon placegraph_observation_file)
target_compile_features(placegraph-fuzz-seeds PRIVATE cxx_std_20)
target_include_directories(placegraph-fuzz-seeds PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(placegraph-fuzz-seeds PRIVATE PLACEGRAPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_custom_command(OUTPUT ${seed_root}/written
  COMMAND placegraph-fuzz-seeds ${seed_root}
  COMMAND ${CMAKE_COMMAND} -E touch ${seed_root}/written
  DEPENDS placegraph-fuzz-seeds
  COMMENT "placegraph-fuzz-seeds: seed corpora"
  VERBATIM)
add_custom_target(placegraph_fuzz_seeds DEPENDS ${seed_root}/written)
add_dependencies(placegraph_fuzzers placegraph_fuzz_seeds)
