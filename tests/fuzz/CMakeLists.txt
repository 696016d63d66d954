# The mutation fuzzer of abut's inputs (tests/fuzz/abut_fuzz.cpp): ctest replays the
# corpus of inputs it found and tries a few hundred seeded mutants; `make fuzz`
# runs a long campaign.
add_executable(abut_fuzz abut_fuzz.cpp)
target_link_libraries(abut_fuzz PRIVATE abut_cli)
target_compile_definitions(abut_fuzz PRIVATE ABUT_SHARED_DIR="${ABUT_SHARED_DIR}" ABUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(abut_fuzz PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
add_test(NAME fuzz.corpus COMMAND abut_fuzz --replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus --timeout 20)
add_test(NAME fuzz.short COMMAND abut_fuzz --seed 1 --runs 300 --timeout 20)
set_tests_properties(fuzz.corpus fuzz.short PROPERTIES TIMEOUT 300)
