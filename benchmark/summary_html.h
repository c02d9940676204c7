#pragma once
// summary.html (docs/benchmarks.md): the bench's summary.md as an HTML page with its plots, so a
// sweep's results open in a browser. Plain HTML, no script, no network; images are the plots/ files
// next to it (relative links).
#include <string>
#include <vector>

namespace swarmform::benchmark {

// The subset of Markdown summary.md uses: "# " / "## " headings, pipe tables (the |---| row dropped),
// `code`, **bold**, and paragraphs (blank-line separated). Text is HTML-escaped.
std::string markdownToHtml(const std::string& markdown);

// The page: the converted summary, then each plot (paths relative to the page, in the given order),
// then a table linking each kept run's replay page ("runs/<scenario>/<planner>/seed_<k>/replay.html").
std::string summaryHtml(const std::string& markdown, const std::vector<std::string>& plots,
                        const std::vector<std::string>& replays = {});

// Writes dir/summary.html from dir/summary.md, the PNGs in dir/plots (sorted by name) and the replay
// pages under dir/runs (bench --keep-runs; by scenario, planner, then seed).
void writeSummaryHtml(const std::string& dir);

}  // namespace swarmform::benchmark
