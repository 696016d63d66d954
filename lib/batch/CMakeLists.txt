find_package(Threads REQUIRED)
abut_add_folder_library(abut_batch abut_io abut_studies abut_scene abut_core Threads::Threads)

# MPI (Open MPI from Debian's libopenmpi-dev): `mpirun -np N abut study ...`. Without it
# the build works the same, and `abut study` refuses a launch of several processes.
option(ABUT_WITH_MPI "Build the MPI study runner when an MPI library is found" ON)
if(ABUT_WITH_MPI)
  # The C API from C++ (the project enables no C compiler); no C++ bindings.
  set(MPI_CXX_SKIP_MPICXX ON)
  find_package(MPI COMPONENTS CXX QUIET)
endif()
if(ABUT_WITH_MPI AND MPI_CXX_FOUND)
  target_link_libraries(abut_batch PUBLIC MPI::MPI_CXX)
  set_source_files_properties(mpi_workers.cpp PROPERTIES COMPILE_DEFINITIONS ABUT_WITH_MPI=1)
  set(ABUT_HAS_MPI ON CACHE INTERNAL "abut_batch is built with MPI")
  message(STATUS "abut: MPI study runner on (${MPI_CXX_LIBRARIES})")
else()
  set_source_files_properties(mpi_workers.cpp PROPERTIES COMPILE_DEFINITIONS ABUT_WITH_MPI=0)
  set(ABUT_HAS_MPI OFF CACHE INTERNAL "abut_batch is built with MPI")
  message(STATUS "abut: MPI study runner off (no MPI found, or -DABUT_WITH_MPI=OFF)")
endif()
