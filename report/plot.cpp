#include "report/plot.h"

#include "report/png_encode.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <mutex>
#include <stdexcept>


namespace swarmform::report {

using core::Vec2;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr const char* kFont = "sans-serif";

void setColor(cairo_t* cr, Color c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }

// HSL -> RGB (h in [0, 1)).
Color hsl(double h, double s, double l) {
  auto f = [&](double n) {
    const double k = std::fmod(n + h * 12.0, 12.0);
    const double a = s * std::min(l, 1.0 - l);
    return l - a * std::max(-1.0, std::min({k - 3.0, 9.0 - k, 1.0}));
  };
  return {f(0.0), f(8.0), f(4.0), 1.0};
}

bool finite(Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }

// Many small shapes (100k agent dots, 100k raster cells) are far cheaper to rasterise ourselves than
// as one huge Cairo path: 4x4 samples per pixel, kept as a 16-bit mask so a union of touching or
// overlapping shapes is exact (no seams, no double cover), then one A8 mask painted with Cairo.
constexpr std::size_t kSoftwareRasterMin = 2000;

class CoverageMask {
 public:
  explicit CoverageMask(const PixelRect& area) {
    x0_ = static_cast<int>(std::floor(area.x));
    y0_ = static_cast<int>(std::floor(area.y));
    w_ = std::max(1, static_cast<int>(std::ceil(area.x + area.w)) - x0_);
    h_ = std::max(1, static_cast<int>(std::ceil(area.y + area.h)) - y0_);
    bits_.assign(static_cast<std::size_t>(w_) * static_cast<std::size_t>(h_), 0);
  }

  // `inside(sx, sy)` tests a sample point (canvas pixels) over the pixel box [bx0, bx1] x [by0, by1].
  template <class Inside>
  void cover(double bx0, double by0, double bx1, double by1, Inside inside) {
    const int px0 = std::max(x0_, static_cast<int>(std::floor(bx0)));
    const int py0 = std::max(y0_, static_cast<int>(std::floor(by0)));
    const int px1 = std::min(x0_ + w_ - 1, static_cast<int>(std::floor(bx1)));
    const int py1 = std::min(y0_ + h_ - 1, static_cast<int>(std::floor(by1)));
    for (int py = py0; py <= py1; ++py) {
      std::uint16_t* row = bits_.data() + static_cast<std::ptrdiff_t>(py - y0_) * w_;
      for (int px = px0; px <= px1; ++px) {
        std::uint16_t& b = row[px - x0_];
        if (b == 0xFFFF) continue;
        for (int j = 0; j < 4; ++j)
          for (int i = 0; i < 4; ++i)
            if (inside(px + (i + 0.5) / 4.0, py + (j + 0.5) / 4.0)) b |= static_cast<std::uint16_t>(1u << (4 * j + i));
      }
    }
  }
  void paint(cairo_t* cr, Color c) {
    cairo_surface_t* m = cairo_image_surface_create(CAIRO_FORMAT_A8, w_, h_);
    cairo_surface_flush(m);
    unsigned char* data = cairo_image_surface_get_data(m);
    if (data != nullptr) {
      const int stride = cairo_image_surface_get_stride(m);
      for (int y = 0; y < h_; ++y) {
        for (int x = 0; x < w_; ++x) {
          const int n = std::popcount(bits_[static_cast<std::size_t>(y) * w_ + x]);
          data[static_cast<std::ptrdiff_t>(y) * stride + x] = static_cast<unsigned char>(n * 255 / 16);
        }
      }
      cairo_surface_mark_dirty(m);
      setColor(cr, c);
      cairo_mask_surface(cr, m, x0_, y0_);
    }
    cairo_surface_destroy(m);
  }

 private:
  std::vector<std::uint16_t> bits_;
  int x0_ = 0, y0_ = 0, w_ = 0, h_ = 0;
};

}  // namespace

// ---- Colours ---------------------------------------------------------------------------------------------

Color paletteColor(std::size_t i) {
  // Okabe & Ito (2008), ordered so the first colours contrast most on white; yellow comes last of
  // the eight, and the second round is the same hues at 65% brightness.
  static constexpr std::array<Color, 8> kPalette{{{0.000, 0.447, 0.698, 1},    // blue
                                                  {0.902, 0.624, 0.000, 1},    // orange
                                                  {0.000, 0.620, 0.451, 1},    // bluish green
                                                  {0.835, 0.369, 0.000, 1},    // vermillion
                                                  {0.800, 0.475, 0.655, 1},    // reddish purple
                                                  {0.337, 0.706, 0.914, 1},    // sky blue
                                                  {0.000, 0.000, 0.000, 1},    // black
                                                  {0.941, 0.894, 0.259, 1}}};  // yellow
  const Color c = kPalette[i % kPalette.size()];
  const double k = (i / kPalette.size()) % 2 == 1 ? 0.65 : 1.0;
  return {c.r * k, c.g * k, c.b * k, 1.0};
}

std::string colorHex(Color c) {
  char buf[8];
  auto byte = [](double v) { return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); };
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
  return buf;
}

std::string paletteHex(std::size_t i) { return colorHex(paletteColor(i)); }

Color distinctColor(std::size_t i, std::size_t n) {
  if (n == 0) n = 1;
  // Golden-ratio hue steps keep neighbouring indices apart; three lightness levels add separation
  // once the hue circle gets crowded.
  const double h = std::fmod(0.61803398874989485 * static_cast<double>(i) + 0.05, 1.0);
  const double l = (n > 12) ? std::array<double, 3>{0.45, 0.33, 0.58}[i % 3] : 0.45;
  return hsl(h, 0.80, l);
}

// ---- Ticks -----------------------------------------------------------------------------------------------

double niceNumber(double x, bool round) {
  if (!(x > 0.0) || !std::isfinite(x)) return 1.0;
  const double e = std::floor(std::log10(x));
  const double p = std::pow(10.0, e);
  const double f = x / p;
  double nf;
  if (round) {
    nf = f < 1.5 ? 1.0 : f < 3.0 ? 2.0 : f < 7.0 ? 5.0 : 10.0;
  } else {
    // A relative slack so that exact nice values (50 = 5 * 10) are kept, not bumped to the next.
    const double g = f * (1.0 - 1e-12);
    nf = g <= 1.0 ? 1.0 : g <= 2.0 ? 2.0 : g <= 5.0 ? 5.0 : 10.0;
  }
  return nf * p;
}

Ticks niceTicks(double lo, double hi, int target) {
  Ticks t;
  if (!std::isfinite(lo) || !std::isfinite(hi)) return t;
  if (lo > hi) std::swap(lo, hi);
  if (target < 2) target = 2;
  if (hi - lo <= std::abs(hi) * 1e-12 || hi == lo) {
    t.step = lo == 0.0 ? 1.0 : niceNumber(std::abs(lo), true);
    t.values.push_back(lo);
    return t;
  }
  // The step straight from the data range (Heckbert first rounds the range up to a nice number, which
  // can halve the tick count, e.g. 0..1.08 would get a step of 0.5 instead of 0.2).
  t.step = niceNumber((hi - lo) / (target - 1), true);
  const double slack = (hi - lo) * 1e-9;
  const double k0 = std::ceil((lo - slack) / t.step);
  const double k1 = std::floor((hi + slack) / t.step);
  for (double k = k0; k <= k1 && t.values.size() < 1000; k += 1.0) {
    double v = k * t.step;
    if (std::abs(v) < t.step * 1e-9) v = 0.0;  // no "-0"
    t.values.push_back(v);
  }
  return t;
}

