# The command line program: apps/cli holds one file per sub-command (a library so
# that tests can call the commands in-process too); abut_main.cpp dispatches.
# apps/models holds the C++ model scripts of the shipped scenes (the Liolios
# example, the two oscillators), used by the commands and the example programs.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/models/*.cpp)
add_library(abut_cli STATIC ${cli_sources})
target_include_directories(abut_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(abut_cli PUBLIC abut::abut)
target_compile_definitions(abut_cli PRIVATE ABUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
abut_use_precompiled_headers(abut_cli library)

add_executable(abut_exe abut_main.cpp)
set_target_properties(abut_exe PROPERTIES OUTPUT_NAME abut RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(abut_exe PRIVATE abut_cli)
install(TARGETS abut_exe RUNTIME DESTINATION bin)

# C++ model scripts: each apps/examples/*.cpp is a program of its own.
file(GLOB example_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/examples/*.cpp)
foreach(src ${example_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE abut_cli)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endforeach()

# Benchmarks: bench/*.cpp; those named *_gbench.cpp use Google Benchmark. Not part of
# the default build (`make bench` builds and runs them), so `make test` stays quick.
find_package(benchmark QUIET)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} EXCLUDE_FROM_ALL ${src})
  target_link_libraries(${name} PRIVATE abut_cli)
  target_compile_definitions(${name} PRIVATE ABUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(name MATCHES "_gbench$")
    target_link_libraries(${name} PRIVATE benchmark::benchmark)
  endif()
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endforeach()
