find_package(Threads REQUIRED)
abut_add_folder_library(abut_batch abut_io abut_studies abut_scene abut_core Threads::Threads ${CMAKE_DL_LIBS})

# MPI (Open MPI from Debian's libopenmpi-dev): `mpirun -np N abut study ...`. Without it
# the build works the same, and `abut study` refuses a launch of several processes.
option(ABUT_WITH_MPI "Build the MPI study runner when an MPI library is found" ON)
if(ABUT_WITH_MPI)
  # The C API from C++ (the project enables no C compiler); no C++ bindings.
  set(MPI_CXX_SKIP_MPICXX ON)
  find_package(MPI COMPONENTS CXX QUIET)
endif()
if(ABUT_WITH_MPI AND MPI_CXX_FOUND)
  # The MPI calls live in a module that abut_batch opens on first use
  # (lib/batch/mpi_transport.hpp): abut itself does not link Open MPI.
  add_library(abut_mpi MODULE mpi_module/mpi_transport_module.cpp)
  target_link_libraries(abut_mpi PRIVATE MPI::MPI_CXX)
  target_include_directories(abut_mpi PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_features(abut_mpi PRIVATE cxx_std_20)
  set_target_properties(abut_mpi PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib/abut
                                            CXX_VISIBILITY_PRESET hidden)
  install(TARGETS abut_mpi LIBRARY DESTINATION lib/abut)
  add_dependencies(abut_batch abut_mpi)
  set_source_files_properties(mpi_transport.cpp PROPERTIES COMPILE_DEFINITIONS
    "ABUT_MPI_MODULE_INSTALLED=\"${CMAKE_INSTALL_PREFIX}/lib/abut/libabut_mpi.so\";ABUT_MPI_MODULE_BUILT=\"${PROJECT_BINARY_DIR}/lib/abut/libabut_mpi.so\"")
  set(ABUT_HAS_MPI ON CACHE INTERNAL "abut_batch is built with MPI")
  message(STATUS "abut: MPI study runner on (${MPI_CXX_LIBRARIES}, module abut_mpi)")
else()
  set(ABUT_HAS_MPI OFF CACHE INTERNAL "abut_batch is built with MPI")
  message(STATUS "abut: MPI study runner off (no MPI found, or -DABUT_WITH_MPI=OFF)")
endif()
