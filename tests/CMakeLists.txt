find_package(GTest REQUIRED)
include(GoogleTest)
get_filename_component(ABUT_SHARED_DIR ${PROJECT_SOURCE_DIR}/../shared ABSOLUTE)
set(ABUT_SHARED_DIR ${ABUT_SHARED_DIR} CACHE PATH "The shared/ folder (scenes, LCP cases, ground motions)")
add_subdirectory(core)
add_subdirectory(materials)
add_subdirectory(elements)
add_subdirectory(integrators)
add_subdirectory(contact)
add_subdirectory(lib)
if(TARGET abut_cli)
  add_subdirectory(apps)  # the command line and model scripts (not in the sanitizer build)
  add_subdirectory(fuzz)  # the input fuzzer drives the command line too
endif()

# The layering check: no include points up the declared order of folders, no cycle.
add_test(NAME layering COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-layers.sh ${PROJECT_SOURCE_DIR})

# The project includes of every .hpp/.cpp sorted (scripts/sort-includes.py fixes them);
# Python is needed for this check only.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME sort-includes
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/sort-includes.py --check ${PROJECT_SOURCE_DIR})
  # The naming rule of docs/conventions.md ("Names"), as far as a declaration shows it;
  # the checker first runs its self-test (snippets it must pass and fail).
  add_test(NAME naming COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check-naming.py ${PROJECT_SOURCE_DIR})
endif()
