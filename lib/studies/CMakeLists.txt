abut_add_folder_library(abut_studies abut_scene abut_core Boost::boost)
