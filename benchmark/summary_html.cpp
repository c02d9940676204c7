#include "benchmark/summary_html.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace swarmform::benchmark {

namespace {

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

// `code` and **bold** inside escaped text (an unmatched marker stays as it is).
std::string inlineMarkup(const std::string& text) {
  std::string s = escape(text), out;
  bool code = false, bold = false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '`' && (code || s.find('`', i + 1) != std::string::npos)) {
      out += code ? "</code>" : "<code>";
      code = !code;
    } else if (!code && s.compare(i, 2, "**") == 0 && (bold || s.find("**", i + 2) != std::string::npos)) {
      out += bold ? "</b>" : "<b>";
      bold = !bold;
      ++i;
    } else {
      out += s[i];
    }
  }
  return out;
}

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::string t = line.substr(1);  // after the leading '|'
  if (!t.empty() && t.back() == '|') t.pop_back();
  std::size_t begin = 0;
  while (true) {
    const std::size_t bar = t.find('|', begin);
    std::string c = t.substr(begin, bar == std::string::npos ? std::string::npos : bar - begin);
    const std::size_t a = c.find_first_not_of(' '), b = c.find_last_not_of(' ');
    out.push_back(a == std::string::npos ? "" : c.substr(a, b - a + 1));
    if (bar == std::string::npos) break;
    begin = bar + 1;
  }
  return out;
}

bool separatorRow(const std::string& line) {
  return line.find_first_not_of("|-: ") == std::string::npos && line.find('-') != std::string::npos;
}

}  // namespace

std::string markdownToHtml(const std::string& markdown) {
  std::istringstream in(markdown);
  std::string line, html, paragraph;
  bool in_table = false, header = false;
  auto flush = [&] {
    if (!paragraph.empty()) html += "<p>" + inlineMarkup(paragraph) + "</p>\n";
    paragraph.clear();
    if (in_table) html += "</table>\n";
    in_table = false;
  };
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!line.empty() && line[0] == '|') {
      if (!in_table) {
        flush();
        html += "<table>\n";
        in_table = true;
        header = true;
      }
      if (separatorRow(line)) continue;
      html += "<tr>";
      for (const std::string& c : cells(line))
        html += (header ? "<th>" : "<td>") + inlineMarkup(c) + (header ? "</th>" : "</td>");
      html += "</tr>\n";
      header = false;
      continue;
    }
    if (in_table) flush();
    if (line.rfind("## ", 0) == 0) {
      flush();
      html += "<h2>" + inlineMarkup(line.substr(3)) + "</h2>\n";
    } else if (line.rfind("# ", 0) == 0) {
      flush();
      html += "<h1>" + inlineMarkup(line.substr(2)) + "</h1>\n";
    } else if (line.find_first_not_of(' ') == std::string::npos) {
      flush();
    } else {
      paragraph += (paragraph.empty() ? "" : " ") + line;
    }
  }
  flush();
  return html;
}

std::string summaryHtml(const std::string& markdown, const std::vector<std::string>& plots,
                        const std::vector<std::string>& replays) {
  std::string page =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>swarmform bench summary</title>\n"
      "<style>body{font:14px/1.4 sans-serif;margin:16px;color:#222}table{border-collapse:collapse;margin:8px 0}"
      "th,td{border:1px solid #bbb;padding:3px 8px;text-align:left}th{background:#eee}img{max-width:100%;"
      "border:1px solid #ddd;margin:6px 0}</style>\n</head>\n<body>\n";
  page += markdownToHtml(markdown);
  if (!plots.empty()) {
    page += "<h2>Plots</h2>\n";
    for (const std::string& p : plots) page += "<p><img src=\"" + escape(p) + "\" alt=\"" + escape(p) + "\"></p>\n";
  }
  if (!replays.empty()) {
    // bench --keep-runs: each run's replay, "runs/<scenario>/<planner>/seed_<k>/replay.html".
    page += "<h2>Runs</h2>\n<table>\n<tr><th>scenario</th><th>planner</th><th>seed</th><th>replay</th></tr>\n";
    for (const std::string& r : replays) {
      std::vector<std::string> part;
      for (std::size_t a = 0, b; a <= r.size(); a = b + 1) {
        b = r.find('/', a);
        if (b == std::string::npos) b = r.size();
        part.push_back(r.substr(a, b - a));
      }
      const bool named = part.size() == 5;
      page += "<tr><td>" + escape(named ? part[1] : r) + "</td><td>" + escape(named ? part[2] : "") + "</td><td>" +
              escape(named ? part[3].substr(part[3].find('_') + 1) : "") + "</td><td><a href=\"" + escape(r) +
              "\">replay.html</a></td></tr>\n";
    }
    page += "</table>\n";
  }
  return page + "</body>\n</html>\n";
}

void writeSummaryHtml(const std::string& dir) {
  namespace fs = std::filesystem;
  const fs::path root(dir);
  std::ifstream in(root / "summary.md", std::ios::binary);
  if (!in) throw std::runtime_error("cannot read '" + (root / "summary.md").string() + "'");
  std::ostringstream md;
  md << in.rdbuf();
  std::vector<std::string> plots;
  std::error_code ec;
  if (fs::is_directory(root / "plots", ec))
    for (const auto& entry : fs::directory_iterator(root / "plots", ec))
      // PNG, or SVG where a figure has no PNG (--format svg).
      if (entry.path().extension() == ".png" ||
          (entry.path().extension() == ".svg" && !fs::exists(fs::path(entry.path()).replace_extension(".png"), ec)))
        plots.push_back("plots/" + entry.path().filename().string());
  // The overviews (every scenario in one figure) first, then the sweep axes, then per scenario.
  auto rank = [](const std::string& p) {
    return p.find("_by_scenario.") != std::string::npos ? 0 : p.rfind("plots/axis_", 0) == 0 ? 1 : 2;
  };
  std::sort(plots.begin(), plots.end(), [&](const std::string& a, const std::string& b) {
    return rank(a) != rank(b) ? rank(a) < rank(b) : a < b;
  });
  // With a sweep, its tables (axis.md) follow the summary: the page is the sweep's index.
  std::ifstream axis(root / "axis.md", std::ios::binary);
  if (axis) md << "\n" << axis.rdbuf();
  // Kept runs (bench --keep-runs): runs/<scenario>/<planner>/seed_<k>/replay.html.
  std::vector<std::string> replays;
  if (fs::is_directory(root / "runs", ec))
    for (const auto& entry : fs::recursive_directory_iterator(root / "runs", ec))
      if (entry.path().filename() == "replay.html")
        replays.push_back(entry.path().lexically_relative(root).generic_string());
  // Seeds in numeric order within a scenario and planner (seed_2 before seed_10).
  auto key = [](const std::string& r) {
    const std::size_t at = r.rfind("/seed_");
    const std::string head = at == std::string::npos ? r : r.substr(0, at);
    const std::size_t end = r.find('/', at + 1);
    const std::string num = at == std::string::npos ? "" : r.substr(at + 6, end - at - 6);
    return std::make_pair(head, std::string(20 - std::min<std::size_t>(20, num.size()), '0') + num);
  };
  std::sort(replays.begin(), replays.end(), [&](const std::string& a, const std::string& b) { return key(a) < key(b); });
  const fs::path path = root / "summary.html";
  std::ofstream out(path, std::ios::binary);
  out << summaryHtml(md.str(), plots, replays);
  out.close();
  if (!out) throw std::runtime_error("cannot write '" + path.string() + "'");
}

}  // namespace swarmform::benchmark
