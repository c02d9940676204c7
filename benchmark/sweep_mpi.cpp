#include "benchmark/sweep_mpi.h"

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "core/error.h"

#if SWARMFORM_WITH_MPI
#include <mpi.h>
#endif

namespace swarmform::benchmark {

bool mpiLaunched() {
  for (const char* var : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(var) != nullptr) return true;
  return false;
}

#if SWARMFORM_WITH_MPI

namespace {

class MpiTransport final : public SweepTransport {
 public:
  MpiTransport() {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    // Errors come back as codes (turned into exceptions below) instead of aborting the job here.
    MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    if (provided < MPI_THREAD_FUNNELED && rank_ == 0)
      std::fprintf(stderr, "warning: the MPI library does not support threads; use --jobs 1\n");
  }
  ~MpiTransport() override { MPI_Finalize(); }
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  void send(int dest, WireTag tag, const std::string& payload) override {
    check(MPI_Send(payload.data(), static_cast<int>(payload.size()), MPI_BYTE, dest, static_cast<int>(tag),
                   MPI_COMM_WORLD),
          "MPI_Send");
  }
  std::optional<WireMessage> poll() override {
    int flag = 0;
    MPI_Status status;
    check(MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status), "MPI_Iprobe");
    if (!flag) return std::nullopt;
    int count = 0;
    MPI_Get_count(&status, MPI_BYTE, &count);
    WireMessage m;
    m.source = status.MPI_SOURCE;
    m.tag = static_cast<WireTag>(status.MPI_TAG);
    m.payload.resize(static_cast<std::size_t>(count));
    check(MPI_Recv(m.payload.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
                   MPI_STATUS_IGNORE),
          "MPI_Recv");
    return m;
  }
  int firstFailedRank(bool failed) override {
    const int mine = failed ? rank_ : size_;
    int lowest = size_;
    check(MPI_Allreduce(&mine, &lowest, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD), "MPI_Allreduce");
    return lowest < size_ ? lowest : -1;
  }
  [[noreturn]] void abort(int code) override {
    MPI_Abort(MPI_COMM_WORLD, code);
    std::_Exit(code);
  }

 private:
  static void check(int code, const char* what) {
    if (code == MPI_SUCCESS) return;
    char text[MPI_MAX_ERROR_STRING];
    int len = 0;
    MPI_Error_string(code, text, &len);
    throw std::runtime_error(std::string(what) + " failed: " + std::string(text, static_cast<std::size_t>(len)));
  }
  int rank_ = 0, size_ = 1;
};

}  // namespace

bool mpiBuilt() { return true; }

std::unique_ptr<SweepTransport> startMpi() { return std::make_unique<MpiTransport>(); }

#else

bool mpiBuilt() { return false; }

std::unique_ptr<SweepTransport> startMpi() {
  throw core::InputError("--mpi", 0, "this swarmform was built without MPI",
                         "a build with MPI (libopenmpi-dev installed, -DSWARMFORM_WITH_MPI=ON), or --shard K/N");
}

#endif

}  // namespace swarmform::benchmark
