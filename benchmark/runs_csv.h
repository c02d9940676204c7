#pragma once
// The files of a sweep's rows: runs.csv (one row per run; its figure columns are the run figures
// with a column, sim/metric_table.h) and progress.csv (the sampled metric curves).
#include <string>
#include <vector>

#include "benchmark/run_row.h"

namespace swarmform::benchmark {

// The figures that have a runs.csv column, in column order: what the sweep tables and the OMPL log
// can use (`bench merge` rebuilds them from runs.csv alone).
const std::vector<RunFigure>& runsCsvFigures();

// runs.csv header and rows (RFC 4180 quoting where needed; numbers with 9 significant digits, so a
// row read back and written again is byte-identical). "" for NaN.
std::vector<std::string> runColumns();
std::string runCsvHeader();
std::string toCsvLine(const RunRow& row);
// Throws core::InputError(path:line) on a malformed file or missing column.
std::vector<RunRow> readRunsCsv(const std::string& path);
// The same from the file's text (`path` names it in messages): `--resume` validates without writing.
std::vector<RunRow> parseRunsCsv(const std::string& text, const std::string& path);
void writeRunsCsv(const std::string& path, const std::vector<RunRow>& rows);

// The error column's form of a message: line breaks and tabs as spaces.
std::string oneLine(std::string s);

// progress.csv: run,t, then the columns of sim::kProgressMetrics (run,t,entering,coverage).
// readProgressCsv fills rows[i].progress by run index.
std::string progressCsvHeader();
void writeProgressCsv(const std::string& path, const std::vector<RunRow>& rows);
void readProgressCsv(const std::string& path, std::vector<RunRow>& rows);
void parseProgressCsv(const std::string& text, const std::string& path, std::vector<RunRow>& rows);
// The progress.csv lines of one row (each ending in '\n'), for appending as runs complete.
std::string progressCsvLines(const RunRow& row);

}  // namespace swarmform::benchmark
