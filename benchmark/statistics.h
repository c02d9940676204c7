#pragma once
// Interval estimates and two-sample tests for the benchmark tables (docs/bench.md, "Statistics"):
// Wilson score intervals for success rates, percentile-bootstrap intervals for medians, Fisher's exact
// test for two success counts, the Mann-Whitney U test for two samples of a figure, and Holm's
// step-down correction for a family of p-values. Everything is deterministic (the bootstrap draws come
// from a seed), so the same runs give the same tables byte for byte.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace swarmform::benchmark {

struct Interval {
  double lo, hi;  // NaN, NaN when undefined (no data)
};

// The two-sided 95% normal quantile z(0.975).
inline constexpr double kZ95 = 1.959963984540054;

// Wilson score interval for `successes` of `n` trials (no continuity correction), at z (95% default).
// n = 0 gives {NaN, NaN}. Unlike the normal (Wald) interval it stays inside [0, 1] and is not empty
// at 0/n or n/n, which are the usual rates in a small sweep.
Interval wilsonInterval(std::size_t successes, std::size_t n, double z = kZ95);

// Percentile bootstrap 95% interval of the median (type 7): `resamples` resamples with replacement
// drawn from a splitmix64 stream started at `seed`; the 2.5% and 97.5% quantiles of the resampled
// medians. NaN values are ignored; no value gives {NaN, NaN}, one value {x, x}.
Interval bootstrapMedianInterval(std::vector<double> values, std::uint64_t seed, std::size_t resamples = 2000);

// Fisher's exact test on the 2x2 table [[a, b], [c, d]] (rows: groups, columns: success, failure),
// two-sided: the total probability, under fixed margins, of every table no more likely than the one
// seen (relative slack 1e-7 for ties in floating point). Returns 1 for an empty table.
double fisherExactTwoSided(std::size_t a, std::size_t b, std::size_t c, std::size_t d);

struct MannWhitney {
  double u1 = 0.0;     // U of the first sample: pairs (x, y) with x > y, plus half the ties
  double p = 1.0;      // two-sided p-value
  bool exact = false;  // exact null distribution (no ties and a sample of at most 8), else normal
};
// Mann-Whitney U test, two-sided. Exact when there are no ties and min(nx, ny) <= 8; otherwise the
// normal approximation with the tie correction and a continuity correction of 1/2. NaN values are
// ignored; an empty sample gives p = NaN.
MannWhitney mannWhitneyU(const std::vector<double>& x, const std::vector<double>& y);

// Holm's step-down adjustment: adjusted p_(i) = max over j <= i of min(1, (m - j + 1) p_(j)) with the
// p-values in ascending order; returned in the input order. NaN entries stay NaN and do not count in m.
std::vector<double> holmAdjust(const std::vector<double>& p);

}  // namespace swarmform::benchmark
