#!/usr/bin/env python3
"""The bench's statistics (benchmark/statistics.h) against SciPy's on fixed data, to 1e-6.

SciPy's values are computed here, at test time; the C++ values come from the stats_probe helper.
Usage: statistics_scipy_test.py PROBE
"""
import math
import subprocess
import sys

from scipy import stats

TOL = 1e-6


def probe(exe, lines):
    out = subprocess.run([exe], input="\n".join(lines) + "\n", capture_output=True, text=True, check=True)
    return [[float(v) for v in line.split()] for line in out.stdout.splitlines()]


def csv(values):
    return ",".join(repr(float(v)) for v in values)


def close(a, b):
    return abs(a - b) <= TOL


def main():
    exe = sys.argv[1]
    failures = []

    # Wilson 95% intervals: the rates a 5- or 10-seed sweep produces, both ends included.
    wilson = [(0, 5), (1, 5), (3, 5), (5, 5), (7, 10), (1, 3), (17, 40), (0, 1), (99, 100)]
    got = probe(exe, [f"wilson {k} {n}" for k, n in wilson])
    for (k, n), (lo, hi) in zip(wilson, got):
        ci = stats.binomtest(k, n).proportion_ci(confidence_level=0.95, method="wilson")
        if not (close(lo, ci.low) and close(hi, ci.high)):
            failures.append(f"wilson {k}/{n}: got [{lo}, {hi}], scipy [{ci.low}, {ci.high}]")

    # Fisher's exact test, two-sided: lopsided, balanced, symmetric and empty-column tables.
    fisher = [(5, 0, 0, 5), (4, 1, 1, 4), (3, 2, 1, 4), (10, 0, 3, 7), (2, 8, 7, 3), (0, 5, 0, 5), (1, 9, 11, 3),
              (5, 5, 5, 5), (0, 10, 4, 6)]
    got = probe(exe, [f"fisher {a} {b} {c} {d}" for a, b, c, d in fisher])
    for t, (p,) in zip(fisher, got):
        want = stats.fisher_exact([[t[0], t[1]], [t[2], t[3]]], alternative="two-sided")[1]
        if not close(p, want):
            failures.append(f"fisher {t}: got {p}, scipy {want}")

    # Mann-Whitney U, two-sided: exact (small, no ties), normal with ties, normal for two large samples.
    mwu = [
        ([1.1, 2.3, 0.7, 4.0, 3.3], [5.2, 6.1, 4.4, 7.7, 5.9]),        # exact, fully separated
        ([10.2, 10.9, 11.4, 9.8, 12.0], [10.5, 11.1, 12.5, 13.0, 9.9]),  # exact, interleaved
        ([1, 2, 2, 3, 4], [2, 3, 3, 5, 6, 7]),                           # ties: normal + tie correction
        ([float(i) * 0.37 % 5 for i in range(12)], [float(i) * 0.53 % 6 + 0.2 for i in range(15)]),
        ([3.0, 1.0], [2.0, 4.0, 5.0, 0.5, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0]),  # exact, unequal sizes
        ([57.5, 57.5, 57.5], [64.4, 61.0, 59.9]),                        # ties inside one sample
    ]
    got = probe(exe, [f"mwu {csv(x)} {csv(y)}" for x, y in mwu])
    for (x, y), (u1, p, _exact) in zip(mwu, got):
        r = stats.mannwhitneyu(x, y, alternative="two-sided")
        if not (close(u1, r.statistic) and close(p, r.pvalue)):
            failures.append(f"mwu {x} {y}: got U {u1} p {p}, scipy U {r.statistic} p {r.pvalue}")

    # Holm: hand-checked (SciPy has no Holm). p = 0.01, 0.04, 0.03, 0.005, m = 4: ascending 0.005 x 4 =
    # 0.02, 0.01 x 3 = 0.03, 0.03 x 2 = 0.06, 0.04 x 1 = 0.04 -> max-so-far 0.06.
    (holm,) = probe(exe, ["holm 0.01,0.04,0.03,0.005"])
    for a, b in zip(holm, [0.03, 0.06, 0.06, 0.02]):
        if not close(a, b):
            failures.append(f"holm: got {holm}, expected [0.03, 0.06, 0.06, 0.02]")
            break

    # Bootstrap median interval: for an odd sample of distinct values the resampled median is an order
    # statistic x_(j), and P(median <= x_(j)) = P(Binomial(n, j/n) >= (n+1)/2), from SciPy. The interval's
    # ends are the order statistics at which that CDF crosses 2.5% and 97.5% (data chosen so that no
    # crossing is close to a step, where 2000 resamples could land either side).
    data = [3.1, 0.4, 8.8, 1.7, 5.5, 2.2, 9.9, 4.6, 7.3, 6.0, 0.9]
    n = len(data)
    xs = sorted(data)
    cdf = [stats.binom.sf((n + 1) // 2 - 1, n, (j + 1) / n) for j in range(n)]
    want_lo = next(xs[j] for j in range(n) if cdf[j] >= 0.025)
    want_hi = next(xs[j] for j in range(n) if cdf[j] >= 0.975)
    margins = [abs(c - q) for c in cdf for q in (0.025, 0.975)]
    assert min(margins) > 0.01, f"test data too close to a step: {cdf}"
    (boot, boot_again, boot_other) = probe(exe, [f"boot 7 {csv(data)}", f"boot 7 {csv(data)}", f"boot 8 {csv(data)}"])
    if boot != [want_lo, want_hi]:
        failures.append(f"bootstrap: got {boot}, expected [{want_lo}, {want_hi}] (exact CDF {cdf})")
    if boot != boot_again:
        failures.append(f"bootstrap with the same seed differs: {boot} vs {boot_again}")
    if len(boot_other) != 2 or not all(math.isfinite(v) for v in boot_other):
        failures.append(f"bootstrap with another seed: {boot_other}")

    for f in failures:
        print("FAIL", f)
    checked = len(wilson) + len(fisher) + len(mwu) + 2
    print(f"statistics vs scipy: {checked - len(failures)} passed, {len(failures)} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
