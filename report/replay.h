#pragma once
// replay.html: one self-contained page (no network, no external script) that plays a run in the
// browser: the map, obstacles, the planned path, the shape's cells at the formation pose, the agents to
// scale (informed / entered), fading trails and the metrics with a cursor (docs/replay.md). The viewer's
// HTML, CSS and JavaScript live in report/replay/ and are compiled into the library, so writing a page
// reads nothing from the source tree.
//
// The run's data goes into the page as one JSON object (format "swarmform-replay-1"): positions
// quantised to int16 on a grid of the map's extent / 65,000 (under 1 mm for a 50 m map), packed
// little-endian and base64-encoded, frame by frame. Runs with more than max_samples agent-frames are
// decimated in time (every d-th recorded frame, always keeping the last one); the page says so.
// Dynamic runs (moving, timed or unknown obstacles, or replanning; docs/replay.md) add the adopted plans
// and, per moving obstacle, its pose at each kept frame; a static run's page has neither.
// Same run, same bytes.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/scenario.h"
#include "sim/simulation.h"

namespace swarmform::report {

struct ReplayOptions {
  std::size_t max_samples = 4'000'000;  // agent-frames kept (n * frames); more: decimated in time
};

// Quantisation of one coordinate: q = round((v - centre) / step), clamped to [-32767, 32767].
struct ReplayQuant {
  double cx = 0.0, cy = 0.0, step = 1.0;
};
ReplayQuant replayQuant(const core::Bounds& bounds);
// A moving obstacle's rotation in the page (dynamic runs): int16 steps of pi / 32767 rad.
inline constexpr double kReplayThetaStep = 3.14159265358979323846 / 32767.0;
std::int16_t quantise(double v, double centre, double step);

// The recorded frames kept for a run with `frames` recorded states of `n` agents: every d-th, with
// d = ceil(n * frames / max_samples), and always the last one.
std::vector<std::size_t> replayFrames(std::size_t frames, std::size_t n, std::size_t max_samples);

// Standard base64 (RFC 4648, with padding).
std::string base64(const std::uint8_t* data, std::size_t size);

// The run's JSON object embedded in the page.
std::string replayData(const sim::Scenario& scenario, const sim::RunResult& result, const ReplayOptions& options = {});

// A page playing these runs (each a replayData() object) in sync.
std::string replayPage(const std::vector<std::string>& runs_json, const std::string& title);

// Writes dir/replay.html. Throws std::runtime_error naming the file on an I/O failure.
void writeReplay(const std::string& dir, const sim::Scenario& scenario, const sim::RunResult& result,
                 const ReplayOptions& options = {});

// The run data embedded in a replay page written by writeReplay (for `swarmform replay DIR...`).
// Throws core::InputError "<file>: ..." when the text is not such a page.
std::string extractReplayData(const std::string& page_text, const std::string& file);

// The viewer's sources, compiled in (report/replay/viewer.{html,css,js}).
const std::string& replayViewerHtml();
const std::string& replayViewerCss();
const std::string& replayViewerJs();

}  // namespace swarmform::report
