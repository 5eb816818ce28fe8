find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per module under tests/unit/<module>/, so a module's tests build and
# link against only what that module needs.
file(GLOB unit_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*)
foreach(dir ${unit_dirs})
  if(IS_DIRECTORY ${dir})
    get_filename_component(module ${dir} NAME)
    file(GLOB test_srcs CONFIGURE_DEPENDS ${dir}/*_test.cpp)
    if(test_srcs)
      add_executable(test_${module} ${test_srcs})
      target_include_directories(test_${module} PRIVATE ${PROJECT_SOURCE_DIR}/src
                                 ${CMAKE_CURRENT_SOURCE_DIR})
      target_link_libraries(test_${module} PRIVATE glint_lib GTest::gtest_main GTest::gmock)
      target_compile_definitions(test_${module} PRIVATE
        GLINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        GLINT_BINARY_DIR="${PROJECT_BINARY_DIR}"
        GLINT_SHARED_DIR="${GLINT_SHARED_DIR}"
        GLINT_EXE="$<TARGET_FILE:glint>"
        GLINT_GLREF_EXE="$<IF:$<BOOL:${GLINT_HAVE_GLREF}>,${PROJECT_BINARY_DIR}/glref/glref,>")
      add_dependencies(test_${module} glint)
      if(GLINT_HAVE_GLREF)
        add_dependencies(test_${module} glref)
      endif()
      gtest_discover_tests(test_${module} TEST_PREFIX "${module}." DISCOVERY_TIMEOUT 60
                           PROPERTIES LABELS ${module})
    endif()
  endif()
endforeach()

# Fuzz targets (tests/fuzz/<target>_fuzz.cpp, each an LLVMFuzzerTestOneInput over one input
# kind). In every build a replayer links each target with a small main and ctest runs it over
# tests/fuzz/regressions/<target>/ (inputs the fuzzer once failed on) and tests/fuzz/seeds/
# <target>/ (hand-written edge inputs, also seeds). With GLINT_FUZZ (a
# separate clang-14 build dir, scripts/fuzz.sh) each target is also a libFuzzer binary, and
# every glint library is built with the fuzzer's coverage and ASan+UBSan.
# gltf: a .glb/.gltf through io::load_gltf and scene::import_gltf (seeds: tests/fuzz/seeds/gltf/).
# png: glint's own PNG code (src/io/png_file.h): the header reader on arbitrary files, and
# encode-then-read round trips of small images (seeds: tests/fuzz/seeds/png/).
set(GLINT_FUZZ_TARGETS scene expression gltf png)
if(GLINT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GLINT_FUZZ needs clang (configure with CMAKE_CXX_COMPILER=clang++-14)")
  endif()
  target_compile_options(glint_warnings INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                         -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  target_link_options(glint_warnings INTERFACE -fsanitize=address,undefined)
endif()
foreach(target ${GLINT_FUZZ_TARGETS})
  add_executable(fuzz_replay_${target} fuzz/${target}_fuzz.cpp fuzz/replay_main.cpp)
  target_link_libraries(fuzz_replay_${target} PRIVATE glint_scene)
  target_include_directories(fuzz_replay_${target} PRIVATE ${PROJECT_SOURCE_DIR}/src)  # io/
  add_test(NAME fuzz.${target}.regressions
           COMMAND fuzz_replay_${target} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions/${target}
                   ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/seeds/${target})
  set_tests_properties(fuzz.${target}.regressions PROPERTIES LABELS fuzz TIMEOUT 120)
  if(GLINT_FUZZ)
    add_executable(fuzz_${target} fuzz/${target}_fuzz.cpp)
    target_link_libraries(fuzz_${target} PRIVATE glint_scene)
    target_include_directories(fuzz_${target} PRIVATE ${PROJECT_SOURCE_DIR}/src)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()

# glint serve in headless Chromium driven by Selenium (tests/browser/): pixel-exact against
# glint render, the slider, a located diagnostic, and the slider-to-image latency it prints.
# Skipped, with the reason, where chromium, chromedriver or python3-selenium is missing.
add_test(NAME browser.ServeInChromium
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/browser/serve_browser_test.py
                 $<TARGET_FILE:glint> ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/browser_test
                 ${PROJECT_BINARY_DIR}/browser_test/serve.png)
set_tests_properties(browser.ServeInChromium PROPERTIES LABELS browser SKIP_RETURN_CODE 77
                     TIMEOUT 600)

# With GLINT_TSAN (scripts/tsan.sh): a deliberate race through glint/core/parallel.h's
# std::thread stand-in, which passes only when ThreadSanitizer reports it.
if(GLINT_TSAN)
  add_executable(tsan_race_canary tsan/race_canary.cpp)
  target_link_libraries(tsan_race_canary PRIVATE glint_core ${glint_parallel})
  add_test(NAME tsan.StandInRaceIsReported COMMAND tsan_race_canary)
  set_tests_properties(tsan.StandInRaceIsReported PROPERTIES LABELS tsan
                       PASS_REGULAR_EXPRESSION "SUMMARY: ThreadSanitizer: data race [^ ]*race_canary\\.cpp")
endif()
