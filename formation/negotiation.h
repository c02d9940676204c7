#pragma once
// Dynamic negotiation of the formation centre (paper §3.2, eqs. 4-13; docs/controllers.md).
// The communication graph is the sensing graph (agents within r_sense): a_ij = 1 for neighbours.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/vec2.h"
#include "formation/neighbours.h"

namespace swarmform::formation {

using core::Vec2;

// Eq. 11/12: u_i = -sum_j a_ij (x_i - x_j), for every agent.
void consensusInput(std::span<const Vec2> x, const Neighbours& graph, std::span<Vec2> u);

// Eqs. 10/13: x(k+1) = (I - eps L) x(k). Requires eps < 1 / d_max (checked by the caller; see
// consensusStepSize).
void consensusStep(std::span<const Vec2> x, const Neighbours& graph, double eps, std::span<Vec2> out);

// The step size used: `fraction` / (d_max + 1), which is < 1 / d_max for any fraction <= 1.
double consensusStepSize(const Neighbours& graph, double fraction = 0.9);

// Scalar version (the heading estimate), same law.
void consensusStepScalar(std::span<const double> x, const Neighbours& graph, double eps, std::span<double> out);

// Angle version for the heading: the same law on wrapped differences,
// u_i = -sum_j wrap(x_i - x_j) with wrap to (-pi, pi]; the result is wrapped to (-pi, pi]. Use this
// instead of consensusStepScalar when the estimates can straddle +-pi.
void consensusStepAngle(std::span<const double> x, const Neighbours& graph, double eps, std::span<double> out);

// Wraps an angle to (-pi, pi].
double wrapAngle(double a);

// One negotiation step with informed agents (docs/controllers.md): everyone runs eq. 10; an informed agent
// also moves its estimate toward the reference: x_i += gain * (reference - x_i) (gain in [0, 1]).
// Applied in that order (eq. 10 first, then the pull on the result), so each new estimate is a convex
// combination of old estimates and the reference: no overshoot for any gain in [0, 1].
// `out` must not alias `x` (all functions here); sizes must match the graph (std::invalid_argument).
void negotiationStep(std::span<const Vec2> x, const Neighbours& graph, double eps,
                     std::span<const std::uint8_t> informed, Vec2 reference, double gain, std::span<Vec2> out);

// Two negotiationStep()s over the same graph in one pass (the position and velocity estimates):
// exactly the results of negotiationStep(x, ..., reference_x, ..., out_x) and of the same for y.
// Only agents [begin, end) are written (each depends on the inputs only), so disjoint ranges can run
// on different threads.
void negotiationStepPair(std::span<const Vec2> x, std::span<const Vec2> y, const Neighbours& graph, double eps,
                         std::span<const std::uint8_t> informed, Vec2 reference_x, Vec2 reference_y, double gain,
                         std::span<Vec2> out_x, std::span<Vec2> out_y, std::size_t begin = 0,
                         std::size_t end = static_cast<std::size_t>(-1));

// Scalar version of negotiationStep (the heading, with wrapped differences as consensusStepAngle:
// the pull toward the reference also takes the short way round).
void negotiationStepAngle(std::span<const double> x, const Neighbours& graph, double eps,
                          std::span<const std::uint8_t> informed, double reference, double gain, std::span<double> out);

// The informed agents: ceil(N * fraction) of them, chosen by the given permutation order (seeded by
// the caller). Returns a 0/1 mask.
std::vector<std::uint8_t> chooseInformed(std::size_t n, double fraction, std::span<const std::uint32_t> order);

}  // namespace swarmform::formation
