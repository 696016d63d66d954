abut_add_folder_library(abut_io abut_studies abut_scene abut_ground abut_contact abut_materials abut_core nlohmann_json::nlohmann_json)
# SQLite (the study result store, sqlite_connection.cpp): the C API only in the .cpp files.
# The archive or the shared library: ABUT_SQLITE_LINK (top-level CMakeLists.txt).
target_link_libraries(abut_io PRIVATE ${ABUT_SQLITE_LINK} Threads::Threads)
target_include_directories(abut_io PRIVATE ${SQLite3_INCLUDE_DIRS})
