#pragma once
// A run's row as bytes, for shipping finished runs from a worker to the sweep's coordinator (the MPI
// sweep, sweep_transport.h). Exact: doubles travel as their 8 bytes (NaN, inf and every last bit
// kept), so the coordinator's tables equal those of a one-process run. Both ends must be the same
// build on machines of the same byte order (a cluster's nodes are).
#include <string>

#include "benchmark/run_row.h"

namespace swarmform::benchmark {

std::string encodeRunRow(const RunRow& row);
// Throws std::runtime_error on a truncated or over-long message.
RunRow decodeRunRow(const std::string& bytes);

}  // namespace swarmform::benchmark
