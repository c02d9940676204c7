#include "core/csv.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <system_error>

namespace swarmform::core {

std::string csvField(std::string_view s) {
  if (s.find_first_of(",\"\n\r") == std::string_view::npos) return std::string(s);
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

bool splitCsvLine(std::string_view line, std::vector<std::string>& out) {
  out.clear();
  std::string cur;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < line.size() && line[i + 1] == '"') {
          cur += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        cur += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(std::move(cur));
      cur.clear();
    } else if (c != '\r') {
      cur += c;
    }
  }
  out.push_back(std::move(cur));
  return !quoted;
}

std::string joined(const std::vector<std::string>& items, std::string_view separator) {
  std::string s;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) s += separator;
    s += items[i];
  }
  return s;
}

std::string formatNumber(double v) {
  if (std::isnan(v)) return "";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  std::string s = buf;
  if (s == "-0") s = "0";
  return s;
}

void appendFixed(std::string& out, double v, int decimals) {
  if (!std::isfinite(v)) {
    out += std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
    return;
  }
  // std::to_chars is specified to give exactly printf's characters in the C locale.
  char small[64];
  std::string large;  // |v| >= 1e40 or so (never in practice: the map is bounded)
  char* first = small;
  auto res = std::to_chars(small, small + sizeof small, v, std::chars_format::fixed, decimals);
  if (res.ec != std::errc()) {
    large.resize(400 + static_cast<std::size_t>(std::max(decimals, 0)));
    first = large.data();
    res = std::to_chars(first, first + large.size(), v, std::chars_format::fixed, decimals);
  }
  const auto len = static_cast<std::size_t>(res.ptr - first);
  if (len > 0 && first[0] == '-') {  // "-0.000000" -> "0.000000"
    bool zero = true;
    for (std::size_t i = 1; i < len; ++i) zero = zero && (first[i] == '0' || first[i] == '.');
    if (zero) {
      out.append(first + 1, len - 1);
      return;
    }
  }
  out.append(first, len);
}

}  // namespace swarmform::core
