# libFuzzer targets, one file each (docs/fuzzing.md). Built only with HYPOSCOPE_BUILD_FUZZ (clang);
# `make fuzz` configures build-fuzz/, builds these and runs each for a short bounded time.
function(hyposcope_add_fuzzer name)
  add_executable(fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE hyposcope_core ${ARGN} Threads::Threads)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  # The targets reach internals the public headers do not show (the benchmark journal, the
  # server's routes), as the tests do.
  target_include_directories(fuzz_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/core/src
                                                  ${CMAKE_SOURCE_DIR}/server/src)
  target_compile_definitions(fuzz_${name} PRIVATE HYPOSCOPE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  list(APPEND HYPOSCOPE_FUZZERS fuzz_${name})
  set(HYPOSCOPE_FUZZERS ${HYPOSCOPE_FUZZERS} PARENT_SCOPE)
endfunction()

hyposcope_add_fuzzer(trace_file)
hyposcope_add_fuzzer(trace_follow)
hyposcope_add_fuzzer(ros_map_yaml)
hyposcope_add_fuzzer(map_image)
hyposcope_add_fuzzer(movingai_map)
hyposcope_add_fuzzer(movingai_scen)
hyposcope_add_fuzzer(problem)
hyposcope_add_fuzzer(dataset_index)
hyposcope_add_fuzzer(bench_results)
hyposcope_add_fuzzer(bench_journal)
hyposcope_add_fuzzer(server_requests hyposcope_server hyposcope_render PkgConfig::HTTPLIB)

add_custom_target(fuzzers DEPENDS ${HYPOSCOPE_FUZZERS})

# The seeds no shipped file provides (benchmark results and journal, a short trace).
add_executable(fuzz_write_seeds ${CMAKE_CURRENT_SOURCE_DIR}/write_seeds.cpp)
target_link_libraries(fuzz_write_seeds PRIVATE hyposcope_core Threads::Threads)
target_compile_definitions(fuzz_write_seeds PRIVATE HYPOSCOPE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
set_target_properties(fuzz_write_seeds PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
add_dependencies(fuzzers fuzz_write_seeds)
