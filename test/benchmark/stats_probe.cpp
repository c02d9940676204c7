// The statistics of benchmark/statistics.h on data given on stdin, for statistics_scipy_test.py,
// which compares them with SciPy's. One case per line, one result line per case (%.17g):
//   wilson K N            -> lo hi
//   fisher A B C D        -> p
//   mwu X1,X2,.. Y1,Y2,.. -> u1 p exact
//   holm P1,P2,..         -> adjusted p-values
//   boot SEED X1,X2,..    -> lo hi
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "benchmark/statistics.h"

namespace {

std::vector<double> list(const std::string& s) {
  std::vector<double> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) out.push_back(std::stod(item));
  return out;
}

}  // namespace

int main() {
  using namespace swarmform::benchmark;
  std::string line;
  while (std::getline(std::cin, line)) {
    std::istringstream in(line);
    std::string op;
    in >> op;
    if (op == "wilson") {
      std::size_t k, n;
      in >> k >> n;
      const Interval i = wilsonInterval(k, n);
      std::printf("%.17g %.17g\n", i.lo, i.hi);
    } else if (op == "fisher") {
      std::size_t a, b, c, d;
      in >> a >> b >> c >> d;
      std::printf("%.17g\n", fisherExactTwoSided(a, b, c, d));
    } else if (op == "mwu") {
      std::string x, y;
      in >> x >> y;
      const MannWhitney m = mannWhitneyU(list(x), list(y));
      std::printf("%.17g %.17g %d\n", m.u1, m.p, m.exact ? 1 : 0);
    } else if (op == "holm") {
      std::string p;
      in >> p;
      for (double v : holmAdjust(list(p))) std::printf("%.17g ", v);
      std::printf("\n");
    } else if (op == "boot") {
      unsigned long long seed;
      std::string x;
      in >> seed >> x;
      const Interval i = bootstrapMedianInterval(list(x), seed);
      std::printf("%.17g %.17g\n", i.lo, i.hi);
    } else {
      std::fprintf(stderr, "error: stats_probe: unknown case '%s'\n", op.c_str());
      return 2;
    }
  }
  return 0;
}
