#pragma once
// A run as a video (docs/replay.md): the replay page's frames (report/replay.h: the same kept frames,
// map, obstacles, path, shape cells, fading trails, agents to scale coloured entered / informed) drawn
// with Cairo and encoded by the system's ffmpeg, one video frame per kept recorded state, played in
// real time (frames per second = 1 / the time between kept states, at most 60).
#include <string>

#include "sim/scenario.h"
#include "sim/simulation.h"

namespace swarmform::report {

// Writes `file` (.mp4: H.264; .gif: palette GIF). Throws std::runtime_error with one line when the
// extension is neither, ffmpeg is not on PATH, or ffmpeg fails.
void writeVideo(const std::string& file, const sim::Scenario& scenario, const sim::RunResult& result,
                int width = 800);

// Checks before the run that `file` can be written: a name ending in .mp4 or .gif, ffmpeg on PATH,
// and no existing file unless it is one a swarmform run folder lists as its own (replaced only with
// `force`). Throws core::InputError naming --video.
void checkVideoTarget(const std::string& file, bool force);

// The absolute path of `program` found on PATH, "" when there is none.
std::string findOnPath(const std::string& program);

}  // namespace swarmform::report