Ticks decadeTicks(double lo, double hi) {
  Ticks t;
  t.step = 1.0;
  if (!std::isfinite(lo) || !std::isfinite(hi)) return t;
  if (lo > hi) std::swap(lo, hi);
  const double k0 = std::ceil(lo - 1e-9), k1 = std::floor(hi + 1e-9);
  for (double k = k0; k <= k1 && t.values.size() < 400; k += 1.0) t.values.push_back(k);
  if (t.values.empty()) t.values.push_back(std::round((lo + hi) / 2.0));
  return t;
}

std::string decadeLabel(int k) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", std::pow(10.0, k));
  if (k < -3 || k > 3) std::snprintf(buf, sizeof buf, "1e%+03d", k);
  return buf;
}

void niceRange(double& lo, double& hi, int target) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return;
  if (lo > hi) std::swap(lo, hi);
  if (hi == lo) {
    const double d = lo == 0.0 ? 1.0 : std::abs(lo) * 0.1;
    lo -= d;
    hi += d;
  }
  if (target < 2) target = 2;
  const double step = niceNumber((hi - lo) / (target - 1), true);
  const double slack = (hi - lo) * 1e-9;
  lo = std::floor((lo + slack) / step) * step;
  hi = std::ceil((hi - slack) / step) * step;
  if (std::abs(lo) < step * 1e-9) lo = 0.0;
  if (std::abs(hi) < step * 1e-9) hi = 0.0;
}

std::string formatTick(double value, double step) {
  if (!std::isfinite(value)) return "nan";
  if (step > 0.0 && std::abs(value) < step * 1e-9) value = 0.0;
  char buf[64];
  const double mag = std::max(std::abs(value), std::abs(step));
  if (mag >= 1e6 || (step > 0.0 && step < 1e-4)) {
    std::snprintf(buf, sizeof buf, "%g", value);
  } else {
    int decimals = 0;
    if (step > 0.0) decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
    // A step like 0.25 needs one more digit than its magnitude says.
    if (step > 0.0 && decimals < 8) {
      const double scaled = step * std::pow(10.0, decimals);
      if (std::abs(scaled - std::round(scaled)) > 1e-6) ++decimals;
    }
    std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  }
  std::string s(buf);
  if (s == "-0") s = "0";
  return s;
}

// ---- Box-plot statistics -----------------------------------------------------------------------------------

double quantile(std::vector<double> v, double p) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  p = std::clamp(p, 0.0, 1.0);
  const double h = static_cast<double>(v.size() - 1) * p;
  const auto i = static_cast<std::size_t>(std::floor(h));
  if (i + 1 >= v.size()) return v.back();
  return v[i] + (h - static_cast<double>(i)) * (v[i + 1] - v[i]);
}

BoxStats boxStats(std::vector<double> values) {
  BoxStats s;
  std::vector<double> v;
  v.reserve(values.size());
  for (double x : values) {
    if (std::isfinite(x)) {
      v.push_back(x);
    } else {
      ++s.nan_count;
    }
  }
  s.n = v.size();
  if (v.empty()) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    s.min = s.q1 = s.median = s.q3 = s.max = s.whisker_lo = s.whisker_hi = nan;
    return s;
  }
  std::sort(v.begin(), v.end());
  s.min = v.front();
  s.max = v.back();
  s.q1 = quantile(v, 0.25);
  s.median = quantile(v, 0.5);
  s.q3 = quantile(v, 0.75);
  const double iqr = s.q3 - s.q1;
  const double lo_fence = s.q1 - 1.5 * iqr, hi_fence = s.q3 + 1.5 * iqr;
  s.whisker_lo = s.q1;
  s.whisker_hi = s.q3;
  bool have_lo = false;
  for (double x : v) {
    if (x < lo_fence || x > hi_fence) {
      s.outliers.push_back(x);
      continue;
    }
    if (!have_lo) {
      s.whisker_lo = std::min(x, s.q1);
      have_lo = true;
    }
    s.whisker_hi = std::max(x, s.q3);
  }
  return s;
}

// ---- Axes ------------------------------------------------------------------------------------------------

Axes::Axes(PixelRect area, double x0, double x1, double y0, double y1, bool equal_aspect)
    : area_(area), x0_(x0), x1_(x1), y0_(y0), y1_(y1) {
  if (!(x1_ > x0_)) x1_ = x0_ + 1.0;
  if (!(y1_ > y0_)) y1_ = y0_ + 1.0;
  sx_ = area_.w / (x1_ - x0_);
  sy_ = area_.h / (y1_ - y0_);
  if (equal_aspect) {
    const double s = std::min(sx_, sy_);
    const double w = s * (x1_ - x0_), h = s * (y1_ - y0_);
    area_.x += (area_.w - w) / 2.0;
    area_.y += (area_.h - h) / 2.0;
    area_.w = w;
    area_.h = h;
    sx_ = sy_ = s;
  }
}

double Axes::toPixelX(double x) const { return area_.x + (x - x0_) * sx_; }
double Axes::toPixelY(double y) const { return area_.y + area_.h - (y - y0_) * sy_; }
Vec2 Axes::toPixel(Vec2 p) const { return {toPixelX(p.x), toPixelY(p.y)}; }

// ---- Canvas ----------------------------------------------------------------------------------------------

struct PlotCanvas::Impl {
  cairo_surface_t* surface = nullptr;
  cairo_t* cr = nullptr;
  int w = 0, h = 0;
  // Every text drawn, in order: the SVG's <desc> (its glyphs are outlines, so this is the figure's
  // text for screen readers, search and tests).
  std::vector<std::string> texts;

