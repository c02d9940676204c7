#include "benchmark/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/rng.h"

namespace swarmform::benchmark {

namespace {

constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

std::vector<double> withoutNaN(const std::vector<double>& v) {
  std::vector<double> out;
  for (double x : v)
    if (!std::isnan(x)) out.push_back(x);
  return out;
}

// Type-7 quantile of sorted values (the tables' median rule).
double type7Quantile(const std::vector<double>& x, double p) {
  const double h = (static_cast<double>(x.size()) - 1.0) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, x.size() - 1);
  return x[lo] + (h - static_cast<double>(lo)) * (x[hi] - x[lo]);
}

double logChoose(double n, double k) { return std::lgamma(n + 1) - std::lgamma(k + 1) - std::lgamma(n - k + 1); }

// Upper tail of the standard normal, accurate far out (erfc, not 1 - cdf).
double normalSf(double z) { return 0.5 * std::erfc(z / std::sqrt(2.0)); }

// P(U >= u) under the null for samples of sizes m (the one whose U is counted) and n, no ties: U + m(m+1)/2
// is the rank sum of m ranks drawn from 1..m+n, so count the m-subsets of 1..m+n by their sum.
double exactUpperTail(std::size_t m, std::size_t n, double u) {
  const std::size_t umax = m * n;
  // ways[k][s]: subsets of size k of the ranks seen so far whose rank sum minus k(k+1)/2 is s. Adding
  // rank r (r > every rank so far) to a k-subset raises that shifted sum by r - (k + 1).
  std::vector<std::vector<double>> ways(m + 1, std::vector<double>(umax + 1, 0.0));
  ways[0][0] = 1.0;
  for (std::size_t r = 1; r <= m + n; ++r) {
    for (std::size_t k = std::min(m, r); k >= 1; --k) {
      const std::size_t shift = r - k;  // r - (k - 1) - 1
      if (shift > umax) continue;
      for (std::size_t s = umax; s + 1 > shift; --s) {
        ways[k][s] += ways[k - 1][s - shift];
        if (s == 0) break;
      }
    }
  }
  double total = 0.0, tail = 0.0;
  for (std::size_t s = 0; s <= umax; ++s) {
    total += ways[m][s];
    if (static_cast<double>(s) >= u - 1e-9) tail += ways[m][s];
  }
  return tail / total;
}

}  // namespace

Interval wilsonInterval(std::size_t successes, std::size_t n, double z) {
  if (n == 0) return {kNoValue, kNoValue};
  const double nn = static_cast<double>(n);
  const double p = static_cast<double>(successes) / nn;
  const double z2 = z * z;
  const double centre = (p + z2 / (2.0 * nn)) / (1.0 + z2 / nn);
  const double half = z / (1.0 + z2 / nn) * std::sqrt(p * (1.0 - p) / nn + z2 / (4.0 * nn * nn));
  // At 0/n and n/n one end is exactly 0 or 1; the formula gives it up to rounding.
  const double lo = successes == 0 ? 0.0 : std::max(0.0, centre - half);
  const double hi = successes == n ? 1.0 : std::min(1.0, centre + half);
  return {lo, hi};
}

Interval bootstrapMedianInterval(std::vector<double> values, std::uint64_t seed, std::size_t resamples) {
  values = withoutNaN(values);
  if (values.empty()) return {kNoValue, kNoValue};
  std::sort(values.begin(), values.end());
  if (values.size() == 1 || values.front() == values.back()) return {values.front(), values.front()};
  core::KeyedDraws draws(core::splitmix64(seed), values.size());
  const std::size_t n = values.size();
  std::vector<double> sample(n), medians;
  medians.reserve(resamples);
  for (std::size_t b = 0; b < resamples; ++b) {
    for (std::size_t i = 0; i < n; ++i) {
      // The top 53 bits scaled to [0, n): unbiased enough for n << 2^53, and the same on every platform.
      const auto k = static_cast<std::size_t>(draws.uniform01() * static_cast<double>(n));
      sample[i] = values[std::min(k, n - 1)];
    }
    std::sort(sample.begin(), sample.end());
    medians.push_back(type7Quantile(sample, 0.5));
  }
  std::sort(medians.begin(), medians.end());
  return {type7Quantile(medians, 0.025), type7Quantile(medians, 0.975)};
}

