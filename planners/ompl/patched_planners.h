#pragma once
// OMPL planners subclassed so that a plan is reproducible or cheap to measure (no OMPL include; the
// classes live in patched_planners.cpp). Internal to planners/ompl/.
//
// PRM's stock solve() grows the roadmap in one thread while another thread checks for a solution, and
// switches grow/expand phases on a timer; the seeded PRM drives the same protected PRM steps from one
// thread with counted phases instead (one iteration = one grow step, i.e. one new milestone, or one
// expansion step, in OMPL's 2:1 ratio).
#include "planners/ompl/ompl_forward.h"

namespace swarmform::ompl_planners {

// PRM (star = false) or PRM* (star = true), single-threaded and counted; probes: solution, milestones.
MadePlanner makeSeededPrm(const SpaceInformationPtr& si, bool star);
// RRT-Connect with its two trees' sizes as the graph size (PlannerData for 10^5 vertices costs a
// noticeable part of a second); no solution probe (it stops at its first solution).
MadePlanner makeCountedRrtConnect(const SpaceInformationPtr& si);
// LazyPRM* with its best cost readable (to count iterations after the first solution); size: milestones.
MadePlanner makeProbedLazyPrmStar(const SpaceInformationPtr& si);

}  // namespace swarmform::ompl_planners
