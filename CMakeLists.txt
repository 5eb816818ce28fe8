cmake_minimum_required(VERSION 3.25)
project(glint VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GLINT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GLINT_BUILD_TESTS "Build the test suite" ON)
option(GLINT_BUILD_BENCH "Build the benchmarks" ON)
option(GLINT_FUZZ "Build the libFuzzer targets (needs CMAKE_CXX_COMPILER=clang++-14)" OFF)
option(GLINT_TSAN "Build with ThreadSanitizer (scripts/tsan.sh; not with GLINT_SANITIZE)" OFF)

# Dependencies: Debian 12 packages (scripts/install-deps.sh). OIIO and OCIO through
# pkg-config: their CMake configs are broken on Debian (see ../shared/reference/build.md).
find_package(PkgConfig REQUIRED)
find_package(glm REQUIRED)
find_package(TinyGLTF REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
pkg_check_modules(OCIO REQUIRED IMPORTED_TARGET OpenColorIO)
find_package(TBB REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
# SHA-256 of a batch job's inputs (the up-to-date check): OpenSSL's is in every Debian
# (libssl-dev); the JSON report with nlohmann-json3-dev.
find_package(OpenSSL REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# glint serve: Debian's cpp-httplib is a compiled library (libcpp-httplib-dev).
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
# PNG files: libpng (libpng-dev), the library OIIO's own PNG writer uses.
find_package(PNG REQUIRED)

add_library(glint_warnings INTERFACE)
target_compile_options(glint_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       -Wno-missing-field-initializers)
# No contraction of a*b+c into one fused multiply-add: the float operations are the ones
# written (OpenGL conformance depends on which are fused), also in functions built for FMA
# CPUs (src/core/fma.h). g++ contracts by default in C++ even with -std=c++20.
target_compile_options(glint_warnings INTERFACE -ffp-contract=off)
if(GLINT_SANITIZE)
  target_compile_options(glint_warnings INTERFACE -fsanitize=address,undefined
                         -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(glint_warnings INTERFACE -fsanitize=address,undefined)
endif()
if(GLINT_TSAN)
  if(GLINT_SANITIZE OR GLINT_FUZZ)
    message(FATAL_ERROR "GLINT_TSAN excludes GLINT_SANITIZE and GLINT_FUZZ (one runtime each)")
  endif()
  target_compile_options(glint_warnings INTERFACE -fsanitize=thread -fno-omit-frame-pointer -g)
  target_link_options(glint_warnings INTERFACE -fsanitize=thread)
  # glint/core/parallel.h: std::thread stand-ins for the TBB calls (TSan cannot see inside
  # Debian's uninstrumented libtbb), and TBB is not linked.
  target_compile_definitions(glint_warnings INTERFACE GLINT_TSAN)
  find_package(Threads REQUIRED)
  set(glint_parallel Threads::Threads)
else()
  set(glint_parallel TBB::tbb)  # glint/core/parallel.h
endif()
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  # -march is not used: binaries must run on any x86-64 CI machine.
  target_compile_options(glint_warnings INTERFACE -O3)
endif()

# One static library per module; the link lines state the allowed dependencies
# (raster/ does not see shade/, parse/ does not see scene/).
function(glint_module name)
  cmake_parse_arguments(M "" "" "DEPS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${name}/*.cpp)
  if(NOT srcs)  # a module still being written: headers only
    add_library(glint_${name} INTERFACE)
    target_include_directories(glint_${name} INTERFACE ${PROJECT_SOURCE_DIR}/include)
    target_link_libraries(glint_${name} INTERFACE glint_warnings glm::glm ${M_DEPS})
    return()
  endif()
  add_library(glint_${name} STATIC ${srcs})
  target_include_directories(glint_${name} PUBLIC ${PROJECT_SOURCE_DIR}/include
                             PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(glint_${name} PUBLIC glint_warnings glm::glm ${M_DEPS})
endfunction()

glint_module(core DEPS fmt::fmt)
glint_module(parse DEPS glint_core)
glint_module(geom DEPS glint_core ${glint_parallel})
glint_module(scene DEPS glint_parse glint_geom glint_io)
glint_module(raster DEPS glint_core ${glint_parallel})
glint_module(shade DEPS glint_scene)
glint_module(render DEPS glint_raster glint_shade glint_scene ${glint_parallel})
glint_module(color DEPS glint_core PkgConfig::OCIO)
# PNG, glint's commonest output, is encoded with libpng in io/ itself (src/io/png_file.h):
# writing one never loads the OpenImageIO module below.
glint_module(io DEPS glint_core TinyGLTF::TinyGLTF PNG::PNG ${CMAKE_DL_LIBS})
# glTF reading is split by concept under src/io/gltf/ (document, container, reader, nodes, ...);
# only src/io/gltf/tinygltf_document.cpp includes tinygltf.
file(GLOB gltf_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/io/gltf/*.cpp)
target_sources(glint_io PRIVATE ${gltf_srcs})
# OpenImageIO (~260 shared libraries on Debian, 0.3-0.5 s to load) lives in a module that io/
# loads with dlopen when an EXR, TIFF or JPEG is first written or an image read
# (src/io/oiio_module.h), so that `glint check`, `--version`, batch planning and PNG output do
# not pay for it. Built next to the glint executable; installed in lib/glint/;
# $GLINT_OIIO_MODULE overrides where it is looked for.
include(GNUInstallDirs)
set(GLINT_OIIO_MODULE_DIR "${CMAKE_INSTALL_LIBDIR}/glint")
file(RELATIVE_PATH glint_oiio_reldir "${CMAKE_INSTALL_FULL_BINDIR}"
     "${CMAKE_INSTALL_FULL_LIBDIR}/glint")
file(GLOB oiio_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/io/oiio/*.cpp)
add_library(glint_oiio MODULE ${oiio_srcs})
target_include_directories(glint_oiio PRIVATE ${PROJECT_SOURCE_DIR}/include
                           ${PROJECT_SOURCE_DIR}/src)
# glint_warnings carries the sanitizer flags: an ASan build's module is instrumented too.
target_link_libraries(glint_oiio PRIVATE glint_warnings glm::glm PkgConfig::OIIO)
set_target_properties(glint_oiio PROPERTIES CXX_VISIBILITY_PRESET hidden
                      VISIBILITY_INLINES_HIDDEN ON LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
# A sanitized module leaves the sanitizer runtime's symbols to the executable that loads it.
if(NOT GLINT_SANITIZE AND NOT GLINT_FUZZ AND NOT GLINT_TSAN)
  target_link_options(glint_oiio PRIVATE -Wl,--no-undefined)  # no glint symbol left to find
endif()
target_compile_definitions(glint_io PRIVATE
  GLINT_OIIO_MODULE_RELDIR="${glint_oiio_reldir}"
  GLINT_OIIO_MODULE_BUILD_PATH="$<TARGET_FILE:glint_oiio>"
  GLINT_OIIO_VERSION="${OIIO_VERSION}")
add_dependencies(glint_io glint_oiio)  # whatever links io/ (glint, tests, benches) has it built
glint_module(batch DEPS glint_scene glint_render glint_color glint_io OpenSSL::Crypto
             nlohmann_json::nlohmann_json)
glint_module(serve DEPS glint_batch glint_color PkgConfig::HTTPLIB nlohmann_json::nlohmann_json)

add_library(glint_lib INTERFACE)
target_link_libraries(glint_lib INTERFACE glint_core glint_parse glint_geom glint_scene
                      glint_raster glint_shade glint_render glint_color glint_io glint_batch
                      glint_serve)

file(GLOB cli_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(glint ${cli_srcs})
target_include_directories(glint PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(glint PRIVATE glint_lib CLI11::CLI11 fmt::fmt)
# The commit `glint --version` names, taken when CMake configures (rerun cmake to refresh it).
find_package(Git QUIET)
set(GLINT_GIT_COMMIT "unknown")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty --abbrev=12
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE git_commit
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE git_rc)
  if(git_rc EQUAL 0 AND git_commit)
    set(GLINT_GIT_COMMIT "${git_commit}")
  endif()
endif()
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/cli/main.cpp PROPERTIES
                            COMPILE_DEFINITIONS "GLINT_GIT_COMMIT=\"${GLINT_GIT_COMMIT}\"")
install(TARGETS glint RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS glint_oiio LIBRARY DESTINATION ${GLINT_OIIO_MODULE_DIR})
# The man page and the shell completions (tests/unit/cli/install_cli_test.cpp installs into a
# DESTDIR and runs the installed binary).
install(FILES docs/glint.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES completions/glint.bash DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME glint)
install(FILES completions/_glint DESTINATION ${CMAKE_INSTALL_DATADIR}/zsh/site-functions)

# glref, the independent OpenGL (Mesa llvmpipe) reference renderer from ../shared, built as
# its own program (not sanitized, not part of glint) when its source and OSMesa are present.
set(GLINT_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The team's shared folder")
find_library(OSMESA_LIBRARY OSMesa)
find_path(NLOHMANN_JSON_INCLUDE nlohmann/json.hpp)
if(EXISTS "${GLINT_SHARED_DIR}/tools/glref/glref.cpp" AND OSMESA_LIBRARY AND NLOHMANN_JSON_INCLUDE)
  add_executable(glref "${GLINT_SHARED_DIR}/tools/glref/glref.cpp")
  set_target_properties(glref PROPERTIES CXX_STANDARD 17 RUNTIME_OUTPUT_DIRECTORY
                        "${PROJECT_BINARY_DIR}/glref")
  target_compile_options(glref PRIVATE -O2 -w)
  target_link_libraries(glref PRIVATE ${OSMESA_LIBRARY} PkgConfig::OIIO glm::glm)
  set(GLINT_HAVE_GLREF ON)
else()
  message(STATUS "glref not built (needs ${GLINT_SHARED_DIR}/tools/glref, libosmesa6-dev, "
                 "nlohmann-json3-dev): conformance tests will report skipped")
  set(GLINT_HAVE_GLREF OFF)
endif()

if(GLINT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  # A real one-node Slurm (root, slurm-wlm, munge): a batch as a job array against one
  # process. Skipped, with the reason, where Slurm cannot start; `ctest -LE farm` leaves it out.
  add_test(NAME farm.SlurmArrayEqualsOneProcess
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/farm-test.sh $<TARGET_FILE:glint>
                   ${PROJECT_BINARY_DIR}/farm_test)
  set_tests_properties(farm.SlurmArrayEqualsOneProcess PROPERTIES LABELS farm
                       SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()
if(GLINT_BUILD_BENCH AND NOT GLINT_SANITIZE)
  add_subdirectory(bench)
endif()