double fisherExactTwoSided(std::size_t a, std::size_t b, std::size_t c, std::size_t d) {
  const double r1 = static_cast<double>(a + b), r2 = static_cast<double>(c + d);
  const double c1 = static_cast<double>(a + c);
  const double total = r1 + r2;
  if (total == 0 || r1 == 0 || r2 == 0 || c1 == 0 || c1 == total) return 1.0;
  // Hypergeometric: the top-left cell x has P(x) = C(r1, x) C(r2, c1 - x) / C(total, c1).
  auto logPmf = [&](double x) { return logChoose(r1, x) + logChoose(r2, c1 - x) - logChoose(total, c1); };
  const double observed = logPmf(static_cast<double>(a));
  const double lo = std::max(0.0, c1 - r2), hi = std::min(r1, c1);
  double p = 0.0;
  for (double x = lo; x <= hi; x += 1.0) {
    const double lp = logPmf(x);
    if (lp <= observed + 1e-7) p += std::exp(lp);
  }
  return std::min(1.0, p);
}

MannWhitney mannWhitneyU(const std::vector<double>& xs, const std::vector<double>& ys) {
  const std::vector<double> x = withoutNaN(xs), y = withoutNaN(ys);
  MannWhitney out;
  if (x.empty() || y.empty()) {
    out.p = kNoValue;
    return out;
  }
  const std::size_t m = x.size(), n = y.size(), total = m + n;
  // Mid-ranks of the pooled sample; tie groups for the variance correction.
  std::vector<std::pair<double, std::size_t>> pooled;  // value, 0 = x / 1 = y
  for (double v : x) pooled.push_back({v, 0});
  for (double v : y) pooled.push_back({v, 1});
  std::sort(pooled.begin(), pooled.end());
  double rank_sum_x = 0.0, tie_term = 0.0;
  bool ties = false;
  for (std::size_t i = 0; i < total;) {
    std::size_t j = i;
    while (j < total && pooled[j].first == pooled[i].first) ++j;
    const double t = static_cast<double>(j - i);
    const double mid = (static_cast<double>(i) + static_cast<double>(j) + 1.0) / 2.0;  // ranks i+1 .. j
    for (std::size_t k = i; k < j; ++k)
      if (pooled[k].second == 0) rank_sum_x += mid;
    if (j - i > 1) ties = true;
    tie_term += t * t * t - t;
    i = j;
  }
  const double mm = static_cast<double>(m), nn = static_cast<double>(n), nt = static_cast<double>(total);
  out.u1 = rank_sum_x - mm * (mm + 1.0) / 2.0;
  const double u = std::max(out.u1, mm * nn - out.u1);  // the larger U: its upper tail, doubled
  if (!ties && std::min(m, n) <= 8) {
    out.exact = true;
    out.p = std::min(1.0, 2.0 * exactUpperTail(m, n, u));
    return out;
  }
  const double sd = std::sqrt(mm * nn / 12.0 * ((nt + 1.0) - tie_term / (nt * (nt - 1.0))));
  if (!(sd > 0.0)) {
    out.p = 1.0;  // every value tied: no evidence either way
    return out;
  }
  const double z = (u - mm * nn / 2.0 - 0.5) / sd;
  out.p = std::clamp(2.0 * normalSf(z), 0.0, 1.0);
  return out;
}

std::vector<double> holmAdjust(const std::vector<double>& p) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!std::isnan(p[i])) order.push_back(i);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p[a] < p[b]; });
  std::vector<double> out(p.size(), kNoValue);
  const double m = static_cast<double>(order.size());
  double running = 0.0;
  for (std::size_t j = 0; j < order.size(); ++j) {
    running = std::max(running, std::min(1.0, (m - static_cast<double>(j)) * p[order[j]]));
    out[order[j]] = running;
  }
  return out;
}

}  // namespace swarmform::benchmark
