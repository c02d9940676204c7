#pragma once
// How the ranks of a distributed sweep talk (runSweep with SweepOptions::transport). Rank 0 is the
// coordinator: it holds the queue of runs, hands one run at a time to whichever worker has a free
// thread (a dynamic queue: long runs do not stall a static split), receives the finished rows and
// writes every output. Ranks 1.. are workers. The MPI implementation is sweep_mpi.h; the tests use an
// in-process one. Messages (tag, payload):
//   worker -> 0  kHello   "<threads>"        once, at start: the worker can take that many runs at once
//   0 -> worker  kAssign  "<run index>"      run this one (index in the full sweep)
//   worker -> 0  kResult  encodeRunRow(row)  finished; also frees that thread for the next kAssign
//   0 -> worker  kStop    ""                 every result is in: leave
#include <optional>
#include <string>

namespace swarmform::benchmark {

enum class WireTag : int { kHello = 1, kAssign = 2, kResult = 3, kStop = 4 };

struct WireMessage {
  int source = -1;
  WireTag tag = WireTag::kStop;
  std::string payload;
};

class SweepTransport {
 public:
  virtual ~SweepTransport() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  virtual void send(int dest, WireTag tag, const std::string& payload) = 0;
  // A message to this rank that has arrived, if any; never blocks.
  virtual std::optional<WireMessage> poll() = 0;
  // A collective (every rank calls it): the lowest rank that passes `failed` = true, or -1 when none
  // does. Lets exactly one rank report an input error found before the sweep starts.
  virtual int firstFailedRank(bool failed) { return failed ? rank() : -1; }
  // Ends every rank of the job with `code` (a rank that cannot go on would leave the others waiting).
  [[noreturn]] virtual void abort(int code) = 0;
};

}  // namespace swarmform::benchmark
