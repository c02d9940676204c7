# Faults for scripts/mutate.py: each is one small deliberate bug. `find` must occur exactly once in
# `file` (else the fault is reported stale or ambiguous, never silently skipped); `replace` is what
# it becomes. `hole` tags the faults of issue 18's list of holes. `equivalent: reason` marks a fault
# that cannot change behaviour: it is listed, not run. New code comes with faults here.
faults:
  # ---- core ---------------------------------------------------------------------------------------
  - id: core-parse-accepts-infinity
    file: core/parse_number.cpp
    find: "errno == ERANGE || !std::isfinite(v)) return false;"
    replace: "errno == ERANGE) return false;"
  - id: core-parse-accepts-trailing-text
    file: core/parse_number.cpp
    find: "if (end != text.c_str() + text.size() || errno"
    replace: "if (end == text.c_str() || errno"
  - id: core-over-white-no-rounding
    file: core/image_decode.cpp
    find: "(gray * alpha + 255u * (255u - alpha) + 127u) / 255u"
    replace: "(gray * alpha + 255u * (255u - alpha)) / 255u"
  - id: core-rgb-gray-truncates
    file: core/image_decode.cpp
    find: "(rgba[4 * i] + rgba[4 * i + 1] + rgba[4 * i + 2] + 1u) / 3u"
    replace: "(rgba[4 * i] + rgba[4 * i + 1] + rgba[4 * i + 2]) / 3u"

  # ---- collision ----------------------------------------------------------------------------------
  - id: collision-nearest-tie-reversed
    hole: nearest-tie
    file: collision/world.cpp
    find: "return d < best.distance || (d == best.distance && obstacle < best.obstacle);"
    replace: "return d < best.distance || (d == best.distance && obstacle > best.obstacle);"
  - id: collision-nearest-prunes-ties
    hole: nearest-tie
    file: collision/world.cpp
    find: "dist = b > 0.0 ? b * (1.0 + 1e-9) : std::numeric_limits<double>::min();"
    replace: "dist = b > 0.0 ? b : std::numeric_limits<double>::min();"
  - id: collision-disc-free-touching-blocks
    file: collision/world.cpp
    find: "hit = pieceSigned(pc, p).distance < r;"
    replace: "hit = pieceSigned(pc, p).distance <= r;"
  - id: collision-segment-free-ignores-radius
    file: collision/world.cpp
    find: "hit = pieceSegmentSigned(pc, a, b) < r;"
    replace: "hit = pieceSegmentSigned(pc, a, b) < 0.0;"
  - id: collision-within-keeps-farthest
    file: collision/world.cpp
    find: "return a.obstacle != b.obstacle ? a.obstacle < b.obstacle : a.distance < b.distance;"
    replace: "return a.obstacle != b.obstacle ? a.obstacle < b.obstacle : a.distance > b.distance;"
  - id: collision-grid-size-no-tolerance
    hole: grid-rounding
    file: collision/occupancy_grid.cpp
    find: "const double wc = std::ceil(bounds.width() / resolution - 1e-9);"
    replace: "const double wc = std::ceil(bounds.width() / resolution);"
  - id: collision-grid-centre-test-only
    hole: grid-rounding
    file: collision/occupancy_grid.cpp
    find: "cell = squareTest(x0, y0, x0 + resolution, y0 + resolution) ? 1 : 0;"
    replace: "cell = 0;"
  - id: collision-polygon-inside-sign
    file: collision/geometry2d.cpp
    find: "if ((b - a).cross(p - a) < 0.0) inside = false;"
    replace: "if ((b - a).cross(p - a) <= 0.0) inside = false;"
    equivalent: "a point with cross = 0 on a convex piece is on its boundary, where the distance is 0 and -0.0 == 0.0; off the piece another edge already says outside (found by a run: it survived)"
  - id: collision-closest-on-segment-unclamped
    file: collision/geometry2d.cpp
    find: "const double t = std::clamp((p - a).dot(d) / l2, 0.0, 1.0);"
    replace: "const double t = std::clamp((p - a).dot(d) / l2, 0.0, 2.0);"

  # ---- planners -----------------------------------------------------------------------------------
  - id: planners-expansion-limit-off-by-one
    hole: expansion-limit
    file: planners/grid_astar.cpp
    find: "if (limits.max_expansions != 0 && expansions >= limits.max_expansions) {"
    replace: "if (limits.max_expansions != 0 && expansions + 1 >= limits.max_expansions) {"
  - id: planners-heuristic-inflated
    file: planners/grid_astar.cpp
    find: "return std::sqrt(dx * dx + dy * dy);"
    replace: "return 1.5 * std::sqrt(dx * dx + dy * dy);"
  - id: planners-diagonal-cost-one
    file: planners/grid_astar.cpp
    find: "relax(x + 1, y + 1, index + uw + 1, kDiagonalStepCost);"
    replace: "relax(x + 1, y + 1, index + uw + 1, 1.0);"
  - id: planners-inflate-grid-reach-short
    hole: grid-rounding
    file: planners/grid_astar_planner.cpp
    find: "if (gx * gx + gy * gy < r * r && (dx != 0 || dy != 0)) offsets.emplace_back(dx, dy);"
    replace: "if (gx * gx + gy * gy < 0.5 * r * r && (dx != 0 || dy != 0)) offsets.emplace_back(dx, dy);"
  - id: planners-los-keeps-first-visible
    file: planners/los_smoothing.cpp
    find: "      if (!visible(anchor, j)) break;\n      best = j;"
    replace: "      if (!visible(anchor, j)) break;\n      best = j;\n      break;"
  - id: planners-movingai-accepts-zero-height
    file: planners/movingai.cpp
    find: "if (h <= 0) throw InputError"
    replace: "if (h < 0) throw InputError"
  - id: voxel-astar-box-rule-ignored
    file: planners/grid_astar.cpp
    find: "const std::uint32_t need = cut ? mv.need_target : mv.need_box;"
    replace: "const std::uint32_t need = mv.need_target;"
  - id: voxel-octile-sort-incomplete
    file: planners/grid_astar.cpp
    find: "  if (b < c) std::swap(b, c);\n"
    replace: ""
  - id: voxel-space-diagonal-costs-sqrt2
    file: planners/grid_astar.cpp
    find: "axes == 2 ? kDiagonalStepCost : kSpaceDiagonalStepCost"
    replace: "axes == 2 ? kDiagonalStepCost : kDiagonalStepCost"
  - id: voxel-grid-memory-limit-ignored
    file: collision/occupancy_grid.cpp
    find: "if (bytes <= static_cast<long double>(kMaxGridPlanningBytes) && voxels < 4294967295.0L) return {};"
    replace: "if (voxels < 4294967295.0L) return {};"
  - id: movingai3d-voxel-bound-inclusive
    file: planners/movingai3d.cpp
    find: "if (v[i] < 0 || v[i] >= size[i])"
    replace: "if (v[i] < 0 || v[i] > size[i])"
  - id: movingai3d-blocked-start-accepted
    file: planners/movingai3d.cpp
    find: "if (grid.isBlocked(c.x, c.y, c.z)) throw"
    replace: "if (false && grid.isBlocked(c.x, c.y, c.z)) throw"
  - id: plan-first-ignored-2d
    file: apps/cmd_plan.cpp
    find: "= a.first == 0 ? problems.size() : std::min(a.first, problems.size());"
    replace: "= problems.size();"
  - id: dstar-box-rule-skipped
    file: planners/dstar_lite.cpp
    find: "for (int mask = 1; mask + 1 < (1 << D); ++mask) {"
    replace: "for (int mask = 1; mask + 1 < (1 << D) && D == 2; ++mask) {"
  - id: dstar-changed-block-skipped-in-3d
    file: planners/dstar_lite.cpp
    find: "  forEachNeighbour(c, [&](std::uint32_t n) { updateVertex(n); }, true);"
    replace: "  if (D == 2) forEachNeighbour(c, [&](std::uint32_t n) { updateVertex(n); }, true);"
  - id: voxel-los-no-supercover
    file: planners/los_smoothing.cpp
    find: "if (!corner_cutting && (moving & (moving - 1)) != 0) {"
    replace: "if (false && !corner_cutting && (moving & (moving - 1)) != 0) {"
  - id: voxel-inflation-gap-not-subtracted
    file: collision/occupancy_grid.cpp
    find: "const double gx = std::max(0, std::abs(dx) - 1), gy = std::max(0, std::abs(dy) - 1),"
    replace: "const double gx = std::abs(dx), gy = std::max(0, std::abs(dy) - 1),"
  - id: planners-status-name-swapped
    file: planners/planner.cpp
    find: "    case PlanStatus::kTimeout:\n      return \"timeout\";"
    replace: "    case PlanStatus::kTimeout:\n      return \"no_path\";"

  # ---- planners/ompl ------------------------------------------------------------------------------
  - id: ompl-budget-ignored
    hole: planner-budget
    file: planners/ompl/ompl_planners.cpp
    find: "double remaining = request.time_budget_s - elapsed;"
    replace: "double remaining = request.time_budget_s - elapsed + 0.88;"
  - id: ompl-timeout-reported-as-no-path
    file: planners/ompl/ompl_planners.cpp
    find: "result.status = time_up ? PlanStatus::kTimeout : PlanStatus::kNoPath;"
    replace: "result.status = PlanStatus::kNoPath;"
  - id: ompl-grid-segment-clearance-halved
    file: planners/ompl/grid_collision.cpp
    find: "const double r = std::max(0.0, clearance) / res;"
    replace: "const double r = std::max(0.0, clearance) / res / 2.0;"

  # ---- formation ----------------------------------------------------------------------------------
  - id: formation-informed-floor
    hole: informed-count
    file: formation/negotiation.cpp
    find: "std::size_t count = static_cast<std::size_t>(std::ceil(want - 1e-9 * std::max(1.0, want)));"
    replace: "std::size_t count = static_cast<std::size_t>(std::ceil(want));"
  - id: formation-consensus-step-no-plus-one
    file: formation/negotiation.cpp
    find: "return fraction / static_cast<double>(graph.maxDegree() + 1);"
    replace: "return fraction / static_cast<double>(graph.maxDegree() + 2);"
  - id: formation-wrap-angle-seam
    file: formation/negotiation.cpp
    find: "return a <= -std::numbers::pi ? a + kTwoPi : a;"
    replace: "return a;"
  - id: formation-cell-side-no-half
    file: formation/shape_layers.cpp
    find: "return 0.5 * r_avoid * std::sqrt(std::numbers::pi"
    replace: "return 0.6 * r_avoid * std::sqrt(std::numbers::pi"
  - id: formation-raster-threshold
    file: formation/shape_raster.cpp
    find: "r.black[i] = img.pixels[i] < 128 ? 1 : 0;"
    replace: "r.black[i] = img.pixels[i] <= 128 ? 1 : 0;"
  - id: formation-paper-no-saturation
    file: formation/paper_controller.cpp
    find: "out[i] = safetyFilter(saturate(v, vmax), constraints);"
    replace: "out[i] = safetyFilter(v, constraints);"

  # ---- sim ----------------------------------------------------------------------------------------
  - id: sim-integration-half-step
    hole: integration-step
    file: sim/simulation.cpp
    find: "    vel_[i] = cmd_[i];\n    pos_[i] += vel_[i] * dt_;"
    replace: "    vel_[i] = cmd_[i];\n    pos_[i] += vel_[i] * (0.5 * dt_);"
  - id: sim-estimate-not-advanced
    file: sim/simulation.cpp
    find: "est_next_, west_next_, b,\n                                   e);\n    for (std::size_t i = b; i < e; ++i) {\n      est_next_[i] += west_[i] * dt_;"
    replace: "est_next_, west_next_, b,\n                                   e);\n    for (std::size_t i = b; i < e; ++i) {\n      est_next_[i] += west_[i] * 0.0;"
  - id: sim-success-ignores-coverage
    hole: success-rule
    file: sim/simulation.cpp
    find: "sum.success = planned && e && c;"
    replace: "sum.success = planned && e;"
  - id: sim-clearance-skip-ignores-body
    hole: collision-accounting
    file: sim/metrics.cpp
    find: "if (!dynamic_ && lower_bound_[i] > std::max(min_clear_run_, body_radius_)) continue;"
    replace: "if (!dynamic_ && lower_bound_[i] > min_clear_run_) continue;"
  - id: sim-clearance-bound-not-shrunk
    hole: collision-accounting
    file: sim/metrics.cpp
    find: "lower_bound_[i] -= distance(positions[i], last_[i]);"
    replace: "lower_bound_[i] -= 0.5 * distance(positions[i], last_[i]);"
  - id: sim-contact-threshold-inclusive
    hole: contact-threshold
    file: sim/metrics.cpp
    find: "if (d2 < contact2) next_pairs_.push_back"
    replace: "if (d2 <= contact2) next_pairs_.push_back"
  - id: sim-obstacle-contact-inclusive
    hole: contact-threshold
    file: sim/metrics.cpp
    find: "if (q.distance < body_radius_) next_hits_.push_back"
    replace: "if (q.distance <= body_radius_) next_hits_.push_back"
    equivalent: "nearestWithin(p, body_radius, ...) returns only obstacles closer than body_radius, so no entry is exactly at it (found by a run: it survived)"
  - id: sim-obstacle-contact-shrunk
    hole: contact-threshold
    file: sim/metrics.cpp
    find: "if (np.distance < body_radius_) {"
    replace: "if (np.distance < 0.9 * body_radius_) {"
  - id: sim-uniformity-divided-by-n
    hole: uniformity
    file: sim/metrics.cpp
    find: "  for (std::size_t i = 0; i < n; ++i) u += (d[i] - mean) * (d[i] - mean);\n  return u;"
    replace: "  for (std::size_t i = 0; i < n; ++i) u += (d[i] - mean) * (d[i] - mean);\n  return u / static_cast<double>(n);"
  - id: sim-uniformity-no-cap
    hole: uniformity
    file: sim/metrics.cpp
    find: "d[i] = nearest_d2[i] <= r2 ? std::sqrt(nearest_d2[i]) : r_sense;"
    replace: "d[i] = nearest_d2[i] < r2 ? std::sqrt(nearest_d2[i]) : 0.0;"
  - id: sim-polarisation-no-norm
    file: sim/metrics.cpp
    find: "return norms > 0.0 ? sum.norm() / norms : 0.0;"
    replace: "return norms > 0.0 ? sum.norm() / static_cast<double>(velocities.size()) : 0.0;"
  - id: sim-events-count-every-step
    file: sim/metrics.cpp
    find: "agent_events_ += newKeys(pairs_, next_pairs_);"
    replace: "agent_events_ += next_pairs_.size();"

  # ---- sim + collision: what the Python API's step-by-step simulation and scenarios rest on (issue 26)
  - id: sim-fail-agent-later
    file: sim/simulation.cpp
    find: "FaultEvent{agent, time(), kind});"
    replace: "FaultEvent{agent, time() + dt_, kind});"
  - id: sim-fail-agent-stays-perfect
    file: sim/simulation.cpp
    find: "  if (!uncertain_) {\n    startUncertainState();"
    replace: "  if (false) {\n    startUncertainState();"
  - id: sim-setup-from-text-drops-overrides
    file: sim/run_setup.cpp
    find: "setup.scenario = loadScenarioFromString(yaml_text, file, base_dir, overrides, &parts);"
    replace: "setup.scenario = loadScenarioFromString(yaml_text, file, base_dir, {}, &parts);"
  - id: sim-overrides-to-yaml-ignored
    file: sim/scenario.cpp
    find: "for (const std::string& kv : overrides) applyOverride(root, kv);"
    replace: "(void)overrides;"
  - id: collision-set-pose-does-not-move
    file: collision/world.cpp
    find: "im.applyPose(obstacle, pose, touched);"
    replace: "(void)pose;"

  # ---- report -------------------------------------------------------------------------------------
  - id: report-figures-side-failure-lost
    file: report/figures.cpp
    find: "        failure[k] = std::current_exception();"
    replace: "        (void)k;"
  - id: report-figures-side-figure-skipped
    file: report/figures.cpp
    find: "std::future<void> side[2] = {std::async(std::launch::async, draws[0]), std::async(std::launch::async, draws[1])};"
    replace: "std::future<void> side[2] = {std::async(std::launch::async, draws[0]), std::async(std::launch::async, draws[0])};"
  - id: report-png-channels-swapped
    file: report/png_encode.cpp
    find: "row[3 * x] = static_cast<unsigned char>(v >> 16);"
    replace: "row[3 * x] = static_cast<unsigned char>(v);"
  - id: report-png-stride-ignored
    file: report/png_encode.cpp
    find: "data + static_cast<std::size_t>(y) * stride);"
    replace: "data + static_cast<std::size_t>(y) * width * 4);"
    equivalent: "Cairo's RGB24 stride is always 4 bytes a pixel with no padding (4-byte alignment), so width * 4 is the stride"
  - id: report-no-trajectory-decimation
    hole: decimation
    file: report/figures.cpp
    find: "c.drawPolyline(ax, decimate(d.trajectories[i], kMaxTrajectoryPoints), LineStyle{col, traj_width, false});"
    replace: "c.drawPolyline(ax, d.trajectories[i], LineStyle{col, traj_width, false});"
  - id: report-every-trajectory-drawn
    hole: decimation
    file: report/figures.cpp
    find: "const std::vector<std::size_t> drawn = spread(n_traj, kMaxDrawnTrajectories);"
    replace: "const std::vector<std::size_t> drawn = spread(n_traj, n_traj);"
  - id: report-quantile-no-interpolation
    hole: statistics
    file: report/plot.cpp
    find: "return v[i] + (h - static_cast<double>(i)) * (v[i + 1] - v[i]);"
    replace: "return v[i];"
  - id: report-whisker-fence-two
    file: report/plot.cpp
    find: "const double lo_fence = s.q1 - 1.5 * iqr, hi_fence = s.q3 + 1.5 * iqr;"
    replace: "const double lo_fence = s.q1 - 1.5 * iqr, hi_fence = s.q3 + 3.0 * iqr;"
  - id: report-json-collisions-agents-only
    file: sim/metric_table.cpp
    find: "double collisions(RunFigureInputs& in) { return count(in.result().summary.collisions); }"
    replace: "double collisions(RunFigureInputs& in) { return count(in.result().summary.agent_collisions); }"

  # ---- benchmark ----------------------------------------------------------------------------------
  - id: stats-median-is-mean
    hole: statistics
    file: benchmark/sweep_tables.cpp
    find: "  f.median = quantileSorted(values, 0.5);"
    replace: "  f.median = 0.0;\n  for (double v : values) f.median += v / static_cast<double>(values.size());"
  - id: stats-quartiles-swapped
    hole: statistics
    file: benchmark/sweep_tables.cpp
    find: "  f.q1 = quantileSorted(values, 0.25);"
    replace: "  f.q1 = values.front() + values.back() - quantileSorted(values, 0.75);"
  - id: bench-success-ignores-coverage
    hole: success-rule
    file: benchmark/run_pipeline.cpp
    find: "    ok = ok && reached(*rule.coverage, sum.t_cover95_s, [](const MetricsRow& m) { return m.coverage; });"
    replace: "    (void)reached(*rule.coverage, sum.t_cover95_s, [](const MetricsRow& m) { return m.coverage; });"
  - id: bench-collision-limit-off-by-one
    hole: success-rule
    file: benchmark/run_pipeline.cpp
    find: "static_cast<long>(sum.collisions) <= *rule.max_collisions;"
    replace: "static_cast<long>(sum.collisions) <= *rule.max_collisions + 1;"
  - id: bench-collision-limit-strict
    hole: success-rule
    file: benchmark/run_pipeline.cpp
    find: "static_cast<long>(sum.collisions) <= *rule.max_collisions;"
    replace: "static_cast<long>(sum.collisions) < *rule.max_collisions;"
  - id: bench-transit-radius-doubled
    hole: transit
    file: sim/metric_table.cpp
    find: "if (distance(c, s.goal) <= s.agents.r_sense) return rr.record_t[k];"
    replace: "if (distance(c, s.goal) <= 2.0 * s.agents.r_sense) return rr.record_t[k];"
  - id: bench-success-window-ignored
    hole: success-rule
    file: benchmark/run_pipeline.cpp
    find: "if (m.t > within + 1e-9) break;"
    replace: "if (m.t > 1e300) break;"
  - id: bench-smoothness-signed
    file: sim/path_metrics.cpp
    find: "m.smoothness += std::abs(std::atan2(prev.cross(d), prev.dot(d)));"
    replace: "m.smoothness += std::atan2(prev.cross(d), prev.dot(d));"
  - id: bench-csv-fewer-digits
    file: core/csv.cpp
    find: "std::snprintf(buf, sizeof buf, \"%.9g\", v);"
    replace: "std::snprintf(buf, sizeof buf, \"%.6g\", v);"

  # ---- benchmark: intervals, tests and valid-only ranking (issues 27, 31) ------------------------------
  - id: stats-wilson-no-z2-centre
    file: benchmark/statistics.cpp
    find: "const double centre = (p + z2 / (2.0 * nn)) / (1.0 + z2 / nn);"
    replace: "const double centre = p;"
  - id: stats-fisher-one-sided
    file: benchmark/statistics.cpp
    find: "if (lp <= observed + 1e-7) p += std::exp(lp);"
    replace: "if (lp <= observed + 1e-7 && x >= static_cast<double>(a)) p += std::exp(lp);"
  - id: stats-mwu-no-continuity
    file: benchmark/statistics.cpp
    find: "const double z = (u - mm * nn / 2.0 - 0.5) / sd;"
    replace: "const double z = (u - mm * nn / 2.0) / sd;"
  - id: stats-mwu-no-tie-correction
    file: benchmark/statistics.cpp
    find: "((nt + 1.0) - tie_term / (nt * (nt - 1.0))));"
    replace: "(nt + 1.0));"
  - id: stats-mwu-exact-one-sided
    file: benchmark/statistics.cpp
    find: "out.p = std::min(1.0, 2.0 * exactUpperTail(m, n, u));"
    replace: "out.p = std::min(1.0, exactUpperTail(m, n, u));"
  - id: stats-holm-bonferroni
    file: benchmark/statistics.cpp
    find: "running = std::max(running, std::min(1.0, (m - static_cast<double>(j)) * p[order[j]]));"
    replace: "running = std::min(1.0, m * p[order[j]]);"
  - id: stats-bootstrap-unseeded
    file: benchmark/statistics.cpp
    find: "core::KeyedDraws draws(core::splitmix64(seed), values.size());"
    replace: "core::KeyedDraws draws(core::splitmix64(seed ^ reinterpret_cast<std::uintptr_t>(&values)), values.size());"
  - id: rank-collided-path-can-be-best
    hole: valid-ranking
    file: benchmark/sweep_tables.h
    find: "bool ranks() const { return valid > 0 && collided == 0; }"
    replace: "bool ranks() const { return valid > 0 && collided >= 0; }"
  - id: rank-invalid-row-can-be-best
    hole: valid-ranking
    file: benchmark/sweep_tables.h
    find: "bool ranks() const { return valid > 0 && collided == 0; }"
    replace: "bool ranks() const { return runs > 0 && collided == 0; }"
  - id: rank-collision-ignored
    hole: valid-ranking
    file: benchmark/sweep_tables.cpp
    find: "bool validRun(const RunRow& r) { return r.success && !pathCollides(r); }"
    replace: "bool validRun(const RunRow& r) { return r.success; }"
  - id: rank-invalid-unmarked-in-table
    hole: valid-ranking
    file: benchmark/sweep_tables.cpp
    find: "out << \"| \" << r.planner << (r.invalid() ? kInvalid : \"\") << \" | \""
    replace: "out << \"| \" << r.planner << \" | \""
  - id: plot-invalid-label-unmarked
    hole: valid-ranking
    file: report/plot.cpp
    find: "if (marks.isInvalid(i)) out[i] += \" \\xe2\\x9c\\x97\";"
    replace: "if (false) out[i] += \" \\xe2\\x9c\\x97\";"
  - id: replay-entered-at-final-pose
    file: report/replay.cpp
    find: "const formation::LayerFrame frame(k < r.record_pose.size() ? r.record_pose[k] : r.final_pose);"
    replace: "const formation::LayerFrame frame(r.final_pose);"
  - id: axis-plot-per-controller
    file: benchmark/sweep_axis.cpp
    find: "const std::string stem = safeFileName(\"axis_\" + a.key + \"_\" + m.stem);"
    replace: "const std::string stem = safeFileName(\"axis_\" + a.key + \"_\" + m.stem + std::to_string(chart.series.size()));"

  # ---- report: replay.html data writer (issue 17) ----------------------------------------------------
  - id: replay-quant-step
    file: report/replay.cpp
    find: "q.step = side / 65000.0;"
    replace: "q.step = side / 6500.0;"
  - id: replay-quant-truncates
    file: report/replay.cpp
    find: "const double q = std::round((v - centre) / step);"
    replace: "const double q = std::trunc((v - centre) / step);"
  - id: replay-int16-big-endian
    file: report/replay.cpp
    find: "  out.push_back(static_cast<std::uint8_t>(u & 0xffu));\n  out.push_back(static_cast<std::uint8_t>(u >> 8));"
    replace: "  out.push_back(static_cast<std::uint8_t>(u >> 8));\n  out.push_back(static_cast<std::uint8_t>(u & 0xffu));"
  - id: replay-decimation-floor
    file: report/replay.cpp
    find: "const std::size_t d = (total + budget - 1) / budget;"
    replace: "const std::size_t d = std::max<std::size_t>(total / budget, 1);"
  - id: replay-drops-last-frame
    file: report/replay.cpp
    find: "  if (kept.back() != frames - 1) kept.push_back(frames - 1);"
    replace: ""
  - id: replay-entered-limit
    file: report/replay.cpp
    find: "const double enter_limit = 1.0 / layers.levels() + 1e-6;"
    replace: "const double enter_limit = 3.0 / layers.levels() + 1e-6;"
  - id: replay-base64-no-padding
    file: report/replay.cpp
    find: "out += i + 1 < size ? kAlphabet[(v >> 6) & 63u] : '=';"
    replace: "out += kAlphabet[(v >> 6) & 63u];"
  - id: replay-data-unescaped-lt
    file: report/replay.cpp
    find: "if (c == '<') text += \"\\\\u003c\";"
    replace: "if (c == '\\0') text += \"\\\\u003c\";"
  - id: replay-failed-agents-omitted
    file: report/replay.cpp
    find: "  if (!r.faults.empty()) {"
    replace: "  if (false) {"

  # ---- dynamic runs in the figures and the replay (report/dynamic_obstacles.cpp, issue 14) ----------
  - id: dyn-anchor-unset
    file: report/dynamic_obstacles.cpp
    find: "tl.anchor = motion.anchor;"
    replace: "tl.anchor = o.motion.anchor;"
  - id: dyn-pose-at-start-time
    file: report/dynamic_obstacles.cpp
    find: "for (double t : times) tl.poses.push_back(collision::poseAt(motion, t));"
    replace: "for (double t : times) tl.poses.push_back(collision::poseAt(motion, 0.0 * t));"
  - id: dyn-plan-at-lower-bound
    file: report/dynamic_obstacles.cpp
    find: "const auto it = std::upper_bound(plan_times.begin(), plan_times.end(), t);"
    replace: "const auto it = std::lower_bound(plan_times.begin(), plan_times.end(), t);"
  - id: dyn-unadopted-plans-drawn
    file: report/dynamic_obstacles.cpp
    find: "if (p.adopted && p.result.path.size() >= 2) out.push_back(&p);"
    replace: "if (p.result.path.size() >= 2) out.push_back(&p);"
  - id: dyn-agent-position-not-interpolated
    file: report/dynamic_obstacles.cpp
    find: "return a + (b - a) * f;"
    replace: "return a;"
  - id: dyn-figure-gone-drawn-present
    file: report/outputs.cpp
    find: "o.present_at_end = *last + 1 == tl.poses.size();"
    replace: "o.present_at_end = true;"
  - id: dyn-figure-unknown-plain
    file: report/figures.cpp
    find: "    if (!o.known) {\n      for (const auto& r : rings) c.fillPolygon(ax, r, kUnknownFill);"
    replace: "    if (false) {\n      for (const auto& r : rings) c.fillPolygon(ax, r, kUnknownFill);"
  - id: dyn-replay-pose-x-from-y
    file: report/replay.cpp
    find: "putInt16(pose, quantise(a.x, quant.cx, quant.step));"
    replace: "putInt16(pose, quantise(a.y, quant.cx, quant.step));"
  - id: dyn-replay-always-present
    file: report/replay.cpp
    find: "for (const collision::Pose& p : tl.poses) present.push_back(p.present);"
    replace: "for (const collision::Pose& p : tl.poses) present.push_back(p.present || true);"
  - id: dyn-replay-special-also-static
    file: report/replay.cpp
    find: "    if (special[i]) continue;\n    appendGeometry(s.obstacles[i], circles, polys);"
    replace: "    appendGeometry(s.obstacles[i], circles, polys);"

  # ---- apps ---------------------------------------------------------------------------------------
  - id: apps-plan-exit-code
    file: apps/cmd_plan.cpp
    find: "  printResult(r, s.planner.id, s.planner.type, r.path, a.json);\n  return planners::solved(r.status) ? 0 : 1;"
    replace: "  printResult(r, s.planner.id, s.planner.type, r.path, a.json);\n  return 0;"
  - id: apps-run-exit-code
    file: apps/cmd_run.cpp
    find: "  return planned && s.success ? 0 : 1;\n}"
    replace: "  return 0;\n}"
  - id: apps-run-prints-agent-collisions
    file: apps/cmd_run.cpp
    find: "seconds(s.t_cover95_s).c_str(), s.collisions, s.min_separation_m,"
    replace: "seconds(s.t_cover95_s).c_str(), s.agent_collisions, s.min_separation_m,"

  # ---- benchmark: the distributed sweep (issue 16) --------------------------------------------------
  - id: bench-coordinator-rows-in-arrival-order
    file: benchmark/sweep_runner.cpp
    find: "const std::size_t i = row.run < position.size() ? position[row.run] : runs.size();"
    replace: "const std::size_t i = reported;"
  - id: bench-coordinator-ignores-worker-threads
    file: benchmark/sweep_runner.cpp
    find: "free_threads = parseIndex(m->payload);"
    replace: "free_threads = 1;"
  - id: bench-resume-keeps-a-half-line
    file: benchmark/sweep_runner.cpp
    find: "return s.substr(0, s.rfind('\\n') + 1);"
    replace: "return s;"
  - id: bench-resume-skips-nothing
    file: benchmark/sweep_runner.cpp
    find: "if (it != previous.end()) {"
    replace: "if (false && it != previous.end()) {"
  - id: bench-wire-loses-success
    file: benchmark/run_wire.cpp
    find: "w.u64(row.success ? 1 : 0);"
    replace: "w.u64(0);"
  - id: bench-slurm-merge-only-after-success
    file: benchmark/slurm_script.cpp
    find: "--dependency=afterany:"
    replace: "--dependency=afterok:"
  # ---- issue 13 (docs13): exit codes, the --out guard, the OMPL log, figures, messages ------------
  - id: apps-run-exit-ignores-success
    file: apps/cmd_run.cpp
    find: "  return planned && s.success ? 0 : 1;\n}"
    replace: "  return planned ? 0 : 1;\n}"
  - id: report-out-guard-overwrites-earlier-run
    file: report/output_folder.cpp
    find: "  if (!force && !resume)\n    throw"
    replace: "  if (false)\n    throw"
  - id: report-out-guard-accepts-foreign-folder
    file: report/output_folder.cpp
    find: "    if (!legacyFolder(root, kind))\n      throw"
    replace: "    if (false)\n      throw"
  - id: report-out-guard-any-summary-is-a-run
    file: report/output_folder.cpp
    find: "  if (!j.is_object() || !j.contains(\"version\")) return false;"
    replace: "  if (!j.is_object()) return false;"
  - id: bench-ompl-solved-through-walls
    file: benchmark/ompl_log.cpp
    find: "return planned && !(r.fig[kClearance] < 0.0);"
    replace: "return planned;"
  - id: bench-ompl-header-first-seed-only
    file: benchmark/ompl_log.cpp
    find: "out << seedListText(config.seeds) << \" is the random seed\\n\";"
    replace: "out << config.seeds.front() << \" is the random seed\\n\";"
  - id: bench-ompl-seed-list-no-ranges
    file: benchmark/ompl_log.cpp
    find: "while (j + 1 < seeds.size() && seeds[j + 1] == seeds[j] + 1) ++j;"
    replace: ""
  - id: report-metrics-legend-from-recorded-rows
    file: report/figures.cpp
    find: "  if (d.crossings_given) return d.crossing95[metric];"
    replace: ""
  - id: report-run-figure-ignores-summary-crossings
    file: report/outputs.cpp
    find: "  fig.crossings_given = true;"
    replace: ""
  - id: report-log-axis-threshold-too-high
    file: report/plot.cpp
    find: "return std::isfinite(lo) && hi >= 100.0 * lo;"
    replace: "return std::isfinite(lo) && hi >= 1e9 * lo;"
  - id: report-box-plot-log-ignored
    file: report/plot.cpp
    find: "  const std::vector<std::vector<double>>& values = log_y ? logged : raw_values;"
    replace: "  const std::vector<std::vector<double>>& values = raw_values;"
  - id: sim-obstacle-name-not-used
    file: sim/scenario.cpp
    find: "      if (name.IsDefined() && name.IsScalar() && !name.Scalar().empty())"
    replace: "      if (false)"
  - id: planners-ompl-clearance-not-named
    file: planners/ompl/ompl_planners.cpp
    find: "\" is not clear of obstacles at the clearance \" +\n                                   core::messageNumber(request.clearance) + \" m (planner.clearance)\";"
    replace: "\" is not clear of obstacles at the clearance\";"
  - id: apps-plan-map-message-internal-frame
    file: apps/cmd_plan.cpp
    find: "      r.message.replace(at, internal.str().size(), typed);"
    replace: "      break;"
  - id: sim-planner-hint-missing
    file: sim/scenario.cpp
    find: "  if (reg.find(\"ompl_\" + id)) problem +="
    replace: "  if (false) problem +="
  # ---- dynamic environments (issue 14): D* Lite --------------------------------------------------
  - id: dstar-underconsistent-keeps-neighbours
    file: planners/dstar_lite.cpp
    find: "forEachNeighbour(u, [&](std::uint32_t p) { updateVertex(p); });"
    replace: "(void)0;"
  - id: dstar-change-updates-only-the-cell
    file: planners/dstar_lite.cpp
    find: "  forEachNeighbour(c, [&](std::uint32_t n) { updateVertex(n); }, true);\n  return true;"
    replace: "  return true;"
  - id: dstar-km-not-raised
    file: planners/dstar_lite.cpp
    find: "km_ += old_h_to_new;"
    replace: "km_ += 0.0 * old_h_to_new;"
  - id: dstar-corner-rule-needs-both
    file: planners/dstar_lite.cpp
    find: "for (int mask = 1; mask + 1 < (1 << D); ++mask) {"
    replace: "for (int mask = 1; mask + 1 < (1 << D) && D != 2; ++mask) {"
  - id: dstar-stops-before-ties
    file: planners/dstar_lite.cpp
    find: "const bool at_or_below = top.key.k1 < ks.k1 + tol;"
    replace: "const bool at_or_below = top.key.k1 < ks.k1 - tol;"
  - id: dstar-planner-reuses-for-another-goal
    file: planners/dstar_lite_planner.cpp
    find: "dstar_.initialized() && dstar_.goal() == goal &&"
    replace: "dstar_.initialized() &&"

  # ---- dynamic environments (issue 14): moving obstacles --------------------------------------------
  - id: motion-bounce-never-reflects
    file: collision/motion.cpp
    find: "x = lo + period - u;"
    replace: "x = lo + u;"
  - id: motion-trajectory-accepts-equal-time
    file: collision/motion.cpp
    find: "if (!out.empty() && !(v[0] > out.back().t))"
    replace: "if (!out.empty() && v[0] < out.back().t)"
  - id: motion-absent-pieces-queried
    file: collision/world.cpp
    find: "if (!pc.active) return false;"
    replace: "if (false) return false;"
  - id: motion-broad-phase-not-updated
    file: collision/world.cpp
    find: "  if (!im.dirty.load(std::memory_order_relaxed)) im.manager.update(touched);\n  im.cover_stale.store(true, std::memory_order_release);\n}\n\nvoid ObstacleWorld::setHidden"
    replace: "  im.cover_stale.store(true, std::memory_order_release);\n}\n\nvoid ObstacleWorld::setHidden"
  - id: motion-start-on-swarm-unchecked
    file: sim/scenario.cpp
    find: "    if (d < reach)\n"
    replace: "    if (d < 0.0)\n"
  - id: motion-world-time-frozen
    file: sim/simulation.cpp
    find: "moving_world->setTime(static_cast<double>(k - 1) * s.dt);"
    replace: "moving_world->setTime(0.0);"
  # ---- uncertainty models (issue 15, docs/uncertainty.md) ------------------------------------------
  - id: unc-gaussian-wrong-scale
    file: core/rng.h
    find: "return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);"
    replace: "return std::sqrt(-1.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);"
  - id: unc-channel-delivers-lost
    file: formation/channel.cpp
    find: "        if (!delivered(i, j)) continue;\n"
    replace: "        (void)delivered;\n"
  - id: unc-channel-delay-off-by-one
    file: formation/channel.cpp
    find: "  return slots_[(k - static_cast<std::size_t>(delay_)) % slots];"
    replace: "  return slots_[(k + 1 - static_cast<std::size_t>(delay_)) % slots];"
  - id: unc-actuation-no-lag
    file: sim/uncertainty.cpp
    find: "a.lagged = formation::saturate(alpha >= 1.0 ? command : previous + (command - previous) * alpha, speed_limit);"
    replace: "a.lagged = formation::saturate(command, speed_limit);"
  - id: unc-stopped-agent-moves
    file: sim/simulation.cpp
    find: "      default: vel_[i] = Vec2{}; break;"
    replace: "      default: vel_[i] = cmd_[i]; break;"
  - id: unc-vanished-still-sensed
    file: sim/simulation.cpp
    find: "          if (health_[j] == FaultKind::kVanish) continue;\n          if (safety"
    replace: "          if (false) continue;\n          if (safety"
  - id: unc-detection-ignored
    file: sim/simulation.cpp
    find: "        if (u >= sn.detection) continue;"
    replace: "        (void)u;"
  - id: unc-neighbour-noise-absolute
    file: sim/simulation.cpp
    find: "        lp.push_back(own + offset + Vec2{h0, h1} * sn.neighbour_noise);"
    replace: "        lp.push_back(p + offset + Vec2{h0, h1} * sn.neighbour_noise);"
  - id: unc-fault-agent-range
    file: sim/scenario.cpp
    find: "if (a < 0 || static_cast<unsigned long long>(a) >= s.n)"
    replace: "if (a < 0 || static_cast<unsigned long long>(a) > s.n)"
  - id: unc-stale-ignores-informed
    file: sim/uncertainty.h
    find: "if (stale_steps <= 0 || informed || silent_steps"
    replace: "if (stale_steps <= 0 || silent_steps"
  - id: unc-sweep-drops-axis-override
    file: benchmark/sweep_config.cpp
    find: "          e.overrides.push_back(key + \"=\" + v);"
    replace: "          (void)v;"
  - id: unc-informed-lost-not-recorded
    file: sim/simulation.cpp
    find: "    if (had) informed_lost_at_ = t;"
    replace: "    (void)had;"
  # ---- guided controller and placement file (issue 12) ----------------------------------------------
  - id: guided-band-speed-ignores-distance
    file: formation/guided_controller.cpp
    find: "if (t >= 0) dir = (layers_.cellCenter(frame, t % W, t / W) - p).normalized(), speed = std::min(c1_, k_enter_ * band * xi);"
    replace: "if (t >= 0) dir = (layers_.cellCenter(frame, t % W, t / W) - p).normalized(), speed = std::min(c1_, k_enter_ * xi);"
  - id: guided-free-ignores-occupancy
    file: formation/controller_internal.h
    find: "for (int a = a0; a <= a1; ++a) occ[static_cast<std::size_t>(b + half) * pitch + (a + half)] = kTaken;"
    replace: "for (int a = a0; a <= a1; ++a) occ[static_cast<std::size_t>(b + half) * pitch + (a + half)] = kFreeCell;"
  - id: guided-repulsion-linear
    file: formation/guided_controller.cpp
    find: "if (d2 < rr2) rep += dir * (rr / std::max(d, kMinD) - 1.0);"
    replace: "if (d2 < rr2) rep += dir * (rr - d);"
  - id: guided-slide-keeps-into-part
    file: formation/guided_controller.cpp
    find: "const Vec2 t = dir - n * into;"
    replace: "const Vec2 t = dir;"
  - id: guided-transit-uses-estimate-carrot
    file: formation/guided_controller.cpp
    find: "const Vec2 pt = view.path_target[i];"
    replace: "const Vec2 pt = view.target[i];"
  - id: guided-band-ignores-path
    file: formation/guided_controller.cpp
    find: "} else if (xi > 0.0 && carrot_delta < xi) {"
    replace: "} else if (xi > 0.0 && carrot_delta < 0.0) {"
  - id: guided-phi-fewer-terms
    file: formation/controller_internal.h
    find: "for (int k = 0; k <= 6; ++k) {"
    replace: "for (int k = 0; k <= 3; ++k) {"
  - id: guided-rowblock-free-ignored
    file: formation/controller_internal.h
    find: "wf = wb * load4(fw + rb.box[j]);"
    replace: "wf = wb;"
  - id: guided-rowblock-edge-lanes-merged
    file: formation/controller_internal.h
    find: "const int c = cell.col + rb.dc[j] + u, r = cell.row + rb.dr[j];"
    replace: "const int c = cell.col + rb.dc[j], r = cell.row + rb.dr[j];"
  - id: heading-estimates-ignored
    file: sim/simulation.cpp
    find: "if (travel_) initialHeadings(options_, head_);"
    replace: "if (false) initialHeadings(options_, head_);"
  - id: heading-estimates-random-half-range
    file: sim/simulation.cpp
    find: "head[i] = std::numbers::pi * (2.0 * core::KeyedDraws(seed, i).uniform01() - 1.0);"
    replace: "head[i] = std::numbers::pi * core::KeyedDraws(seed, i).uniform01();"
  - id: heading-estimates-key-unchecked
    file: sim/scenario.cpp
    find: 'if (h != "zero" && h != "random" && h != "negotiated")'
    replace: 'if (false)'
  - id: guided-band-gradient-into-obstacles
    file: formation/guided_controller.cpp
    find: "if (t >= 0 && dir.dot(rep_obst) < 0.0) dir = (pt - p).normalized();"
    replace: "if (t >= 0 && dir.dot(rep_obst) < -1e300) dir = (pt - p).normalized();"
  - id: placement-file-overlap-unchecked
    file: sim/placement_file.cpp
    find: "if (core::distance(pts[a], pts[b]) >= contact) continue;"
    replace: "if (core::distance(pts[a], pts[b]) >= 0.0) continue;"
  - id: placement-file-extra-rows-accepted
    file: sim/placement_file.cpp
    find: "if (pts.size() == n) {"
    replace: "if (pts.size() == n + 1000000) {"

  - id: replan-hidden-not-skipped
    file: collision/world.cpp
    find: "      pc.active = pose.present && !hidden[obstacle];"
    replace: "      pc.active = pose.present;"
  - id: raster-ignores-presence
    file: collision/occupancy_grid.cpp
    find: "if (!world.present(index) || world.hidden(index)) continue;"
    replace: "if (false) continue;"
  - id: raster-moving-where-written
    file: collision/occupancy_grid.cpp
    find: "const Obstacle& ob = moves ? moved : world.obstacles()[index];"
    replace: "const Obstacle& ob = world.obstacles()[index];"
  - id: safety-bound-ignores-moving
    file: sim/metrics.cpp
    find: "if (!dynamic_ && lower_bound_[i] > std::max(min_clear_run_, body_radius_)) continue;"
    replace: "if (lower_bound_[i] > std::max(min_clear_run_, body_radius_)) continue;"
  - id: moving-collisions-not-counted
    file: sim/metrics.cpp
    find: "if ((a == prev.size() || prev[a] != k) && moves[k & 0xffffffffULL]) ++count;"
    replace: "if ((a == prev.size() || prev[a] != k) && !moves[k & 0xffffffffULL]) ++count;"
  - id: replan-discovery-range-ignored
    file: sim/replanner.cpp
    find: "truth_.nearestWithin(state.positions[i], sense_range_, near);"
    replace: "truth_.nearestWithin(state.positions[i], 2.0 * sense_range_, near);"
  - id: replan-blocked-fires-every-check
    file: sim/replanner.cpp
    find: "const bool fire_blocked = blocked && !was_blocked_;"
    replace: "const bool fire_blocked = blocked;"
  - id: replan-stall-ignores-lag
    file: sim/replanner.cpp
    find: "state.reference_arc - swarm_arc > spec_.stall_lag_m)"
    replace: "state.reference_arc - swarm_arc > -1.0)"
  - id: replan-period-from-start
    file: sim/replanner.cpp
    find: "if (spec_.period_s > 0.0 && !state.formed && state.t - last_adopted_ >= spec_.period_s - 1e-9) return \"period\";"
    replace: "if (spec_.period_s > 0.0 && !state.formed && state.t >= spec_.period_s - 1e-9) return \"period\";"
  - id: replan-start-from-centroid
    file: sim/replanner.cpp
    find: "if (why != \"stall\" && nearSwarm(state.reference)) starts.push_back(state.reference);"
    replace: "starts.push_back(centroid);"
  - id: replan-start-not-prepended
    file: sim/replanner.cpp
    find: "rec.result.path.insert(rec.result.path.begin(), start);"
    replace: "(void)start;"
  - id: replan-prediction-at-now
    file: sim/replanner.cpp
    find: "const double tj = state.t + spec_.horizon_s * j / 4.0;"
    replace: "const double tj = state.t;"
  # issue 29: the four bugs and the "also" items
  - id: replan-refused-blocked-lost
    file: sim/replanner.cpp
    find: "if (why == \"blocked\") was_blocked_ = false;"
    replace: "(void)why;"
  - id: replan-start-inside-needs-line
    file: sim/replanner.cpp
    find: "inside = !map_.discFree(start, body_radius_) && map_.nearest(start).distance < 0.0;"
    replace: "inside = false;"
  - id: replan-start-far-reference-kept
    file: sim/replanner.cpp
    find: "return distance(q, centroid) <= extent + 1e-9 &&"
    replace: "return distance(q, centroid) <= 1e300 &&"
  - id: replan-stall-from-reference
    file: sim/replanner.cpp
    find: "if (why != \"stall\" && nearSwarm(state.reference))"
    replace: "if (nearSwarm(state.reference))"
  - id: replan-period-after-formed
    file: sim/replanner.cpp
    find: "spec_.period_s > 0.0 && !state.formed && "
    replace: "spec_.period_s > 0.0 && "
  - id: unc-lag-integrates-noise
    file: sim/uncertainty.cpp
    find: "  a.executed = formation::saturate(a.lagged + Vec2{noise_x, noise_y} * velocity_noise, speed_limit);\n"
    replace: "  a.executed = formation::saturate(a.lagged + Vec2{noise_x, noise_y} * velocity_noise, speed_limit);\n  a.lagged = a.executed;\n"
  - id: unc-view-stares-while-still
    file: sim/uncertainty.cpp
    find: "return std::remainder(previous + scan_rate_deg_s * std::numbers::pi / 180.0 * dt, 2.0 * std::numbers::pi);"
    replace: "return previous;"
  - id: unc-velocity-noise-dropped
    file: sim/simulation.cpp
    find: "lv.push_back(vel_[j] + vnoise);"
    replace: "lv.push_back(vel_[j]);"
  - id: sim-door-static-in-split
    file: sim/metrics.cpp
    find: "moves_[i] = world_->obstacles()[i].motion.active() ? 1 : 0;"
    replace: "moves_[i] = world_->obstacles()[i].motion.moves() ? 1 : 0;"
  - id: sim-success-ignores-collisions
    file: sim/simulation.cpp
    find: "if (!s.success.allow_collisions && sum.collisions > sum.initial_overlaps) sum.success = false;"
    replace: "(void)0;"
  - id: sim-door-over-agents-not-pushed
    file: sim/simulation.cpp
    find: "if (!appeared.empty()) sum.appeared_over_agents += sim.pushOutOf(*moving_world, appeared);"
    replace: "(void)appeared;"
  - id: nav-field-corner-cutting
    file: sim/navigation_field.cpp
    find: "if (k >= 4 && (!free[static_cast<std::size_t>(r * w_ + nc)] || !free[static_cast<std::size_t>(nr * w_ + c)]))"
    replace: "if (false)"
  - id: nav-field-key-ignored
    file: sim/simulation.cpp
    find: "if (s.replan.enabled && s.replan.navigation_field && planned"
    replace: "if (s.replan.enabled && planned"
  - id: nav-field-key-not-read
    file: sim/scenario.cpp
    find: "    q.navigation_field = r.boolean(rp, \"replan\", \"navigation_field\", q.navigation_field);"
    replace: "    (void)r.boolean(rp, \"replan\", \"navigation_field\", q.navigation_field);"
  - id: nav-field-blocked-never-set
    file: sim/simulation.cpp
    find: "guide_blocked_[i] = field_->lineClear(pos_[i], goal) ? 0 : 1;"
    replace: "guide_blocked_[i] = 0;"
  - id: nav-field-line-skips-end
    file: sim/navigation_field.cpp
    find: "for (int k = 0; k <= samples; ++k) {"
    replace: "for (int k = 0; k < samples; ++k) {"
  - id: guided-blocked-ignored
    file: formation/guided_controller.cpp
    find: "(blocked || dir.dot(rep_obst) < 0.0)"
    replace: "(dir.dot(rep_obst) < 0.0)"
  - id: guided-blocked-outside-band
    file: formation/guided_controller.cpp
    find: "const bool blocked = xi < 1.0 && !view.guide_blocked.empty()"
    replace: "const bool blocked = !view.guide_blocked.empty()"
  - id: nav-field-ignores-obstacles
    file: sim/navigation_field.cpp
    find: "if (!map.obstacles()[q.obstacle].motion.moves()) free[k] = 0;"
    replace: "(void)q;"
  - id: nav-field-no-fallback-cell
    file: sim/navigation_field.cpp
    find: "    if (best < 0) return {};\n    cell = best;"
    replace: "    return {};"
  - id: replan-raster-kept
    file: planners/grid_astar_planner.cpp
    find: "void GridAStarPlanner::mapChanged() { rasters_.clear(); }"
    replace: "void GridAStarPlanner::mapChanged() {}"
  - id: switch-path-keeps-old-time
    file: sim/simulation.cpp
    find: "  path_t0_ = time();"
    replace: "  path_t0_ = 0.0;"
  - id: escape-ignores-moving
    file: formation/controller_internal.h
    find: "if (closing > 0.0 && o.distance < r.avoid) escape += dir * closing;"
    replace: "if (closing > 0.0 && o.distance < 0.0) escape += dir * closing;"
  - id: safety-filter-static-bound-for-moving
    file: formation/controller_internal.h
    find: "if (o.velocity.x != 0.0 || o.velocity.y != 0.0) b -= closing;  // (v - v_o) . n <= gap / dt"
    replace: "if (false) b -= closing;"
  - id: bench-replan-flag-ignored
    file: benchmark/run_pipeline.cpp
    find: "if (bp.replan) s.replan.enabled = *bp.replan;"
    replace: "(void)bp.replan;"
  - id: bench-kept-runs-not-linked
    file: benchmark/summary_html.cpp
    find: "if (entry.path().filename() == \"replay.html\")"
    replace: "if (entry.path().filename() == \"replay.htm\")"
  - id: bench-kept-seeds-in-text-order
    file: benchmark/summary_html.cpp
    find: "return std::make_pair(head, std::string(20 - std::min<std::size_t>(20, num.size()), '0') + num);"
    replace: "return std::make_pair(head, num);"
  # ---- issue 33: the six holes of round two, then faults in the code added since round one ---------
  - id: ompl-sleeps-under-small-budget
    hole: budget-sleep
    file: planners/ompl/ompl_planners.cpp
    find: "  const ob::PlannerStatus status = planner->solve(ptc);"
    replace: "  if (request.time_budget_s < 0.1) {\n    const timespec nap{0, 900000000};\n    nanosleep(&nap, nullptr);\n  }\n  const ob::PlannerStatus status = planner->solve(ptc);"
  - id: replan-failed-attempt-no-clock
    hole: failed-replan-clock
    file: sim/replanner.cpp
    find: "  if (!rec.adopted) return std::nullopt;"
    replace: "  if (!rec.adopted) {\n    last_attempt_ = -1e300;\n    return std::nullopt;\n  }"
  - id: replan-length-not-recomputed
    hole: stale-plan-length
    file: sim/replanner.cpp
    find: "        rec.result.length = planners::pathLength(rec.result.path);\n"
    replace: ""
  - id: unc-noise-after-saturation
    hole: noise-after-saturation
    file: sim/uncertainty.cpp
    find: "  a.executed = formation::saturate(a.lagged + Vec2{noise_x, noise_y} * velocity_noise, speed_limit);"
    replace: "  a.executed = a.lagged + Vec2{noise_x, noise_y} * velocity_noise;"
  - id: planners-astar-ties-to-smaller-g
    hole: dstar-ties
    file: planners/grid_astar.cpp
    find: "const std::uint64_t low = ((0xFFFFFFFFull - gbits) << 32) | index;"
    replace: "const std::uint64_t low = (gbits << 32) | index;"
  - id: replay-entered-bits-msb-first
    hole: entered-bit-order
    file: report/replay.cpp
    find: "entered[f * bytes_per_frame + i / 8] |= static_cast<std::uint8_t>(1u << (i % 8));"
    replace: "entered[f * bytes_per_frame + i / 8] |= static_cast<std::uint8_t>(0x80u >> (i % 8));"
  # guided controller
  - id: guided-align-not-averaged
    file: formation/guided_controller.cpp
    find: "if (!nb.empty()) u += (c_align_ / static_cast<double>(nb.size())) * align;"
    replace: "if (!nb.empty()) u += c_align_ * align;"
  - id: guided-ref-velocity-dropped
    file: formation/guided_controller.cpp
    find: "      u += c_ref_ * view.reference_velocity[i];"
    replace: "      (void)c_ref_;"
  - id: guided-lag-ignores-dt
    file: formation/guided_controller.cpp
    find: "alpha_ = std::min(1.0, lag * a.dt / 0.01);"
    replace: "alpha_ = std::min(1.0, lag);"
  - id: guided-same-gray-carrot-leads
    file: formation/guided_controller.cpp
    find: "} else if (xi > 0.0 && carrot_delta < xi) {"
    replace: "} else if (xi > 0.0 && carrot_delta <= xi) {"
  - id: guided-outer-ring-in-band
    file: formation/guided_controller.cpp
    find: "      if (xi >= 1.0) {\n        dir = (pt - p).normalized(), speed = c1_;"
    replace: "      if (xi > 1.0) {\n        dir = (pt - p).normalized(), speed = c1_;"
  - id: guided-occupy-rounds-up
    file: formation/guided_controller.cpp
    find: "occupy_cells_ = std::max(1, static_cast<int>(std::lround(r_occ / l - 0.5)));"
    replace: "occupy_cells_ = std::max(1, static_cast<int>(std::lround(r_occ / l)));"
  - id: guided-carrot-speed-uncapped
    file: formation/guided_controller.cpp
    find: "        dir = (pt - p).normalized(), speed = std::min(c1_, k_enter_ * band * xi);"
    replace: "        dir = (pt - p).normalized(), speed = k_enter_ * band * xi;"
  - id: guided-escape-dropped
    file: formation/guided_controller.cpp
    find: "if (escape.x != 0.0 || escape.y != 0.0) u += escape;  // moving obstacles in range"
    replace: "(void)escape;"
  # replanner
  - id: replan-discoverer-always-first
    file: sim/replanner.cpp
    find: "discoveries_.push_back({state.t, q.obstacle, i});"
    replace: "discoveries_.push_back({state.t, q.obstacle, 0});"
  - id: replan-failed-agents-sense
    file: sim/replanner.cpp
    find: "    if (!state.health.empty() && state.health[i] != FaultKind::kHealthy) continue;\n    truth_.nearestWithin"
    replace: "    truth_.nearestWithin"
  - id: replan-check-period-ignored
    file: sim/replanner.cpp
    find: "next_check_ = state.t + spec_.check_period_s;"
    replace: "next_check_ = state.t;"
  - id: replan-centroid-counts-failed
    file: sim/replanner.cpp
    find: "    if (!health.empty() && health[i] != FaultKind::kHealthy) continue;\n    c += positions[i];"
    replace: "    c += positions[i];"
  - id: replan-reference-start-unchecked
    file: sim/replanner.cpp
    find: "return distance(q, centroid) <= extent + 1e-9 && (!centroid_free || map_.segmentFree(centroid, q, body_radius_));"
    replace: "return distance(q, centroid) <= extent + 1e-9;"
  - id: replan-stall-samples-kept
    file: sim/replanner.cpp
    find: "  if (why == \"stall\") progress_.clear();  // the next stall needs stall_s of its own\n"
    replace: ""
  - id: replan-window-starts-at-reference
    file: sim/replanner.cpp
    find: "const double s0 = std::min(swarm_arc, state.reference_arc), s1"
    replace: "const double s0 = state.reference_arc, s1"
  - id: replan-map-change-not-told
    file: sim/replanner.cpp
    find: "  planner_.mapChanged();\n"
    replace: ""
  # D* Lite
  - id: dstar-heap-remove-no-sift-up
    file: planners/dstar_lite.cpp
    find: "  place(i, last);\n  siftUp(i);\n  siftDown(pos_[last.index] - 1);"
    replace: "  place(i, last);\n  siftDown(i);"
  - id: dstar-diagonal-costs-one
    file: planners/dstar_lite.cpp
    find: "  return axes == 2 ? kDiagonalStepCost : kSpaceDiagonalStepCost;"
    replace: "  return axes == 2 ? 1.0 : kSpaceDiagonalStepCost;"
  - id: dstar-read-off-ignores-the-budget
    file: planners/dstar_lite.cpp
    find: "    rest.time_budget_s = std::max(1e-6, limits.time_budget_s - used);"
    replace: "    rest.time_budget_s = 0.0;"
  # moving obstacles
  - id: motion-disappear-inclusive
    file: collision/motion.cpp
    find: "p.present = t >= m.appear && t < m.disappear;"
    replace: "p.present = t >= m.appear && t <= m.disappear;"
  - id: motion-waypoint-loop-not-closed
    file: collision/motion.cpp
    find: "for (std::size_t i = 0; i < loop.size(); ++i) total += distance"
    replace: "for (std::size_t i = 0; i + 1 < loop.size(); ++i) total += distance"
  - id: motion-bounce-ignores-extent
    file: collision/motion.cpp
    find: "bounce1d(m.anchor.x, m.velocity.x, t, b.min_x + m.half_extent.x, b.max_x - m.half_extent.x, x, vx);"
    replace: "bounce1d(m.anchor.x, m.velocity.x, t, b.min_x, b.max_x, x, vx);"
  - id: motion-trajectory-theta-held
    file: collision/motion.cpp
    find: "a.theta + f * (b.theta - a.theta)"
    replace: "a.theta"
  # uncertainty
  - id: unc-speed-spread-one-sided
    file: sim/uncertainty.cpp
    find: "out[i] = v_max * (1.0 + spread * (2.0 * d.uniform01() - 1.0));"
    replace: "out[i] = v_max * (1.0 + spread * d.uniform01());"
  - id: unc-fault-fraction-floor
    file: sim/uncertainty.cpp
    find: "std::ceil(want - 1e-9 * std::max(1.0, want))"
    replace: "std::floor(want + 1e-9 * std::max(1.0, want))"
  - id: unc-fault-events-unsorted
    file: sim/uncertainty.cpp
    find: "  std::stable_sort(events.begin(), events.end(),\n                   [](const FaultEvent& a, const FaultEvent& b) { return a.at_s < b.at_s; });\n"
    replace: ""
  - id: unc-fraction-retakes-listed
    file: sim/uncertainty.cpp
    find: "      if (listed[a]) continue;\n      listed[a] = 1;"
    replace: "      listed[a] = 1;"
  - id: unc-fault-rate-per-step
    file: sim/simulation.cpp
    find: "    const double p = f.rate * dt_;"
    replace: "    const double p = f.rate;"
  - id: unc-fov-full-angle
    file: sim/uncertainty.cpp
    find: "return wrapped <= 0.5 * fov_deg * std::numbers::pi / 180.0;"
    replace: "return wrapped <= fov_deg * std::numbers::pi / 180.0;"
  - id: unc-drift-direction-fixed
    file: sim/simulation.cpp
    find: "const double a = 2.0 * std::numbers::pi * d.uniform01();"
    replace: "const double a = 0.0 * d.uniform01();"
  - id: unc-obstacle-noise-dropped
    file: sim/simulation.cpp
    find: "ls[0] = (p - own) + Vec2{g2, g3} * sn.obstacle_noise;"
    replace: "ls[0] = p - own;"
  - id: unc-obstacles-from-believed-position
    file: sim/simulation.cpp
    find: "ls[0] = (p - own) + Vec2{g2, g3} * sn.obstacle_noise;"
    replace: "ls[0] = Vec2{g2, g3} * sn.obstacle_noise;"
  # replay of dynamic runs
  - id: replay-obstacle-anchor-unposed
    file: report/replay.cpp
    find: "const Vec2 a = posedAnchor(tl.anchor, p);"
    replace: "const Vec2 a = tl.anchor;"
  # bench --keep-runs
  - id: bench-kept-runs-with-figures
    file: benchmark/run_pipeline.cpp
    find: "    out.figures = false;  // the run's page and data; figures would cost more than the run"
    replace: "    out.figures = true;"
  - id: bench-kept-seed-column-folder-name
    file: benchmark/summary_html.cpp
    find: "escape(named ? part[3].substr(part[3].find('_') + 1) : \"\")"
    replace: "escape(named ? part[3] : \"\")"
  # ---- plugins for every extension point (issue 28) ------------------------------------------------
  - id: plugin-abi-version-unchecked
    file: sim/plugin_loader.cpp
    find: "if (version != kPluginAbiVersion)"
    replace: "if (false)"
  - id: plugin-origin-not-recorded
    file: sim/plugin_loader.cpp
    find: "into.geometries.add(g), o[{PluginKind::kGeometry, id}] = path;"
    replace: "into.geometries.add(g);"
  - id: plugin-search-path-exact-name-only
    file: sim/plugin_loader.cpp
    find: "for (const std::string& file : {name, \"lib\" + name + \".so\", name + \".so\"}) {"
    replace: "for (const std::string& file : {name}) {"
  - id: geometry-registry-skips-range
    file: collision/geometry_registry.cpp
    find: "if (!core::inRange(p, v)) failRange(entry, p, v);"
    replace: "(void)v;"
  - id: geometry-registry-open-min-inclusive
    file: collision/geometry_registry.cpp
    find: "(p.min_exclusive ? \"<= \" : \"< \")"
    replace: "(p.min_exclusive ? \"< \" : \"<= \")"
  - id: plugin-metric-never-evaluated
    file: sim/simulation.cpp
    find: "if (metrics.empty()) return;"
    replace: "return;"
  - id: plugin-metric-not-in-runs-csv
    file: benchmark/runs_csv.cpp
    find: "for (const sim::MetricType& m : sim::MetricRegistry::instance().all()) cols.push_back(sim::finalColumn(m));"
    replace: ""
  - id: shape-source-range-unchecked
    file: formation/shape_source.cpp
    find: "if (!core::inRange(p, v)) throw std::invalid_argument(head + \" is out of range \" + core::rangeText(p));"
    replace: ""
  - id: shape-source-integer-unchecked
    file: formation/shape_source.cpp
    find: "if (p.kind == core::ParamKind::kInt && v != std::floor(v))"
    replace: "if (false)"

  - id: raster-outline-keeps-collinear-corners
    file: collision/builder_util.cpp
    find: "if (cross != 0) kept.push_back(b);"
    replace: "kept.push_back(b);"
  - id: raster-outline-misses-top-edges
    file: collision/builder_util.cpp
    find: "if (!occupied(c, r - 1)) edges.push_back({key(x1, y1), key(x0, y1), cell});  // top, -x"
    replace: ""

  - id: wire-drops-plugin-metrics
    file: benchmark/run_wire.cpp
    find: "w.u64(row.plugin.size());"
    replace: "w.u64(0);"

  # ---- equivalent faults: listed, not run -----------------------------------------------------------
  - id: sim-pool-spins-fewer
    file: core/thread_pool.h
    find: "static constexpr int kSpins = 4000;"
    replace: "static constexpr int kSpins = 10;"
    equivalent: "only how long an idle worker spins before it blocks: timing, never a result"
  - id: sim-pool-larger-chunks
    file: core/thread_pool.h
    find: "static constexpr std::size_t kMinChunk = 32;"
    replace: "static constexpr std::size_t kMinChunk = 64;"
    equivalent: "how the agents are split between threads; each command reads only the snapshot, so any split gives the same bits"
  - id: motion-absent-candidates-offered
    file: collision/world.cpp
    find: "return pc.active && (*d->f)(pc);"
    replace: "return (*d->f)(pc);"
    equivalent: "an absent piece's box is parked at 1e15, so the broad phase never offers it to an in-map query; the check is a second guard"
  # ---- guided: repulsion ranges (issue 12, fine rasters) -------------------------------------------
  - id: guided-rep-band-everywhere
    file: formation/guided_controller.cpp
    find: "const double rr = xi > 0.0 && xi < 1.0 ? rep_band_ : rep_range_, rr2 = rr * rr;"
    replace: "const double rr = rep_band_, rr2 = rr * rr;"
  - id: guided-rep-band-ignored
    file: formation/guided_controller.cpp
    find: "const double rr = xi > 0.0 && xi < 1.0 ? rep_band_ : rep_range_, rr2 = rr * rr;"
    replace: "const double rr = rep_range_, rr2 = rr * rr;"
  - id: guided-rep-range-unclipped
    file: formation/guided_controller.cpp
    find: 'rep_range_ = g.at("rep_range") > 0 ? std::min(g.at("rep_range"), a.r_avoid) : a.r_avoid;'
    replace: 'rep_range_ = g.at("rep_range") > 0 ? g.at("rep_range") : a.r_avoid;'
  - id: guided-obstacle-gain-is-c-rep
    file: formation/guided_controller.cpp
    find: 'c_obst_ = g.at("c_obst") > 0 ? g.at("c_obst") : g.at("c_rep");'
    replace: 'c_obst_ = g.at("c_rep");'
  # ---- round two, attack session: faults written by a second reader ---------------------------------
  - id: ompl-nan-budget-runs-a-second
    file: planners/ompl/ompl_planners.cpp
    find: "remaining = std::isnan(remaining) ? 0.0 : std::clamp(remaining, 0.0, 1e7);"
    replace: "remaining = std::isnan(remaining) ? 1.0 : std::clamp(remaining, 0.0, 1e7);"
  - id: replan-adopted-keeps-blocked-flag
    file: sim/replanner.cpp
    find: "  was_blocked_ = false;\n"
    replace: ""
  - id: replan-start-candidate-through-wall
    file: sim/replanner.cpp
    find: "if (map_.discFree(q, c) && (inside || map_.segmentFree(start, q, body_radius_))) out.push_back(q);"
    replace: "if (map_.discFree(q, c)) out.push_back(q);"
  - id: astar-within-no-rounding-slack
    file: planners/grid_astar.cpp
    find: "const double limit = bound + 1e-9 * (1.0 + std::abs(bound));"
    replace: "const double limit = bound;"
  - id: dstar-read-off-under-repair-limit
    file: planners/dstar_lite.cpp
    find: "  rest.max_expansions = 0;\n"
    replace: ""
  - id: bench-safe-name-keeps-dots
    file: benchmark/ompl_log.cpp
    find: "  if (s.find_first_not_of('.') == std::string::npos) s.assign(s.size(), '_');\n"
    replace: ""
  - id: bench-planner-file-names-unchecked
    file: benchmark/sweep_config.cpp
    find: "    const auto [at, fresh] = planner_files.emplace(safeFileName(p.id), p.id);"
    replace: "    const auto [at, fresh] = planner_files.emplace(p.id, p.id);"

  # ---- hostile input, round two (issue 32) ----------------------------------------------------------
  - id: core-yaml-budget-off-by-one
    file: core/yaml_budget.cpp
    find: "if (++count > max_nodes)"
    replace: "if (++count > max_nodes + 1)"
  - id: core-input-size-limit-exclusive
    file: core/input_file.cpp
    find: "if (size > max_bytes)"
    replace: "if (size > max_bytes + 1)"
  - id: core-input-directory-not-named
    file: core/input_file.cpp
    find: "if (fs::is_directory(st)) throw"
    replace: "if (false) throw"
  - id: sim-reach-margin-no-minimum
    file: sim/world_limits.cpp
    find: "return std::max({map.width(), map.height(), kMinReachMargin});"
    replace: "return std::max(map.width(), map.height());"
  - id: sim-reach-circle-radius-ignored
    file: sim/world_limits.cpp
    find: "if (far(c.center + Vec2{c.radius, c.radius}) || far(c.center - Vec2{c.radius, c.radius}))"
    replace: "if (false)"
  - id: sim-reach-trajectory-speed-unchecked
    file: sim/world_limits.cpp
    find: "        if (!(v <= kMaxSpeed))"
    replace: "        if (false)"
  - id: sim-placement-file-far-rows-accepted
    file: sim/simulation.cpp
    find: "pts = readPlacementFile(pl.path, n, body, &s.bounds, &lines);"
    replace: "pts = readPlacementFile(pl.path, n, body, nullptr, &lines);"
  - id: bench-seed-limit-off-by-one
    file: benchmark/sweep_config.cpp
    find: "if (hi > kMaxSeed)"
    replace: "if (hi > kMaxSeed + 1)"
  - id: apps-resume-meta-written-before-validation
    file: apps/cmd_bench.cpp
    find: "if (!worker && a.resume) {"
    replace: "if (false) {"
  - id: bench-slurm-output-unquoted
    file: benchmark/slurm_script.cpp
    find: 'auto log = [&](const std::string& name) { return sbatchQuote(logs + "/" + name); };'
    replace: 'auto log = [&](const std::string& name) { return logs + "/" + name; };'
  - id: bench-slurm-newline-allowed
    file: benchmark/slurm_script.cpp
    find: "if (c < 0x20 || c == 0x7f) {"
    replace: "if (c < 0x0a || c == 0x7f) {"
  - id: bench-slurm-percent-kept
    file: benchmark/slurm_script.cpp
    find: "    if (c == '%') out += '%';"
    replace: ""

  # ---- issues 31/32: output folders, messages, decisions -------------------------------------------
  - id: report-force-removes-nothing
    file: report/output_folder.cpp
    find: "  if (!resume_) {\n    for (const std::string& rel : listed_) {"
    replace: "  if (false) {\n    for (const std::string& rel : listed_) {"
  - id: report-unlisted-known-file-overwritten
    file: report/output_folder.cpp
    find: "if (knownName(kind, f) && listed.count(f) == 0)"
    replace: "if (knownName(kind, f) && listed.count(f) == 0 && false)"
  - id: report-replay-out-run-page-replaced
    file: report/output_folder.cpp
    find: "  if (run_page)\n    throw InputError(who, 0, \"is a file of the swarmform \""
    replace: "  if (false)\n    throw InputError(who, 0, \"is a file of the swarmform \""
  - id: report-replay-data-negative-count
    file: report/replay.cpp
    find: "    if (!it->is_number_unsigned()) bad(key, \"a whole number >= 0\");"
    replace: "    if (!it->is_number()) bad(key, \"a whole number >= 0\");"
  - id: core-duplicate-keys-accepted
    file: core/yaml_read.cpp
    find: "        if (seen == key)\n"
    replace: "        if (seen == key && false)\n"
  - id: sim-set-blamed-on-file-line
    file: sim/scenario.cpp
    find: "    if (const AppliedOverride* o = overrideOf(node, path)) throw InputError(o->label(), 0, problem, expected);"
    replace: ""
  - id: sim-placement-file-inside-obstacle-accepted
    file: sim/simulation.cpp
    find: "      if (np.distance < body) {"
    replace: "      if (np.distance < 0.0) {"
  - id: sim-no-healthy-agent-succeeds
    file: sim/simulation.cpp
    find: "  if (result.uncertain && sim.healthyCount() == 0) sum.success = false;"
    replace: ""
  - id: apps-score-time-past-the-run
    file: apps/cmd_score.cpp
    find: "      if (pick < first - slack || pick > last + slack)"
    replace: "      if (pick < first - slack)"
  - id: benchmark-seed-zero-refused
    file: benchmark/sweep_config.cpp
    find: "    for (std::uint64_t s = lo; s <= hi; ++s) {"
    replace: "    if (lo == 0) throw InputError(file, line, \"seed 0 is not allowed\", expected);\n    for (std::uint64_t s = lo; s <= hi; ++s) {"

  # ---- 3D worlds (issue 24, world side): solids, extrusion, dimensions, OMPL in R^3 ---------------
  - id: solid-segment-checks-ends-only
    file: collision/solid_world.cpp
    find: "  if (len == 0.0) return sphereFree(a, r);"
    replace: "  return sphereFree(a, r) && sphereFree(b, r);"
  - id: solid-rotation-ignores-yaw
    file: collision/solid_world.cpp
    find: "tf.linear() = (Eigen::AngleAxisd(pose.rpy[2], Eigen::Vector3d::UnitZ()) *"
    replace: "tf.linear() = (Eigen::AngleAxisd(0.0, Eigen::Vector3d::UnitZ()) *"
  - id: solid-extrusion-full-height
    file: collision/solid_world.cpp
    find: "impl_->addObject(std::make_shared<fcl::Cylinderd>(r, o.z_max - o.z_min), tf);"
    replace: "impl_->addObject(std::make_shared<fcl::Cylinderd>(r, 1e3), tf);"
  - id: solid-hull-faces-inward
    file: collision/convex_hull3.cpp
    find: "faces.push_back(above ? std::array<std::uint32_t, 3>{i, k, j} : std::array<std::uint32_t, 3>{i, j, k});"
    replace: "faces.push_back(above ? std::array<std::uint32_t, 3>{i, j, k} : std::array<std::uint32_t, 3>{i, k, j});"
  - id: geometry-solid-in-2d-accepted
    file: collision/geometry_registry.cpp
    find: "  if (solid && !three_d)"
    replace: "  if (false)"
  - id: geometry-heights-default-zero
    file: collision/geometry_registry.cpp
    find: "  double z0 = source.min_z, z1 = source.max_z;"
    replace: "  double z0 = 0.0, z1 = 0.0;"
  - id: registry-2d-planner-on-3d-space
    file: planners/registry.cpp
    find: "    if (!t->capabilities.plans_3d) {"
    replace: "    if (false) {"
  - id: scenario-3-number-start-in-2d
    file: sim/scenario.cpp
    find: "    if (n.IsSequence() && n.size() == 3)"
    replace: "    if (false)"
  - id: scenario-3d-start-not-checked
    file: sim/scenario.cpp
    find: "    if (!solids->sphereFree(p, s.agents.body_radius))"
    replace: "    if (false)"
  - id: ompl-3d-start-height-dropped
    file: planners/ompl/ompl_planners.cpp
    find: "    start[2] = request.start.z;"
    replace: "    start[2] = 0.0;"
  - id: ompl-3d-bounds-z-open
    file: planners/ompl/state_space_bridge.cpp
    find: "  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || !bounds3.contains(p)) return false;"
    replace: "  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || !bounds.contains(p.xy())) return false;"
