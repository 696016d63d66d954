# Tests that drive the command line program and the model scripts end to end.
abut_add_test_folder(test_apps abut::abut abut_cli)
if(TARGET test_apps)
  add_dependencies(test_apps abut_exe)
  target_compile_definitions(test_apps PRIVATE ABUT_EXE="$<TARGET_FILE:abut_exe>")
  set_source_files_properties(startup_test.cpp PROPERTIES COMPILE_DEFINITIONS
    ABUT_TEST_BUILD_HAS_MPI=$<BOOL:${ABUT_HAS_MPI}>)
endif()

# The example programs are tests too: each checks its own result and exits non-zero on failure.
if(TARGET hertzdamp_pounding)
  add_test(NAME example.hertzdamp_pounding COMMAND hertzdamp_pounding)
endif()