  void clipTo(const Axes& ax) {
    const PixelRect& a = ax.area();
    cairo_rectangle(cr, a.x, a.y, a.w, a.h);
    cairo_clip(cr);
  }
  void setFont(double size, bool bold) {
    cairo_select_font_face(cr, kFont, CAIRO_FONT_SLANT_NORMAL,
                           bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, size);
  }
  void lineStyle(const LineStyle& s) {
    setColor(cr, s.color);
    cairo_set_line_width(cr, s.width_px);
    if (s.dashed) {
      const double d[2] = {std::max(4.0, 4.0 * s.width_px), std::max(3.0, 2.5 * s.width_px)};
      cairo_set_dash(cr, d, 2, 0.0);
    } else {
      cairo_set_dash(cr, nullptr, 0, 0.0);
    }
  }
  // Appends a polyline as one sub-path, skipping vertices that move less than 0.4 px (keeps huge
  // trajectories cheap without visible change); breaks at non-finite points.
  void appendPolyline(const Axes& ax, const std::vector<Vec2>& pts) {
    bool open = false;
    Vec2 last;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      if (!finite(pts[i])) {
        open = false;
        continue;
      }
      const Vec2 q = ax.toPixel(pts[i]);
      if (!open) {
        cairo_move_to(cr, q.x, q.y);
        last = q;
        open = true;
        continue;
      }
      const bool is_last = (i + 1 == pts.size()) || !finite(pts[i + 1]);
      if (!is_last && (q - last).squaredNorm() < 0.16) continue;
      cairo_line_to(cr, q.x, q.y);
      last = q;
    }
  }
  void appendPolygon(const Axes& ax, const std::vector<Vec2>& pts) {
    if (pts.size() < 2) return;
    // Normalise orientation so a union of touching pieces fills under the non-zero rule.
    double area2 = 0.0;
    for (std::size_t i = 0; i < pts.size(); ++i) area2 += pts[i].cross(pts[(i + 1) % pts.size()]);
    bool first = true;
    for (std::size_t k = 0; k < pts.size(); ++k) {
      const Vec2& p = area2 >= 0.0 ? pts[k] : pts[pts.size() - 1 - k];
      if (!finite(p)) continue;
      const Vec2 q = ax.toPixel(p);
      if (first) {
        cairo_move_to(cr, q.x, q.y);
        first = false;
      } else {
        cairo_line_to(cr, q.x, q.y);
      }
    }
    cairo_close_path(cr);
  }
  void markerPath(double x, double y, Marker m, double s) {
    const double r = s / 2.0;
    switch (m) {
      case Marker::kCircle:
        cairo_new_sub_path(cr);
        cairo_arc(cr, x, y, r, 0.0, 2.0 * kPi);
        break;
      case Marker::kSquare:
        cairo_rectangle(cr, x - r, y - r, s, s);
        break;
      case Marker::kTriangle:
        cairo_move_to(cr, x, y - r * 1.15);
        cairo_line_to(cr, x + r, y + r * 0.85);
        cairo_line_to(cr, x - r, y + r * 0.85);
        cairo_close_path(cr);
        break;
      case Marker::kDiamond:
        cairo_move_to(cr, x, y - r * 1.2);
        cairo_line_to(cr, x + r, y);
        cairo_line_to(cr, x, y + r * 1.2);
        cairo_line_to(cr, x - r, y);
        cairo_close_path(cr);
        break;
      case Marker::kCross:
        cairo_move_to(cr, x - r, y - r);
        cairo_line_to(cr, x + r, y + r);
        cairo_move_to(cr, x - r, y + r);
        cairo_line_to(cr, x + r, y - r);
        break;
    }
  }
};

