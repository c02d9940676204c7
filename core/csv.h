#pragma once
// The text forms every CSV and table writer shares, so a number or a field reads the same in every
// output: RFC 4180 fields (quoted only when needed), one CSV line split back into fields, numbers
// with 9 significant digits (runs.csv, the sweep tables, the OMPL log) or fixed decimals
// (metrics.csv, trajectories.csv, path.csv).
#include <string>
#include <string_view>
#include <vector>

namespace swarmform::core {

// `s` as one CSV field: unchanged unless it holds a comma, a quote or a line break, else quoted with
// inner quotes doubled.
std::string csvField(std::string_view s);

// Splits one CSV line into `out` (RFC 4180 quotes; a field never spans lines; '\r' outside quotes is
// dropped). False when a quote is left open.
bool splitCsvLine(std::string_view line, std::vector<std::string>& out);

// The items with `separator` between them.
std::string joined(const std::vector<std::string>& items, std::string_view separator);

// "%.9g" (enough digits that a value read back and written again gives the same text), "" for NaN,
// "inf" / "-inf", and "0" for negative zero.
std::string formatNumber(double v);

// Appends printf("%.*f", decimals, v) in the C locale, "-0.000000" printed without its sign, and
// "nan" / "inf" / "-inf" for non-finite values. Fast (no stdio): the trajectory writers format
// millions of numbers.
void appendFixed(std::string& out, double v, int decimals);

}  // namespace swarmform::core
