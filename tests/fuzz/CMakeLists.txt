# The scene-parser fuzzer (clang only: libFuzzer with ASan and UBSan). scripts/fuzz_smoke.sh
# configures a separate build with WAKE_BUILD_FUZZERS=ON and runs the smoke test below.
add_executable(scene_parser_fuzzer scene_parser_fuzzer.cpp)
target_link_libraries(scene_parser_fuzzer PRIVATE wake_scene)
target_link_options(scene_parser_fuzzer PRIVATE -fsanitize=fuzzer)
wake_set_warnings(scene_parser_fuzzer)

# Seeds: every shipped scene and every input that once crashed the loader (regressions/,
# replayed at the start of every run). libFuzzer adds what it finds to the first (writable) folder.
set(_corpus ${CMAKE_CURRENT_BINARY_DIR}/scene_corpus)
file(MAKE_DIRECTORY ${_corpus} ${CMAKE_CURRENT_BINARY_DIR}/artifacts)
set(WAKE_FUZZ_SECONDS 30 CACHE STRING "Seconds the fuzz smoke test runs the scene-parser fuzzer")
add_test(NAME scene_parser_fuzz_smoke
  COMMAND scene_parser_fuzzer -max_total_time=${WAKE_FUZZ_SECONDS} -max_len=16384
          -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
          -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/artifacts/
          ${_corpus} ${CMAKE_SOURCE_DIR}/experiments/scenes
          ${CMAKE_CURRENT_SOURCE_DIR}/regressions)
set_tests_properties(scene_parser_fuzz_smoke PROPERTIES LABELS fuzz
                     TIMEOUT 300 WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
