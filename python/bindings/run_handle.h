#pragma once
// One finished run as the Python API keeps it: the setup it ran (its scenario writes the outputs)
// and the result, shared with the NumPy views Python holds over it.
#include <memory>
#include <string>
#include <vector>

#include "sim/run_setup.h"
#include "sim/simulation.h"

namespace swarmform::python {

struct RunHandle {
  std::shared_ptr<sim::RunSetup> setup;
  std::shared_ptr<sim::RunResult> result;
  std::vector<std::string> warnings;  // what the CLI prints as "warning: ..." on stderr
};

}  // namespace swarmform::python
