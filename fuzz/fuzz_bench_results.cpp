// libFuzzer target: what `swarmform bench merge` and `bench --resume` read back from a results folder:
// runs.csv (benchmark::readRunsCsv), progress.csv (readProgressCsv, against the rows read) and
// bench.json (readBenchMeta). The same bytes go to all three.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "benchmark/sweep_runner.h"
#include "benchmark/sweep_tables.h"
#include "fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace swarmform;
  const std::string runs = fuzz::writeFile("runs.csv", data, size);
  const std::string progress = fuzz::writeFile("progress.csv", data, size);
  const std::string meta = fuzz::writeFile("bench.json", data, size);
  std::vector<benchmark::RunRow> rows;
  fuzz::expectOnlyInputErrors([&] { rows = benchmark::readRunsCsv(runs); });
  if (rows.empty()) rows.resize(2);  // progress rows match runs 0 and 1 by index
  for (std::size_t i = 0; i < rows.size(); ++i) rows[i].run = i;
  fuzz::expectOnlyInputErrors([&] { benchmark::readProgressCsv(progress, rows); });
  fuzz::expectOnlyInputErrors([&] { (void)benchmark::readBenchMeta(meta); });
  return 0;
}
