// Dynamic negotiation (paper eqs. 10-13) with informed agents (docs/controllers.md).
#include "formation/negotiation.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace swarmform::formation {

namespace {

template <class T, class U>
void checkSizes(const char* fn, std::span<const T> x, const Neighbours& graph, std::span<U> out) {
  if (graph.agents() != x.size() || out.size() != x.size())
    throw std::invalid_argument(std::string(fn) + ": sizes differ (x " + std::to_string(x.size()) + ", graph " +
                                std::to_string(graph.agents()) + ", out " + std::to_string(out.size()) + ")");
  if (!x.empty() && static_cast<const void*>(x.data()) == static_cast<const void*>(out.data()))
    throw std::invalid_argument(std::string(fn) + ": out must not alias x");
}

void checkEps(const char* fn, double eps) {
  if (!(eps >= 0.0) || !std::isfinite(eps)) throw std::invalid_argument(std::string(fn) + ": eps must be >= 0");
}

void checkInformed(std::size_t n, std::span<const std::uint8_t> informed, double gain) {
  if (informed.size() != n) throw std::invalid_argument("negotiationStep: informed mask size differs from x");
  if (!(gain >= 0.0 && gain <= 1.0)) throw std::invalid_argument("negotiationStep: gain must be in [0, 1]");
}

}  // namespace

double wrapAngle(double a) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  a = std::remainder(a, kTwoPi);  // [-pi, pi]
  return a <= -std::numbers::pi ? a + kTwoPi : a;
}

void consensusInput(std::span<const Vec2> x, const Neighbours& graph, std::span<Vec2> u) {
  checkSizes("consensusInput", x, graph, u);
  for (std::size_t i = 0; i < x.size(); ++i) {
    Vec2 s;
    for (std::uint32_t j : graph.of(i)) s += x[i] - x[j];  // a_ij = 1 for sensed neighbours
    u[i] = -s;
  }
}

void consensusStep(std::span<const Vec2> x, const Neighbours& graph, double eps, std::span<Vec2> out) {
  checkSizes("consensusStep", x, graph, out);
  checkEps("consensusStep", eps);
  for (std::size_t i = 0; i < x.size(); ++i) {
    Vec2 s;
    for (std::uint32_t j : graph.of(i)) s += x[i] - x[j];
    out[i] = x[i] - eps * s;  // x_i + eps u_i, eq. 10; row i of (I - eps L) x, eq. 13
  }
}

double consensusStepSize(const Neighbours& graph, double fraction) {
  if (!(fraction > 0.0 && fraction <= 1.0))
    throw std::invalid_argument("consensusStepSize: fraction must be in (0, 1]");
  return fraction / static_cast<double>(graph.maxDegree() + 1);
}

void consensusStepScalar(std::span<const double> x, const Neighbours& graph, double eps, std::span<double> out) {
  checkSizes("consensusStepScalar", x, graph, out);
  checkEps("consensusStepScalar", eps);
  for (std::size_t i = 0; i < x.size(); ++i) {
    double s = 0.0;
    for (std::uint32_t j : graph.of(i)) s += x[i] - x[j];
    out[i] = x[i] - eps * s;
  }
}

void consensusStepAngle(std::span<const double> x, const Neighbours& graph, double eps, std::span<double> out) {
  checkSizes("consensusStepAngle", x, graph, out);
  checkEps("consensusStepAngle", eps);
  for (std::size_t i = 0; i < x.size(); ++i) {
    double s = 0.0;
    for (std::uint32_t j : graph.of(i)) s += wrapAngle(x[i] - x[j]);
    out[i] = wrapAngle(x[i] - eps * s);
  }
}

void negotiationStep(std::span<const Vec2> x, const Neighbours& graph, double eps,
                     std::span<const std::uint8_t> informed, Vec2 reference, double gain, std::span<Vec2> out) {
  checkInformed(x.size(), informed, gain);
  consensusStep(x, graph, eps, out);
  for (std::size_t i = 0; i < x.size(); ++i)
    if (informed[i]) out[i] += gain * (reference - out[i]);
}

void negotiationStepPair(std::span<const Vec2> x, std::span<const Vec2> y, const Neighbours& graph, double eps,
                         std::span<const std::uint8_t> informed, Vec2 reference_x, Vec2 reference_y, double gain,
                         std::span<Vec2> out_x, std::span<Vec2> out_y, std::size_t begin, std::size_t end) {
  checkInformed(x.size(), informed, gain);
  checkSizes("negotiationStepPair", x, graph, out_x);
  checkSizes("negotiationStepPair", y, graph, out_y);
  checkEps("negotiationStepPair", eps);
  if (static_cast<const void*>(x.data()) == static_cast<const void*>(out_y.data()) ||
      static_cast<const void*>(y.data()) == static_cast<const void*>(out_x.data()))
    throw std::invalid_argument("negotiationStepPair: an output must not alias an input");
  // The operations of consensusStep and negotiationStep per agent and field, in the same order.
  end = std::min(end, x.size());
  for (std::size_t i = begin; i < end; ++i) {
    Vec2 sx, sy;
    const Vec2 xi = x[i], yi = y[i];
    for (std::uint32_t j : graph.of(i)) {
      sx += xi - x[j];
      sy += yi - y[j];
    }
    Vec2 ox = xi - eps * sx, oy = yi - eps * sy;
    if (informed[i]) {
      ox += gain * (reference_x - ox);
      oy += gain * (reference_y - oy);
    }
    out_x[i] = ox;
    out_y[i] = oy;
  }
}

void negotiationStepAngle(std::span<const double> x, const Neighbours& graph, double eps,
                          std::span<const std::uint8_t> informed, double reference, double gain,
                          std::span<double> out) {
  checkInformed(x.size(), informed, gain);
  consensusStepAngle(x, graph, eps, out);
  for (std::size_t i = 0; i < x.size(); ++i)
    if (informed[i]) out[i] = wrapAngle(out[i] + gain * wrapAngle(reference - out[i]));
}

std::vector<std::uint8_t> chooseInformed(std::size_t n, double fraction, std::span<const std::uint32_t> order) {
  if (!(fraction >= 0.0 && fraction <= 1.0)) throw std::invalid_argument("chooseInformed: fraction must be in [0, 1]");
  if (order.size() != n)
    throw std::invalid_argument("chooseInformed: order must be a permutation of 0.." + std::to_string(n) + "-1 (got " +
                                std::to_string(order.size()) + " entries)");
  std::vector<std::uint8_t> mask(n, 0), seen(n, 0);
  for (std::uint32_t k : order) {
    if (k >= n || seen[k]) throw std::invalid_argument("chooseInformed: order is not a permutation");
    seen[k] = 1;
  }
  // ceil(n * fraction), robust to the rounding of e.g. 30 * 0.2.
  const double want = static_cast<double>(n) * fraction;
  std::size_t count = static_cast<std::size_t>(std::ceil(want - 1e-9 * std::max(1.0, want)));
  if (count > n) count = n;
  for (std::size_t k = 0; k < count; ++k) mask[order[k]] = 1;
  return mask;
}

}  // namespace swarmform::formation