PlotCanvas::PlotCanvas(int width_px, int height_px) : impl_(std::make_unique<Impl>()) {
  if (width_px <= 0 || height_px <= 0 || width_px > 20000 || height_px > 20000) {
    throw std::invalid_argument("PlotCanvas: image size " + std::to_string(width_px) + "x" + std::to_string(height_px) +
                                " out of range (expected 1..20000 px per side)");
  }
  impl_->w = width_px;
  impl_->h = height_px;
  // Drawing is recorded, then replayed into a PNG or an SVG, so one figure can be written as both.
  const cairo_rectangle_t extents{0.0, 0.0, static_cast<double>(width_px), static_cast<double>(height_px)};
  impl_->surface = cairo_recording_surface_create(CAIRO_CONTENT_COLOR, &extents);
  impl_->cr = cairo_create(impl_->surface);
  if (cairo_status(impl_->cr) != CAIRO_STATUS_SUCCESS) {
    const std::string why = cairo_status_to_string(cairo_status(impl_->cr));
    cairo_destroy(impl_->cr);
    cairo_surface_destroy(impl_->surface);
    throw std::runtime_error("PlotCanvas: cannot create a " + std::to_string(width_px) + "x" +
                             std::to_string(height_px) + " image: " + why);
  }
  cairo_set_antialias(impl_->cr, CAIRO_ANTIALIAS_BEST);
  // Unhinted text: the same glyph positions (and so the same layout) on every output surface.
  cairo_font_options_t* fo = cairo_font_options_create();
  cairo_font_options_set_hint_style(fo, CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_hint_metrics(fo, CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_antialias(fo, CAIRO_ANTIALIAS_GRAY);
  cairo_set_font_options(impl_->cr, fo);
  cairo_font_options_destroy(fo);
  cairo_set_line_join(impl_->cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(impl_->cr, CAIRO_LINE_CAP_ROUND);
  setColor(impl_->cr, colors::kWhite);
  cairo_paint(impl_->cr);
}

PlotCanvas::~PlotCanvas() {
  cairo_destroy(impl_->cr);
  cairo_surface_destroy(impl_->surface);
}

int PlotCanvas::width() const { return impl_->w; }
int PlotCanvas::height() const { return impl_->h; }

double PlotCanvas::textWidth(const std::string& text, double size_px, bool bold) {
  cairo_save(impl_->cr);
  impl_->setFont(size_px, bold);
  cairo_text_extents_t e;
  cairo_text_extents(impl_->cr, text.c_str(), &e);
  cairo_restore(impl_->cr);
  return e.x_advance;
}

void PlotCanvas::drawText(double x_px, double y_px, const std::string& text, double size_px, Color color,
                          TextAlign align, double angle_rad, bool bold) {
  if (text.empty()) return;
  impl_->texts.push_back(text);
  cairo_t* cr = impl_->cr;
  cairo_save(cr);
  impl_->setFont(size_px, bold);
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  cairo_translate(cr, x_px, y_px);
  cairo_rotate(cr, -angle_rad);
  double dx = 0.0;
  if (align == TextAlign::kCenter) dx = -e.x_advance / 2.0;
  if (align == TextAlign::kRight) dx = -e.x_advance;
  // Baseline 0.35 em below the requested centre line: centres digits and lower-case text.
  cairo_move_to(cr, dx, 0.35 * size_px);
  setColor(cr, color);
  cairo_show_text(cr, text.c_str());
  cairo_restore(cr);
}

void PlotCanvas::drawTitle(const std::string& title, const std::string& subtitle) {
  const double cx = impl_->w / 2.0;
  drawText(cx, 30.0, title, 26.0, colors::kBlack, TextAlign::kCenter, 0.0, true);
  drawText(cx, 60.0, subtitle, 17.0, Color{0.3, 0.3, 0.3, 1.0}, TextAlign::kCenter);
}

void PlotCanvas::drawAxes(const Axes& ax, const AxisOptions& opt) {
  cairo_t* cr = impl_->cr;
  const PixelRect& a = ax.area();
  const Ticks xt = opt.x_ticks > 0 ? niceTicks(ax.x0(), ax.x1(), opt.x_ticks) : Ticks{};
  const Ticks yt = opt.y_ticks <= 0 ? Ticks{}
                   : opt.log_y    ? decadeTicks(ax.y0(), ax.y1())
                                  : niceTicks(ax.y0(), ax.y1(), opt.y_ticks);
  const double font = 17.0, tick_len = 6.0;

  cairo_save(cr);
  if (opt.grid) {
    cairo_set_line_width(cr, 1.0);
    setColor(cr, Color{0.90, 0.90, 0.90, 1.0});
    for (double v : xt.values) {
      const double x = std::round(ax.toPixelX(v)) + 0.5;
      cairo_move_to(cr, x, a.y);
      cairo_line_to(cr, x, a.y + a.h);
    }
    for (double v : yt.values) {
      const double y = std::round(ax.toPixelY(v)) + 0.5;
      cairo_move_to(cr, a.x, y);
      cairo_line_to(cr, a.x + a.w, y);
    }
    cairo_stroke(cr);
  }
  setColor(cr, colors::kBlack);
  cairo_set_line_width(cr, 1.2);
  if (opt.frame) {
    // Snapped to pixel centres so the 1 px frame is crisp, not a 2 px gray smear.
    const double x0 = std::floor(a.x) + 0.5, y0 = std::floor(a.y) + 0.5;
    const double x1 = std::floor(a.x + a.w) + 0.5, y1 = std::floor(a.y + a.h) + 0.5;
    cairo_save(cr);
    cairo_set_line_width(cr, 1.0);
    cairo_rectangle(cr, x0, y0, x1 - x0, y1 - y0);
    cairo_stroke(cr);
    cairo_restore(cr);
  }
  for (double v : xt.values) {
    const double x = ax.toPixelX(v);
    cairo_move_to(cr, x, a.y + a.h);
    cairo_line_to(cr, x, a.y + a.h + tick_len);
  }
  for (double v : yt.values) {
    const double y = ax.toPixelY(v);
    cairo_move_to(cr, a.x, y);
    cairo_line_to(cr, a.x - tick_len, y);
  }
  cairo_stroke(cr);
  cairo_restore(cr);

  for (double v : xt.values) {
    drawText(ax.toPixelX(v), a.y + a.h + tick_len + 14.0, formatTick(v, xt.step), font, colors::kBlack,
             TextAlign::kCenter);
  }
  double max_w = 0.0;
  for (double v : yt.values) {
    const std::string s = opt.log_y ? decadeLabel(static_cast<int>(v)) : formatTick(v, yt.step);
    max_w = std::max(max_w, textWidth(s, font));
    drawText(a.x - tick_len - 5.0, ax.toPixelY(v), s, font, colors::kBlack, TextAlign::kRight);
  }
  drawText(a.x + a.w / 2.0, a.y + a.h + tick_len + 44.0, opt.x_label, 19.0, colors::kBlack, TextAlign::kCenter);
  drawText(a.x - tick_len - 5.0 - max_w - 22.0, a.y + a.h / 2.0, opt.y_label, 19.0, opt.y_label_color,
           TextAlign::kCenter, kPi / 2.0);
}

void PlotCanvas::drawRightAxis(const Axes& ax, const std::string& label, int ticks, Color color) {
  cairo_t* cr = impl_->cr;
  const PixelRect& a = ax.area();
  const Ticks yt = niceTicks(ax.y0(), ax.y1(), ticks);
  const double font = 17.0, tick_len = 6.0, xr = a.x + a.w;
  cairo_save(cr);
  setColor(cr, colors::kBlack);
  cairo_set_line_width(cr, 1.2);
  for (double v : yt.values) {
    const double y = ax.toPixelY(v);
    cairo_move_to(cr, xr, y);
    cairo_line_to(cr, xr + tick_len, y);
  }
  cairo_stroke(cr);
  cairo_restore(cr);
  double max_w = 0.0;
  for (double v : yt.values) {
    const std::string s = formatTick(v, yt.step);
    max_w = std::max(max_w, textWidth(s, font));
    drawText(xr + tick_len + 5.0, ax.toPixelY(v), s, font, color, TextAlign::kLeft);
  }
  drawText(xr + tick_len + 5.0 + max_w + 22.0, a.y + a.h / 2.0, label, 19.0, color, TextAlign::kCenter, -kPi / 2.0);
}

void PlotCanvas::drawPolyline(const Axes& ax, const std::vector<Vec2>& pts, const LineStyle& style) {
  if (pts.size() < 2) return;
  cairo_t* cr = impl_->cr;
  cairo_save(cr);
  impl_->clipTo(ax);
  cairo_new_path(cr);
  impl_->appendPolyline(ax, pts);
  impl_->lineStyle(style);
  cairo_stroke(cr);
  cairo_restore(cr);
}

void PlotCanvas::drawPolyline(const Axes& ax, const std::vector<double>& xs, const std::vector<double>& ys,
                              const LineStyle& style) {
  const std::size_t n = std::min(xs.size(), ys.size());
  std::vector<Vec2> pts(n);
  for (std::size_t i = 0; i < n; ++i) pts[i] = {xs[i], ys[i]};
  drawPolyline(ax, pts, style);
}

void PlotCanvas::fillPolygon(const Axes& ax, const std::vector<Vec2>& pts, Color fill, Color edge,
                             double edge_width_px) {
  fillPolygons(ax, {pts}, fill, edge, edge_width_px);
}

void PlotCanvas::fillPolygons(const Axes& ax, const std::vector<std::vector<Vec2>>& polys, Color fill, Color edge,
                              double edge_width_px) {
  if (polys.empty()) return;
  cairo_t* cr = impl_->cr;
  cairo_save(cr);
  impl_->clipTo(ax);
  const bool stroke = edge.a > 0.0 && edge_width_px > 0.0;
  if (polys.size() >= kSoftwareRasterMin && !stroke) {
    CoverageMask mask(ax.area());
    {
      std::vector<Vec2> q;
      for (const auto& poly : polys) {
        q.clear();
        for (const Vec2& v : poly)
          if (finite(v)) q.push_back(ax.toPixel(v));
        if (q.size() < 3) continue;
        double bx0 = q[0].x, bx1 = q[0].x, by0 = q[0].y, by1 = q[0].y;
        for (const Vec2& v : q) {
          bx0 = std::min(bx0, v.x);
          bx1 = std::max(bx1, v.x);
          by0 = std::min(by0, v.y);
          by1 = std::max(by1, v.y);
        }
        // Non-zero winding number of the sample point, as Cairo's fill rule.
        mask.cover(bx0, by0, bx1, by1, [&q](double sx, double sy) {
          int wn = 0;
          for (std::size_t k = 0; k < q.size(); ++k) {
            const Vec2& a = q[k];
            const Vec2& b = q[(k + 1) % q.size()];
            const double side = (b.x - a.x) * (sy - a.y) - (sx - a.x) * (b.y - a.y);
            if (a.y <= sy) {
              if (b.y > sy && side > 0) ++wn;
            } else if (b.y <= sy && side < 0) {
              --wn;
            }
          }
          return wn != 0;
        });
      }
      mask.paint(cr, fill);
      cairo_restore(cr);
      return;
    }
  }
  cairo_new_path(cr);
  for (const auto& p : polys) impl_->appendPolygon(ax, p);
  cairo_set_fill_rule(cr, CAIRO_FILL_RULE_WINDING);
  setColor(cr, fill);
  if (stroke) {
    cairo_fill_preserve(cr);
    setColor(cr, edge);
    cairo_set_line_width(cr, edge_width_px);
    cairo_stroke(cr);
  } else {
    cairo_fill(cr);
  }
  cairo_restore(cr);
}

void PlotCanvas::fillDisc(const Axes& ax, Vec2 c, double radius, Color fill, Color edge, double edge_width_px) {
  if (!finite(c) || !(radius >= 0.0)) return;
  cairo_t* cr = impl_->cr;
  cairo_save(cr);
  impl_->clipTo(ax);
  const Vec2 q = ax.toPixel(c);
  cairo_new_path(cr);
  cairo_arc(cr, q.x, q.y, std::max(radius * ax.scaleX(), 0.5), 0.0, 2.0 * kPi);
  setColor(cr, fill);
  if (edge.a > 0.0 && edge_width_px > 0.0) {
    cairo_fill_preserve(cr);
    setColor(cr, edge);
    cairo_set_line_width(cr, edge_width_px);
    cairo_stroke(cr);
  } else {
    cairo_fill(cr);
  }
  cairo_restore(cr);
}

void PlotCanvas::drawDots(const Axes& ax, const std::vector<Vec2>& pts, double radius_px, Color fill) {
  if (pts.empty()) return;
  cairo_t* cr = impl_->cr;
  cairo_save(cr);
  impl_->clipTo(ax);
  if (pts.size() >= kSoftwareRasterMin) {
    CoverageMask mask(ax.area());
    {
      const double r2 = radius_px * radius_px;
      for (const Vec2& p : pts) {
        if (!finite(p)) continue;
        const Vec2 q = ax.toPixel(p);
        mask.cover(q.x - radius_px, q.y - radius_px, q.x + radius_px, q.y + radius_px,
                   [&](double sx, double sy) { return (sx - q.x) * (sx - q.x) + (sy - q.y) * (sy - q.y) <= r2; });
      }
      mask.paint(cr, fill);
      cairo_restore(cr);
      return;
    }
  }
  cairo_new_path(cr);
  for (const Vec2& p : pts) {
    if (!finite(p)) continue;
    const Vec2 q = ax.toPixel(p);
    cairo_new_sub_path(cr);
    cairo_arc(cr, q.x, q.y, radius_px, 0.0, 2.0 * kPi);
  }
  setColor(cr, fill);
  cairo_fill(cr);
  cairo_restore(cr);
}

void PlotCanvas::drawMarker(const Axes& ax, Vec2 p, Marker m, double size_px, Color fill, Color edge,
                            double edge_width_px) {
  if (!finite(p)) return;
  cairo_t* cr = impl_->cr;
  cairo_save(cr);
  impl_->clipTo(ax);
  const Vec2 q = ax.toPixel(p);
  cairo_new_path(cr);
  impl_->markerPath(q.x, q.y, m, size_px);
  if (m == Marker::kCross) {
    setColor(cr, fill);
    cairo_set_line_width(cr, std::max(1.5, edge_width_px));
    cairo_stroke(cr);
  } else {
    setColor(cr, fill);
    if (edge.a > 0.0 && edge_width_px > 0.0) {
      cairo_fill_preserve(cr);
      setColor(cr, edge);
      cairo_set_line_width(cr, edge_width_px);
      cairo_stroke(cr);
    } else {
      cairo_fill(cr);
    }
  }
  cairo_restore(cr);
}

void PlotCanvas::fillRect(const Axes& ax, double x0, double y0, double x1, double y1, Color fill, Color edge,
                          double edge_width_px) {
  fillPolygons(ax, {{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}}, fill, edge, edge_width_px);
}

void PlotCanvas::drawLegend(const Axes& ax, const std::vector<LegendEntry>& entries, LegendPos pos,
                            const std::vector<Vec2>& avoid) {
  if (entries.empty()) return;
  cairo_t* cr = impl_->cr;
  const double font = 16.0, row = 28.0, key_w = 34.0, pad = 10.0;
  double text_w = 0.0;
  for (const auto& e : entries) text_w = std::max(text_w, textWidth(e.label, font));
  const double w = pad + key_w + 8.0 + text_w + pad;
  const double h = pad + row * static_cast<double>(entries.size()) + pad - 6.0;
  const PixelRect& a = ax.area();
  const double m = 12.0;
  auto corner = [&](LegendPos p) -> Vec2 {
    switch (p) {
      case LegendPos::kTopRight:
        return {a.x + a.w - m - w, a.y + m};
      case LegendPos::kBottomLeft:
        return {a.x + m, a.y + a.h - m - h};
      case LegendPos::kBottomRight:
        return {a.x + a.w - m - w, a.y + a.h - m - h};
      case LegendPos::kOutsideRight:
        return {a.x + a.w + 20.0, a.y};
      default:
        return {a.x + m, a.y + m};
    }
  };
  if (pos == LegendPos::kBest) {
    // The corner box that hides the fewest of the given points; ties go to the first in this order.
    const std::array<LegendPos, 4> order{LegendPos::kTopLeft, LegendPos::kTopRight, LegendPos::kBottomRight,
                                         LegendPos::kBottomLeft};
    std::size_t best_count = std::numeric_limits<std::size_t>::max();
    for (LegendPos p : order) {
      const Vec2 c = corner(p);
      std::size_t count = 0;
      for (const Vec2& q : avoid) {
        if (!finite(q)) continue;
        const Vec2 px = ax.toPixel(q);
        if (px.x >= c.x - 4 && px.x <= c.x + w + 4 && px.y >= c.y - 4 && px.y <= c.y + h + 4) ++count;
      }
      if (count < best_count) {
        best_count = count;
        pos = p;
      }
    }
  }
  const Vec2 o = corner(pos);
  cairo_save(cr);
  cairo_rectangle(cr, o.x, o.y, w, h);
  setColor(cr, Color{1.0, 1.0, 1.0, 0.92});
  cairo_fill_preserve(cr);
  setColor(cr, Color{0.6, 0.6, 0.6, 1.0});
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const LegendEntry& e = entries[i];
    const double cy = o.y + pad + row * (static_cast<double>(i) + 0.5) - 3.0;
    const double kx = o.x + pad;
    if (e.has_fill) {
      cairo_rectangle(cr, kx + 4.0, cy - 8.0, key_w - 8.0, 16.0);
      setColor(cr, e.fill);
      cairo_fill_preserve(cr);
      setColor(cr, e.color);
      cairo_set_line_width(cr, 1.0);
      cairo_stroke(cr);
    }
    if (e.line_width_px > 0.0) {
      impl_->lineStyle(LineStyle{e.color, e.line_width_px, e.dashed});
      cairo_move_to(cr, kx, cy);
      cairo_line_to(cr, kx + key_w, cy);
      cairo_stroke(cr);
      cairo_set_dash(cr, nullptr, 0, 0.0);
    }
    if (e.has_marker) {
      cairo_new_path(cr);
      impl_->markerPath(kx + key_w / 2.0, cy, e.marker, e.marker_px);
      setColor(cr, e.color);
      if (e.marker == Marker::kCross) {
        cairo_set_line_width(cr, 1.5);
        cairo_stroke(cr);
      } else {
        cairo_fill(cr);
      }
    }
    cairo_restore(cr);
    drawText(kx + key_w + 8.0, cy, e.label, font);
    cairo_save(cr);
  }
  cairo_restore(cr);
}

namespace {
void replay(cairo_surface_t* recording, cairo_surface_t* target) {
  cairo_t* cr = cairo_create(target);
  cairo_set_source_surface(cr, recording, 0.0, 0.0);
  cairo_paint(cr);
  cairo_destroy(cr);
}
}  // namespace

void PlotCanvas::writePng(const std::string& path) {
  cairo_surface_flush(impl_->surface);
  cairo_surface_t* img = cairo_image_surface_create(CAIRO_FORMAT_RGB24, impl_->w, impl_->h);
  replay(impl_->surface, img);
  const cairo_status_t st = cairo_surface_status(img);
  if (st != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(img);
    throw std::runtime_error("cannot write PNG '" + path + "': " + cairo_status_to_string(st));
  }
  cairo_surface_flush(img);
  try {
    writeRgb24Png(path, cairo_image_surface_get_data(img), impl_->w, impl_->h, cairo_image_surface_get_stride(img));
  } catch (...) {
    cairo_surface_destroy(img);
    throw;
  }
  cairo_surface_destroy(img);
}

namespace {
// Cairo names SVG groups "surface<N>" after a process-wide surface counter, so the same figure drawn
// twice in one process would differ; renumber them in order of first appearance.
void renumberSvgSurfaceIds(const std::string& path, const std::vector<std::string>& texts) {
  std::string text;
  {
    std::ifstream in(path, std::ios::binary);
    text.assign(std::istreambuf_iterator<char>(in), {});
    if (!in && !in.eof()) throw std::runtime_error("cannot read back SVG '" + path + "'");
  }
  static const std::string kKey = "surface";
  std::string out;
  out.reserve(text.size());
  std::map<std::string, int> ids;
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t k = text.find(kKey, i);
    if (k == std::string::npos) {
      out.append(text, i, std::string::npos);
      break;
    }
    std::size_t e = k + kKey.size();
    while (e < text.size() && std::isdigit(static_cast<unsigned char>(text[e]))) ++e;
    out.append(text, i, k + kKey.size() - i);
    if (e > k + kKey.size()) {
      const auto it =
          ids.emplace(text.substr(k + kKey.size(), e - k - kKey.size()), static_cast<int>(ids.size())).first;
      out += std::to_string(it->second + 1);
    }
    i = e;
  }
  // The drawn texts as a <desc> right after the opening <svg ...> tag, one per line, XML-escaped.
  const std::size_t svg = out.find("<svg");
  const std::size_t open_end = svg == std::string::npos ? std::string::npos : out.find('>', svg);
  if (open_end != std::string::npos && !texts.empty()) {
    std::string desc = "\n<desc>";
    for (const std::string& t : texts) {
      desc += "\n";
      for (char c : t) {
        if (c == '<') desc += "&lt;";
        else if (c == '>') desc += "&gt;";
        else if (c == '&') desc += "&amp;";
        else desc += c;
      }
    }
    desc += "\n</desc>";
    out.insert(open_end + 1, desc);
  }
  std::ofstream o(path, std::ios::binary | std::ios::trunc);
  o << out;
  if (!o) throw std::runtime_error("cannot write SVG '" + path + "': write failed");
}
}  // namespace

void PlotCanvas::writeSvg(const std::string& path) {
  cairo_surface_flush(impl_->surface);
  // Open the file ourselves first: Cairo reports an unwritable SVG only when the surface finishes.
  if (FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fclose(f);
  } else {
    throw std::runtime_error("cannot write SVG '" + path + "': " + std::strerror(errno));
  }
  cairo_surface_t* svg = cairo_svg_surface_create(path.c_str(), impl_->w, impl_->h);
  cairo_svg_surface_set_document_unit(svg, CAIRO_SVG_UNIT_PX);
  replay(impl_->surface, svg);
  cairo_surface_finish(svg);
  const cairo_status_t st = cairo_surface_status(svg);
  cairo_surface_destroy(svg);
  if (st != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error("cannot write SVG '" + path + "': " + cairo_status_to_string(st));
  }
  renumberSvgSurfaceIds(path, impl_->texts);
}

void PlotCanvas::writePdf(const std::string& path) {
  cairo_surface_flush(impl_->surface);
  if (FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fclose(f);
  } else {
    throw std::runtime_error("cannot write PDF '" + path + "': " + std::strerror(errno));
  }
  cairo_surface_t* pdf = cairo_pdf_surface_create(path.c_str(), impl_->w, impl_->h);
  cairo_pdf_surface_set_metadata(pdf, CAIRO_PDF_METADATA_CREATOR, "swarmform");
  cairo_pdf_surface_set_metadata(pdf, CAIRO_PDF_METADATA_CREATE_DATE, "");
  replay(impl_->surface, pdf);
  cairo_surface_finish(pdf);
  const cairo_status_t st = cairo_surface_status(pdf);
  cairo_surface_destroy(pdf);
  if (st != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error("cannot write PDF '" + path + "': " + cairo_status_to_string(st));
  }
}

void PlotCanvas::write(const std::string& path) {
  const auto dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (ext == "svg") {
    writeSvg(path);
  } else if (ext == "pdf") {
    writePdf(path);
  } else {
    writePng(path);
  }
}

// ---- Reading PNGs ---------------------------------------------------------------------------------------

Color RgbImage::at(int x, int y) const {
  if (x < 0 || y < 0 || x >= width || y >= height) return {0, 0, 0, 0};
  const std::size_t i =
      (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 3;
  return {rgb[i] / 255.0, rgb[i + 1] / 255.0, rgb[i + 2] / 255.0, 1.0};
}

RgbImage readPng(const std::string& path) {
  cairo_surface_t* s = cairo_image_surface_create_from_png(path.c_str());
  const cairo_status_t st = cairo_surface_status(s);
  if (st != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(s);
    throw std::runtime_error("cannot read PNG '" + path + "': " + cairo_status_to_string(st));
  }
  cairo_surface_flush(s);
  RgbImage img;
  img.width = cairo_image_surface_get_width(s);
  img.height = cairo_image_surface_get_height(s);
  const int stride = cairo_image_surface_get_stride(s);
  const cairo_format_t f = cairo_image_surface_get_format(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  img.rgb.resize(static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height) * 3);
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      std::uint32_t px = 0;
      std::memcpy(&px, data + static_cast<std::ptrdiff_t>(y) * stride + x * 4, 4);
      // ARGB32 is premultiplied; un-premultiply over white would need the alpha, and our PNGs are RGB.
      unsigned a = f == CAIRO_FORMAT_ARGB32 ? (px >> 24) & 0xff : 255;
      auto chan = [&](unsigned v) -> unsigned char {
        if (a == 0) return 255;  // fully transparent reads as white background
        return static_cast<unsigned char>(std::min(255u, (v * 255u + a / 2) / a));
      };
      const std::size_t i =
          (static_cast<std::size_t>(y) * static_cast<std::size_t>(img.width) + static_cast<std::size_t>(x)) * 3;
      img.rgb[i] = chan((px >> 16) & 0xff);
      img.rgb[i + 1] = chan((px >> 8) & 0xff);
      img.rgb[i + 2] = chan(px & 0xff);
    }
  }
  cairo_surface_destroy(s);
  return img;
}

