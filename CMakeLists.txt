# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.25)
# The one version: `fxplorer --version`, the graphs' "generator", renders' metadata, the manual
# page and the Debian package all read it from here (CHANGELOG.md says what each one brought).
project(fxplorer VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "A node-graph fractal composer: graphs of fractal, fold and shading nodes become one GLSL shader"
        HOMEPAGE_URL "https://github.com/fxplorer/fxplorer")
set(FX_RELEASE_DATE "2026-12-24")  # of this version: the manual page's date,
set(FX_RELEASE_DATE_RFC2822 "Thu, 24 Dec 2026 00:00:00 +0000")  # and the Debian changelog's
include(GNUInstallDirs)
# `cmake --install` and cpack install what is built and do not build `all` first (the tests and
# benchmarks): scripts/package.sh builds the executables it packages.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY TRUE)

# fxplorer: a node-graph fractal composer. engine/ is the library (graph model, node library,
# code generator, glslang validation, GL renderer), nodes/ the node library as data files,
# editor/ the `fxplorer` executable, tests/ the GoogleTest suite, bench/ Google Benchmarks.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FX_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FX_BUILD_BENCH "Build the Google Benchmarks" ON)
option(FX_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FX_WERROR "Treat warnings as errors" OFF)
option(FX_BUILD_APP "Build the fxplorer executable (CLI and viewer)" ON)
option(FX_BUILD_FUZZ "Build the libFuzzer harnesses in tests/fuzz (clang only; docs/fuzzing.md)" OFF)

# Full RELRO for the executables (lintian's hardening-no-bindnow): the dynamic relocations are
# resolved at start and then made read-only. Link flags only, so objects and ccache are unchanged.
add_link_options(LINKER:-z,relro LINKER:-z,now)

add_library(fx_warnings INTERFACE)
target_compile_options(fx_warnings INTERFACE -Wall -Wextra -Wpedantic $<$<BOOL:${FX_WERROR}>:-Werror>
  # GCC 12 reports a false -Wrestrict inside std::string concatenation at -O2 (GCC bug 105329).
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>)
if(FX_SANITIZE)
  # Debian builds glslang without RTTI, so UBSan's vptr check cannot link against it.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize=vptr)
endif()
if(FX_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FX_BUILD_FUZZ needs clang (libFuzzer): use the fuzz preset")
  endif()
  # The libraries get coverage instrumentation and sanitizers but no libFuzzer main; each harness
  # links -fsanitize=fuzzer (tests/fuzz). No vptr check: Debian's glslang has no RTTI.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize=vptr
                      -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize=vptr)
endif()

# Every dependency is a Debian bookworm package (scripts/install-deps.sh installs them).
find_package(Threads REQUIRED)        # glslang's config needs it first
find_package(glslang REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(glm REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
# OpenImageIO's CMake config points at a missing /usr/include/opencv4 on bookworm: use pkg-config.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

add_subdirectory(nodes)
add_subdirectory(engine)
add_subdirectory(editor)

if(FX_BUILD_TESTS)
  if(NOT FX_BUILD_APP)
    message(FATAL_ERROR "FX_BUILD_TESTS needs FX_BUILD_APP: the CLI tests run the fxplorer executable")
  endif()
  enable_testing()
  add_subdirectory(tests)
endif()
if(FX_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(FX_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(FX_BUILD_APP)
  include(cmake/install.cmake)    # cmake --install: the layout docs/packaging.md describes
  include(cmake/packaging.cmake)  # cpack: the Debian package (scripts/package.sh)
endif()
