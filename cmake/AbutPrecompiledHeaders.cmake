# Precompiled headers: Eigen, fmt and the standard library headers that nearly
# every translation unit includes (through lib/core/types.hpp and errors.hpp)
# cost ~3-4 s of parsing per file; compiled once per build they cost ~1 s to
# load. Two PCHs: one for the libraries and programs, one (with GoogleTest) for
# the tests; every other target reuses them (REUSE_FROM needs the same compile
# flags, which all targets of one build share). Only the build is affected: the
# installed headers do not use them, and scripts/install-test.sh checks that they
# compile without.
option(ABUT_PRECOMPILED_HEADERS "Precompile Eigen, fmt (and GoogleTest for the tests)" ON)

set(ABUT_PCH_LIBRARY_HEADERS
  <Eigen/Core> <Eigen/SparseCore> <Eigen/LU> <Eigen/Cholesky> <Eigen/SparseCholesky>
  <fmt/format.h>
  <algorithm> <cmath> <functional> <map> <memory> <optional> <string> <vector>)

# abut_use_precompiled_headers(TARGET library|test)
function(abut_use_precompiled_headers target kind)
  if(NOT ABUT_PRECOMPILED_HEADERS)
    return()
  endif()
  get_property(owner GLOBAL PROPERTY ABUT_PCH_OWNER_${kind})
  if(owner)
    target_precompile_headers(${target} REUSE_FROM ${owner})
    return()
  endif()
  if(kind STREQUAL "test")
    target_precompile_headers(${target} PRIVATE ${ABUT_PCH_LIBRARY_HEADERS} <gtest/gtest.h>)
  else()
    target_precompile_headers(${target} PRIVATE ${ABUT_PCH_LIBRARY_HEADERS})
  endif()
  set_property(GLOBAL PROPERTY ABUT_PCH_OWNER_${kind} ${target})
endfunction()