// ---- Charts ----------------------------------------------------------------------------------------------

namespace {

// Category charts: one slot per label along x; labels rotated by 30 degrees when they would overlap,
// over-long ones shortened in the middle (scenario/planner keep both ends).
struct CategoryLayout {
  std::vector<std::string> labels;
  bool rotate = false;
  PixelRect area;
};

std::string shorten(const std::string& s, std::size_t max_chars) {
  if (s.size() <= max_chars) return s;
  std::size_t head = max_chars / 2 - 1, tail = s.size() - (max_chars - head - 1);
  // Never cut inside a UTF-8 sequence.
  while (head > 0 && (static_cast<unsigned char>(s[head]) & 0xC0) == 0x80) --head;
  while (tail < s.size() && (static_cast<unsigned char>(s[tail]) & 0xC0) == 0x80) ++tail;
  return s.substr(0, head) + "\xe2\x80\xa6" + s.substr(tail);
}

CategoryLayout categoryLayout(PlotCanvas& c, int W, int H, double top, const std::vector<std::string>& labels) {
  CategoryLayout L;
  const double n = static_cast<double>(std::max<std::size_t>(labels.size(), 1));
  double left = 120.0;
  const double right = 40.0;
  double max_w = 0.0;
  for (const auto& s : labels) {
    L.labels.push_back(shorten(s, 34));
    max_w = std::max(max_w, c.textWidth(L.labels.back(), 16.0));
  }
  double slot = (W - left - right) / n;
  L.rotate = max_w > slot * 0.92;
  if (L.rotate && !L.labels.empty()) {
    // The first label reaches cos(30 deg) of its width left of its slot centre: keep it on the image.
    const double need = 0.87 * c.textWidth(L.labels.front(), 16.0) + 12.0;
    if (need > left + slot / 2.0) {
      left = std::min(need - slot / 2.0, W * 0.35);
      slot = (W - left - right) / n;
      left = std::min(std::max(left, need - slot / 2.0), W * 0.35);
    }
  }
  const double label_h = L.rotate ? 0.5 * max_w + 28.0 : 30.0;
  L.area = PixelRect{left, top, W - left - right, H - top - 30.0 - label_h};
  return L;
}

void drawCategoryLabels(PlotCanvas& c, const Axes& ax, const CategoryLayout& L, const std::vector<std::string>& sub) {
  const double y = ax.area().y + ax.area().h + 18.0;
  for (std::size_t i = 0; i < L.labels.size(); ++i) {
    const double x = ax.toPixelX(static_cast<double>(i + 1));
    if (L.rotate) {
      c.drawText(x + 4.0, y - 4.0, L.labels[i], 16.0, colors::kBlack, TextAlign::kRight, kPi / 6.0);
    } else {
      c.drawText(x, y, L.labels[i], 16.0, colors::kBlack, TextAlign::kCenter);
    }
    // Sample sizes just above the frame, where no data is drawn.
    if (i < sub.size()) c.drawText(x, ax.area().y - 12.0, sub[i], 13.0, Color{0.35, 0.35, 0.35, 1}, TextAlign::kCenter);
  }
}

// Labels of invalid categories end in the mark the tables use.
std::vector<std::string> markedLabels(const std::vector<std::string>& labels, const CategoryMarks& marks) {
  std::vector<std::string> out = labels;
  for (std::size_t i = 0; i < out.size(); ++i)
    if (marks.isInvalid(i)) out[i] += " \xe2\x9c\x97";
  return out;
}

// Diagonal gray lines over a data rectangle: an invalid result reads as such in gray-scale print too.
void hatch(PlotCanvas& c, const Axes& ax, double x0, double y0, double x1, double y1) {
  const double px0 = ax.toPixelX(x0), px1 = ax.toPixelX(x1);
  const double py0 = ax.toPixelY(std::max(y0, y1)), py1 = ax.toPixelY(std::min(y0, y1));
  const double w = px1 - px0, h = py1 - py0;
  if (!(w > 0) || !(h > 0)) return;
  const LineStyle line{Color{0.45, 0.45, 0.45, 0.8}, 1.0, false};
  for (double d = 0.0; d < w + h; d += 10.0) {
    // From the left or bottom edge up and to the right, clipped to the rectangle.
    const double ax0 = std::max(0.0, d - h), ay0 = std::min(d, h);
    const double ax1 = std::min(d, w), ay1 = std::max(0.0, d - w);
    // Pixel offsets from the rectangle's bottom-left corner back to data units.
    auto data = [&](double px, double py) {
      return Vec2{x0 + (x1 - x0) * px / w, std::min(y0, y1) + std::abs(y1 - y0) * py / h};
    };
    c.drawPolyline(ax, {data(ax0, ay0), data(ax1, ay1)}, line);
  }
}

void drawErrorBar(PlotCanvas& c, const Axes& ax, double x, double lo, double hi, double cap) {
  const LineStyle line{colors::kBlack, 1.8, false};
  c.drawPolyline(ax, {{x, lo}, {x, hi}}, line);
  c.drawPolyline(ax, {{x - cap, lo}, {x + cap, lo}}, line);
  c.drawPolyline(ax, {{x - cap, hi}, {x + cap, hi}}, line);
}

void drawInvalidLegend(PlotCanvas& c, const Axes& ax, const CategoryMarks& marks, std::size_t n) {
  bool any = false;
  for (std::size_t i = 0; i < n; ++i) any = any || marks.isInvalid(i);
  if (!any) return;
  LegendEntry e;
  e.label = marks.invalid_note;
  e.color = roles::kInvalid;
  e.has_fill = true;
  e.fill = Color{0.85, 0.85, 0.85, 1.0};
  c.drawLegend(ax, {e}, LegendPos::kTopRight);
}

}  // namespace

