abut_add_folder_library(abut_io abut_studies abut_scene abut_ground abut_contact abut_materials abut_core nlohmann_json::nlohmann_json)
# SQLite (the study result store, sqlite_connection.cpp): the C API only in the .cpp files.
target_link_libraries(abut_io PRIVATE SQLite::SQLite3)
