cmake_minimum_required(VERSION 3.21)
project(inbetween VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(INBETWEEN_BUILD_TESTS "Build the Catch2 test suite" ON)
option(INBETWEEN_WERROR "Treat warnings as errors" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
# No fused multiply-add: results stay the same bits on every machine and in
# every run-time clone (lib/core/simd.h).
add_compile_options(-ffp-contract=off)
# Math functions need not set errno (nothing reads it): sqrt becomes one
# instruction, which loops can vectorize. Results are the same bits.
add_compile_options(-fno-math-errno)
if(INBETWEEN_WERROR)
  add_compile_options(-Werror)
endif()

# Every dependency is a Debian 12 package (see README); nothing is fetched.
find_package(nlohmann_json 3.11 REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(glm REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(simdjson 3 REQUIRED)
# OpenImageIO through pkg-config: Debian's CMake package config also wants
# the openimageio-tools binaries.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
# The OpenGL backend and raster outputs (lib/gl, lib/render) are optional:
# the core builds and its tests pass without them.
option(INBETWEEN_WITH_GL "Build the OpenGL (OSMesa / EGL) backend and PNG output" ON)
if(INBETWEEN_WITH_GL)
  pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
  pkg_check_modules(EGL IMPORTED_TARGET egl)
  if(NOT OSMESA_FOUND AND NOT EGL_FOUND)
    message(STATUS "Neither OSMesa nor EGL found: building without the GL backend")
    set(INBETWEEN_WITH_GL OFF)
  endif()
endif()
include(cmake/EmbedShaders.cmake)

add_subdirectory(lib)
add_subdirectory(cmd)

if(INBETWEEN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# A Debian package (cpack -G DEB in build/): the executable, the OpenImageIO
# module and the man page; library dependencies found by dpkg-shlibdeps, plus
# what is opened at run time (OSMesa, EGL and Mesa's drivers for PNG output).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME inbetween)
set(CPACK_PACKAGE_CONTACT "inbetween developers <inbetween@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "inbetweening for rough 2D line animation")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libosmesa6, libegl1, libegl-mesa0, libgl1-mesa-dri")
include(CPack)

# libFuzzer targets for the readers (clang only; tests/fuzz/run.sh).
option(INBETWEEN_FUZZ "Build the libFuzzer targets in tests/fuzz" OFF)
if(INBETWEEN_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
