#pragma once
// Studies across processes and machines with MPI (Open MPI: `mpirun -np N abut
// study ...`). Every rank reads the study; rank 0 checks every task, owns the
// database and hands the tasks out one at a time as workers ask for them (a run
// with many impacts takes longer than one without), and works on tasks itself on
// a second thread. Only point-to-point messages: no rank ever waits in a
// collective call per task. Results travel as MessagePack, doubles bit for bit.
//
// The classic failure of MPI programs is an executable built against another MPI
// than the mpirun that starts it: every rank then believes it is alone and runs
// the whole study. detectMpiLaunch() reads the launcher's process count from the
// environment (OMPI_COMM_WORLD_SIZE, PMI_SIZE, MV2_COMM_WORLD_SIZE); RunStudyOnMpi
// refuses to run when MPI_COMM_WORLD disagrees, and a build without MPI refuses
// any launch of more than one process.
#include <filesystem>
#include <iosfwd>
#include <string>

#include "lib/batch/study_runner.hpp"

namespace abut::inline batch {

struct MpiLaunch {
  int processes = 1;     // as the launcher states it; 1 when not launched by one
  int rank = 0;
  std::string variable;  // the environment variable that said so
};

[[nodiscard]] MpiLaunch detectMpiLaunch();
// Whether MPI can be used: the build has it (CMake option ABUT_WITH_MPI, on when Open
// MPI is found) and its module loads (lib/batch/mpi_transport.hpp).
[[nodiscard]] bool mpiAvailable();

// Initialises MPI, runs the study on all ranks and finalises MPI. On rank 0 the
// summary of the study; on the other ranks `rank` > 0 and their own counts.
struct MpiStudySummary {
  int rank = 0, ranks = 1;
  StudyRunSummary study;
};
MpiStudySummary RunStudyOnMpi(const std::string& study_file, const std::filesystem::path& dir,
                              const StudyRunOptions& options, std::ostream& log, const MpiLaunch& launch);

}  // namespace abut::batch
