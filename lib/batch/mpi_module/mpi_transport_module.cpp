// The loadable module behind lib/batch/mpi_transport.hpp: Open MPI's C API.
#include <mpi.h>

#include "lib/batch/mpi_transport.hpp"

namespace {

constexpr int kTagResult = 1;  // worker -> rank 0: a result (or an empty "ready")
constexpr int kTagTask = 2;    // rank 0 -> worker: a task index, or the stop sign
MPI_Request pending_send = MPI_REQUEST_NULL;

void Init(int* ranks, int* rank) {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_size(MPI_COMM_WORLD, ranks);
  MPI_Comm_rank(MPI_COMM_WORLD, rank);
}
void Finalize() { MPI_Finalize(); }
void Abort(int code) { MPI_Abort(MPI_COMM_WORLD, code); }
void SendTask(int rank, long long task) { MPI_Send(&task, 1, MPI_LONG_LONG, rank, kTagTask, MPI_COMM_WORLD); }
long long RecvTask() {
  long long task = -1;
  MPI_Recv(&task, 1, MPI_LONG_LONG, 0, kTagTask, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return task;
}
void WaitResultSend() { MPI_Wait(&pending_send, MPI_STATUS_IGNORE); }
void IsendResult(const char* data, int bytes) {
  WaitResultSend();
  // MPI's C API takes a non-const buffer; a send only reads it.
  MPI_Isend(const_cast<char*>(data), bytes, MPI_BYTE, 0, kTagResult, MPI_COMM_WORLD, &pending_send);
}
int IprobeResult(int* source, int* bytes) {
  int flag = 0;
  MPI_Status status;
  MPI_Iprobe(MPI_ANY_SOURCE, kTagResult, MPI_COMM_WORLD, &flag, &status);
  if (flag != 0) {
    *source = status.MPI_SOURCE;
    MPI_Get_count(&status, MPI_BYTE, bytes);
  }
  return flag;
}
void ProbeResult(int* source, int* bytes) {
  MPI_Status status;
  MPI_Probe(MPI_ANY_SOURCE, kTagResult, MPI_COMM_WORLD, &status);
  *source = status.MPI_SOURCE;
  MPI_Get_count(&status, MPI_BYTE, bytes);
}
void RecvResult(int source, char* data, int bytes) {
  MPI_Recv(data, bytes, MPI_BYTE, source, kTagResult, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
}

constexpr AbutMpiTransport kTransport{abut::batch::kAbutMpiTransportVersion,
                                      Init,
                                      Finalize,
                                      Abort,
                                      SendTask,
                                      RecvTask,
                                      IsendResult,
                                      WaitResultSend,
                                      IprobeResult,
                                      ProbeResult,
                                      RecvResult};

}  // namespace

extern "C" __attribute__((visibility("default"))) const AbutMpiTransport* abut_mpi_transport() { return &kTransport; }
