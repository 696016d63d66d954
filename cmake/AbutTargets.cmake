include(${CMAKE_CURRENT_LIST_DIR}/AbutPrecompiledHeaders.cmake)

# abut_add_folder_library(NAME DEPS...): one static library per source folder,
# built from every .cpp in it; headers are included from the project root
# ("contact/lemke_solver.hpp") and installed under include/abut/<folder>/.
function(abut_add_folder_library name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  file(GLOB headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
  if(sources)
    add_library(${name} STATIC ${sources})
    abut_use_precompiled_headers(${name} library)
    set(scope PUBLIC)
  else()
    add_library(${name} INTERFACE)
    set(scope INTERFACE)
  endif()
  target_include_directories(${name} ${scope}
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:include/abut> $<INSTALL_INTERFACE:include>)
  target_link_libraries(${name} ${scope} ${ARGN})
  target_compile_features(${name} ${scope} cxx_std_20)
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  install(FILES ${headers} DESTINATION include/abut/${rel})
  install(TARGETS ${name} EXPORT abutTargets ARCHIVE DESTINATION lib LIBRARY DESTINATION lib)
endfunction()

# abut_add_test_folder(NAME LIBS...): one GoogleTest executable per tests/<folder>,
# from every *_test.cpp in it and its sub-folders.
function(abut_add_test_folder name)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  abut_use_precompiled_headers(${name} test)
  target_compile_definitions(${name} PRIVATE
    ABUT_SHARED_DIR="${ABUT_SHARED_DIR}" ABUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()
