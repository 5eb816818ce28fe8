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

# glint serve in headless Chromium driven by Selenium (tests/browser/): pixel-exact against
# glint render, the slider, a located diagnostic, and the slider-to-image latency it prints.
# Skipped, with the reason, where chromium, chromedriver or python3-selenium is missing.
add_test(NAME browser.ServeInChromium
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/browser/serve_browser_test.py
                 $<TARGET_FILE:glint> ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/browser_test
                 ${PROJECT_BINARY_DIR}/browser_test/serve.png)
set_tests_properties(browser.ServeInChromium PROPERTIES LABELS browser SKIP_RETURN_CODE 77
                     TIMEOUT 600)