void drawBoxPlot(const std::string& png, const std::string& title, const std::string& y_label,
                 const std::vector<std::string>& group_labels, const std::vector<std::vector<double>>& raw_values,
                 bool log_y, const CategoryMarks& marks) {
  // On a log axis the boxes are drawn in log10 units (the axis labels the decades with the values).
  std::vector<std::vector<double>> logged;
  if (log_y) {
    for (const auto& group : raw_values) {
      logged.emplace_back();
      for (double v : group)
        if (std::isfinite(v) && v > 0.0) logged.back().push_back(std::log10(v));
    }
  }
  const std::vector<std::vector<double>>& values = log_y ? logged : raw_values;
  if (group_labels.size() != values.size()) {
    throw std::invalid_argument("drawBoxPlot: " + std::to_string(group_labels.size()) + " labels for " +
                                std::to_string(values.size()) + " groups (expected one label per group)");
  }
  const int W = 1200, H = 800;
  PlotCanvas c(W, H);
  const std::size_t n = std::max<std::size_t>(values.size(), 1);
  std::vector<BoxStats> stats;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& v : values) {
    stats.push_back(boxStats(v));
    if (stats.back().n > 0) {
      lo = std::min(lo, stats.back().min);
      hi = std::max(hi, stats.back().max);
    }
  }
  if (!std::isfinite(lo)) {
    lo = 0.0;
    hi = 1.0;
  }
  const bool non_negative = lo >= 0.0;
  if (hi - lo < 1e-12 * std::max(1.0, std::abs(hi))) {
    const double d = lo == 0.0 ? 1.0 : std::abs(lo) * 0.1;
    lo -= d;
    hi += d;
  } else {
    const double pad = (hi - lo) * 0.05;
    lo -= pad;
    hi += pad;
  }
  if (log_y) {  // whole decades, at least one
    lo = std::floor(lo + 1e-9);
    hi = std::ceil(hi - 1e-9);
    if (hi <= lo) hi = lo + 1.0;
  } else {
    niceRange(lo, hi, 7);
    if (non_negative && lo < 0.0) lo = 0.0;  // times, lengths, rates: no negative axis for padding's sake
  }
  const CategoryLayout layout = categoryLayout(c, W, H, 100.0, markedLabels(group_labels, marks));
  const Axes ax(layout.area, 0.5, static_cast<double>(n) + 0.5, lo, hi);
  c.drawTitle(title, marks.caption);
  AxisOptions opt;
  opt.y_label = y_label;
  opt.x_ticks = 0;  // the category labels replace the x ticks
  opt.y_ticks = 7;
  opt.log_y = log_y;
  if (log_y) opt.y_label += " (log scale)";
  c.drawAxes(ax, opt);
  std::vector<std::string> sub;
  const double half = std::min(0.3, 0.3 * 8.0 / static_cast<double>(n) + 0.1);
  for (std::size_t i = 0; i < stats.size(); ++i) {
    const BoxStats& s = stats[i];
    const double x = static_cast<double>(i + 1);
    sub.push_back(s.n == 0 ? "n/a" : "n=" + std::to_string(s.n));
    if (s.n == 0) continue;
    const bool bad = marks.isInvalid(i);
    const Color col = bad ? roles::kInvalid : paletteColor(i);
    const Color fill{col.r, col.g, col.b, bad ? 0.15 : 0.30};
    const LineStyle edge{bad ? roles::kInvalid : Color{0.15, 0.15, 0.15, 1}, 1.5, bad};
    c.drawPolyline(ax, {{x, s.whisker_lo}, {x, s.q1}}, edge);
    c.drawPolyline(ax, {{x, s.q3}, {x, s.whisker_hi}}, edge);
    c.drawPolyline(ax, {{x - half / 2, s.whisker_lo}, {x + half / 2, s.whisker_lo}}, edge);
    c.drawPolyline(ax, {{x - half / 2, s.whisker_hi}, {x + half / 2, s.whisker_hi}}, edge);
    c.fillRect(ax, x - half, s.q1, x + half, s.q3, fill, col, 1.8);
    if (bad) hatch(c, ax, x - half, s.q1, x + half, s.q3);
    c.drawPolyline(ax, {{x - half, s.median}, {x + half, s.median}},
                   LineStyle{bad ? roles::kInvalid : colors::kBlack, 2.5, false});
    for (double o : s.outliers) c.drawMarker(ax, {x, o}, Marker::kCircle, 9.0, colors::kWhite, col, 1.5);
  }
  drawCategoryLabels(c, ax, layout, sub);
  drawInvalidLegend(c, ax, marks, stats.size());
  c.write(png);
}

