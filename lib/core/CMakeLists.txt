abut_add_folder_library(abut_core Eigen3::Eigen fmt::fmt spdlog::spdlog)
# Only version.cpp reads it: a new version recompiles one file.
set_source_files_properties(version.cpp PROPERTIES COMPILE_DEFINITIONS ABUT_VERSION="${PROJECT_VERSION}")
