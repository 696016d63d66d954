cmake_minimum_required(VERSION 3.20)
project(abut VERSION 0.1.0 LANGUAGES CXX)

# abut: adjacent buildings pounding with unilateral/frictional interfaces (see README.md).
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ABUT_BUILD_TESTS "Build the unit tests" ON)
option(ABUT_BUILD_APPS "Build the command line program, model scripts and benchmarks" ON)
option(ABUT_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
# Unity build: each folder's sources are compiled in batches of 8 files per translation
# unit. Most of a file's compile time is instantiating Eigen's and GoogleTest's
# templates, which a batch does once: the clean build (the larger part of a CI run)
# takes about a third less. Helpers of a source file therefore need names unique
# within its folder: the test files keep theirs in a namespace named after the file
# rather than an anonymous one (which the batch would share).
option(ABUT_UNITY_BUILD "Compile each folder in batches of source files (faster clean builds)" ON)
if(ABUT_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  # The sloppiness lets ccache cache translation units that use the precompiled headers.
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env
      CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime ${CCACHE_PROGRAM})
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3.2 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(Threads REQUIRED)
# Start-up: resolving libsqlite3.so's symbols (Debian links it with -z now) was about a
# sixth of the dynamic loading of every abut process, most of which never open a
# study database. Debian's libsqlite3-dev also ships the archive (position-independent
# code), which is linked instead when present.
option(ABUT_STATIC_SQLITE "Link SQLite's static archive when the system has one" ON)
set(ABUT_SQLITE_LINK SQLite::SQLite3)
if(ABUT_STATIC_SQLITE)
  get_filename_component(_sqlite_dir "${SQLite3_LIBRARY}" DIRECTORY)
  if(EXISTS "${_sqlite_dir}/libsqlite3.a")
    set(ABUT_SQLITE_LINK "${_sqlite_dir}/libsqlite3.a" ${CMAKE_DL_LIBS} m)
    message(STATUS "abut: SQLite linked statically (${_sqlite_dir}/libsqlite3.a)")
  endif()
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
if(ABUT_SANITIZE)
  # UBSan without the checks that instrument every pointer use (null, alignment,
  # object-size, vptr): they made the Eigen-heavy translation units 2.3x slower to
  # compile; a null dereference is still caught (ASan reports the SEGV with its
  # stack) and Eigen's own assertions are on in this (Debug) build.
  set(ABUT_UBSAN_OFF -fno-sanitize=vptr,alignment,null,object-size)
  add_compile_options(-fsanitize=address,undefined ${ABUT_UBSAN_OFF} -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined ${ABUT_UBSAN_OFF})
endif()

include(cmake/AbutTargets.cmake)

# Dependency layers, lowest first (a lower one never includes a higher one;
# scripts/check-layers.sh checks every include against this order):
#   lib/core -> materials -> elements -> integrators -> contact -> lib/model -> lib/ground
#   -> lib/analysis -> lib/recorders -> lib/scene -> lib/studies -> lib/io -> lib/batch -> apps
add_subdirectory(lib/core)
add_subdirectory(materials)
add_subdirectory(elements)
add_subdirectory(integrators)
add_subdirectory(contact)
add_subdirectory(lib)

# abut::abut is everything a user's model script needs.
add_library(abut INTERFACE)
target_link_libraries(abut INTERFACE abut_core abut_materials abut_elements abut_integrators abut_contact
  abut_model abut_ground abut_analysis abut_recorders abut_scene abut_studies abut_io abut_batch)
# C++20 is part of the interface (the headers use it): consumers get it without
# setting CMAKE_CXX_STANDARD.
target_compile_features(abut INTERFACE cxx_std_20)
add_library(abut::abut ALIAS abut)

if(ABUT_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(ABUT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

include(cmake/AbutInstall.cmake)