bool wantsLogAxis(const std::vector<std::vector<double>>& values) {
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  for (const auto& group : values)
    for (double v : group) {
      if (!std::isfinite(v)) continue;
      if (v <= 0.0) return false;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  return std::isfinite(lo) && hi >= 100.0 * lo;
}

void drawBarChart(const std::string& png, const std::string& title, const std::string& y_label,
                  const std::vector<std::string>& labels, const std::vector<double>& values, double y_max,
                  const CategoryMarks& marks) {
  if (labels.size() != values.size()) {
    throw std::invalid_argument("drawBarChart: " + std::to_string(labels.size()) + " labels for " +
                                std::to_string(values.size()) + " values (expected one label per value)");
  }
  const int W = 1200, H = 800;
  PlotCanvas c(W, H);
  const std::size_t n = std::max<std::size_t>(values.size(), 1);
  double lo = 0.0, hi = y_max;
  if (!(y_max > 0.0) || !std::isfinite(y_max)) {
    hi = 0.0;
    for (double v : values) {
      if (std::isfinite(v)) {
        hi = std::max(hi, v);
        lo = std::min(lo, v);
      }
    }
    if (hi <= lo) hi = lo + 1.0;
    niceRange(lo, hi, 6);
  }
  const CategoryLayout layout = categoryLayout(c, W, H, 100.0, markedLabels(labels, marks));
  const Axes ax(layout.area, 0.5, static_cast<double>(n) + 0.5, lo, hi);
  c.drawTitle(title, marks.caption);
  AxisOptions o;
  o.y_label = y_label;
  o.x_ticks = 0;
  c.drawAxes(ax, o);
  const double half = 0.35;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double x = static_cast<double>(i + 1);
    const double v = values[i];
    std::string text;
    double ty;
    if (std::isfinite(v)) {
      const double vc = std::clamp(v, lo, hi);
      const bool bad = marks.isInvalid(i);
      const Color col = bad ? Color{0.85, 0.85, 0.85, 1.0} : paletteColor(i);
      c.fillRect(ax, x - half, std::max(lo, 0.0), x + half, vc, col, Color{col.r * 0.7, col.g * 0.7, col.b * 0.7, 1.0},
                 1.0);
      if (bad) hatch(c, ax, x - half, std::max(lo, 0.0), x + half, vc);
      double top = vc;
      if (i < marks.lo.size() && i < marks.hi.size() && std::isfinite(marks.lo[i]) && std::isfinite(marks.hi[i])) {
        const double a = std::clamp(marks.lo[i], lo, hi), b = std::clamp(marks.hi[i], lo, hi);
        drawErrorBar(c, ax, x, a, b, 0.12);
        top = std::max(top, b);
      }
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.3g", v);
      text = buf;
      ty = ax.toPixelY(top) - 14.0;
    } else {
      text = "n/a";
      ty = ax.toPixelY(std::max(lo, 0.0)) - 14.0;
    }
    c.drawText(ax.toPixelX(x), ty, text, 16.0, colors::kBlack, TextAlign::kCenter);
  }
  std::vector<std::string> sub;
  for (std::size_t k : marks.n) sub.push_back("n=" + std::to_string(k));
  drawCategoryLabels(c, ax, layout, sub);
  drawInvalidLegend(c, ax, marks, values.size());
  c.write(png);
}

}  // namespace swarmform::report
