#pragma once
// MpiTransport: the MPI calls of the study runner (lib/batch/mpi_workers.cpp), as a
// table of C functions filled in by a loadable module (lib/batch/mpi_module/), so
// that abut itself does not link Open MPI.
//
// Why: libmpi.so and the six libraries it pulls in (open-rte, open-pal, hwloc,
// libevent, udev, zlib) were about 30 % of the dynamic loading of every abut
// process, and only `mpirun ... abut study` uses them. loadMpiTransport() opens the
// module on first use (dlopen, RTLD_GLOBAL: Open MPI's own components look up
// libmpi's symbols globally) from, in order: $ABUT_MPI_MODULE, the installed
// <prefix>/<libdir>/abut/libabut_mpi.so, and the build tree's copy.
//
// Messages are point to point on MPI_COMM_WORLD with two tags: results (bytes,
// worker -> rank 0) and tasks (one long long, rank 0 -> worker).
#include <string>

extern "C" {

struct AbutMpiTransport {
  int version;  // kAbutMpiTransportVersion of the module's build
  // MPI_Init_thread(MPI_THREAD_FUNNELED), then the world's size and this rank.
  void (*init)(int* ranks, int* rank);
  void (*finalize)();
  void (*abort)(int code);
  // Rank 0 -> worker, blocking; a worker receives from rank 0.
  void (*send_task)(int rank, long long task);
  long long (*recv_task)();
  // Worker -> rank 0: a non-blocking send of `bytes` bytes at `data` (kept alive by
  // the caller until wait_result_send() returns); at most one in flight.
  void (*isend_result)(const char* data, int bytes);
  void (*wait_result_send)();
  // Rank 0: whether a result is waiting (its source and size), blocking or not,
  // and its reception into `data` (room for `bytes`).
  int (*iprobe_result)(int* source, int* bytes);
  void (*probe_result)(int* source, int* bytes);
  void (*recv_result)(int source, char* data, int bytes);
};

// The module's one entry point.
const AbutMpiTransport* abut_mpi_transport();
}

namespace abut::inline batch {

inline constexpr int kAbutMpiTransportVersion = 1;

// The module's transport, loaded once; null when no module is found or it cannot be
// loaded (then `reason`, when given, says why: the paths tried and dlerror()).
const AbutMpiTransport* loadMpiTransport(std::string* reason = nullptr);

}  // namespace abut::batch
