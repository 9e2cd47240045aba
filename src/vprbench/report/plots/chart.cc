#include "vprbench/report/plots/chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <future>
#include <limits>
#include <mutex>
#include <random>
#include <string>
#include <vector>

#include <unistd.h>

#include <plplot.h>

#include <opencv2/imgproc.hpp>

#include "vprbench/core/error.h"
#include "vprbench/io/atomic_file.h"
#include "vprbench/io/image_codecs.h"
#include "vprbench/report/plots/palette.h"

namespace vprbench::report::plots {

namespace {

// cmap0 slots: 0 background, 1 axes and text, 2 grid, 3 grey reference lines, 4.. series colours.
constexpr int kBackgroundSlot = 0, kInkSlot = 1, kGridSlot = 2, kGreySlot = 3, kFirstSeriesSlot = 4;

// Layout in pixels of the page; converted to PLplot's normalised coordinates per figure.
constexpr double kFigureTitlePx = 56, kOuterPx = 16, kPanelLeftPx = 92, kPanelBottomPx = 72, kPanelTopPx = 50,
                 kPanelRightPx = 24, kPanelRightAxisPx = 96, kLegendWidthPx = 320;
// Text size relative to PLplot's default on a 720 px high page (legible at report size). The cairo devices
// scale text with the page height, so taller figures get a proportionally smaller factor.
// Point marker: a Unicode bullet, drawn with the text font, identical in the plot and in the legend.
constexpr const char* kMarker = "\u2022";
constexpr double kCharScale = 0.78, kCharScaleHeightPx = 720;

// PLplot treats '#' as its escape character in every string it draws.
std::string plot_text(const std::string& s) {
  std::string out;
  for (const char c : s) {
    out += c;
    if (c == '#') out += '#';
  }
  return out;
}

void set_palette() {
  std::vector<PLINT> r{255, 34, 222, 110}, g{255, 34, 222, 110}, b{255, 34, 222, 110};
  for (const auto& c : kSeriesColours) {
    r.push_back(c.r);
    g.push_back(c.g);
    b.push_back(c.b);
  }
  plscmap0(r.data(), g.data(), b.data(), static_cast<PLINT>(r.size()));
}

int colour_slot(int colour) {
  if (colour == kBlack) return kInkSlot;
  if (colour == kGrey) return kGreySlot;
  return kFirstSeriesSlot + ((colour % 10) + 10) % 10;
}

// Past ten series the colours repeat, so the line style changes with each further block of ten.
PLINT line_style(const Series& s) {
  LineStyle style = s.style;
  if (style == LineStyle::kSolid && s.colour >= 10)
    style = (s.colour / 10) % 2 == 1 ? LineStyle::kDashed : LineStyle::kDotted;
  switch (style) {
    case LineStyle::kSolid:
      return 1;
    case LineStyle::kDashed:
      return 3;
    case LineStyle::kDotted:
      return 2;
  }
  return 1;
}

const char* marker_glyph(const Series& s) { return s.marker.empty() ? kMarker : s.marker.c_str(); }

struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  bool empty() const { return !(lo <= hi); }
};

// The y axis a series is drawn against.
const Axis& y_axis_of(const Series& s, const Panel& p) { return s.secondary && p.y2 ? *p.y2 : p.y; }

// The points of a series as drawn: finite, and log10-transformed on log axes; `kept` (when given) gets the
// index of each point drawn, for its label.
void drawable_points(const Series& s, const Panel& p, std::vector<PLFLT>& xs, std::vector<PLFLT>& ys,
                     std::vector<std::size_t>* kept = nullptr) {
  xs.clear();
  ys.clear();
  if (kept) kept->clear();
  const bool y_log = y_axis_of(s, p).log;
  const std::size_t n = std::min(s.x.size(), s.y.size());
  for (std::size_t i = 0; i < n; ++i) {
    double x = s.x[i], y = s.y[i];
    if (!std::isfinite(x) || !std::isfinite(y)) continue;
    if (p.x.log) {
      if (x <= 0) continue;
      x = std::log10(x);
    }
    if (y_log) {
      if (y <= 0) continue;
      y = std::log10(y);
    }
    xs.push_back(x);
    ys.push_back(y);
    if (kept) kept->push_back(i);
  }
}

Range axis_range(const Axis& axis, const Range& data) {
  Range r = data;
  if (axis.min) r.lo = axis.log ? std::log10(*axis.min) : *axis.min;
  if (axis.max) r.hi = axis.log ? std::log10(*axis.max) : *axis.max;
  if (r.empty()) r = {0, 1};
  if (r.hi - r.lo < 1e-12) {
    const double pad = axis.log ? 0.5 : std::max(std::abs(r.lo) * 0.1, 0.5);
    r = {r.lo - pad, r.hi + pad};
  } else if (!axis.min || !axis.max) {
    // A little room so lines on the edge of the data are not hidden by the frame.
    const double pad = (r.hi - r.lo) * 0.03;
    if (!axis.min) r.lo -= pad;
    if (!axis.max) r.hi += pad;
  }
  return r;
}

// Linear tick labels as plain numbers (0.02, 0.04), not PLplot's shared "(x10^-2)" exponent, which would sit
// by the figure title on a right-hand axis.
void plain_linear_label(PLINT /*axis*/, PLFLT value, char* label, PLINT length, PLPointer /*data*/) {
  std::snprintf(label, static_cast<std::size_t>(length), "%g", std::abs(value) < 1e-12 ? 0.0 : value);
}

// Log-axis tick labels as plain numbers (0.1, 1, 10, 1000) rather than PLplot's 10^k: easier to read off.
void plain_log_label(PLINT /*axis*/, PLFLT value, char* label, PLINT length, PLPointer /*data*/) {
  std::snprintf(label, static_cast<std::size_t>(length), "%g", std::pow(10.0, value));
}

// Draws the series of one axis (primary or secondary) in the current window.
void draw_panel_series(const Panel& panel, bool secondary, const Range& xr, const Range& yr) {
  std::vector<PLFLT> xs, ys;
  std::vector<std::size_t> kept;
  for (const auto& s : panel.series) {
    if ((s.secondary && panel.y2.has_value()) != secondary) continue;
    drawable_points(s, panel, xs, ys, &kept);
    if (xs.empty()) continue;
    plcol0(colour_slot(s.colour));
    pllsty(line_style(s));
    if (s.line && xs.size() > 1) plline(static_cast<PLINT>(xs.size()), xs.data(), ys.data());
    PLFLT default_mm = 0, height_mm = 0;
    if (s.markers || xs.size() == 1) {
      pllsty(1);
      plgchr(&default_mm, &height_mm);
      const PLFLT text_scale = default_mm > 0 ? height_mm / default_mm : 1;
      plschr(0, text_scale * s.marker_scale);
      plstring(static_cast<PLINT>(xs.size()), xs.data(), ys.data(), marker_glyph(s));
      plschr(0, text_scale);
    }
    if (s.point_labels.empty()) continue;
    // Labels a little right of and above each point, smaller than the text.
    plgchr(&default_mm, &height_mm);
    const PLFLT text_scale = default_mm > 0 ? height_mm / default_mm : 1;
    plschr(0, text_scale * 0.8);
    const double dx = (xr.hi - xr.lo) * 0.008, dy = (yr.hi - yr.lo) * 0.02;
    for (std::size_t k = 0; k < xs.size(); ++k) {
      if (kept[k] >= s.point_labels.size() || s.point_labels[kept[k]].empty()) continue;
      // Near the right edge the label goes to the left of its point, so the frame does not cut it.
      const bool right_edge = xs[k] > xr.hi - (xr.hi - xr.lo) * 0.15;
      plptex(xs[k] + (right_edge ? -dx : dx), ys[k] + dy, 1, 0, right_edge ? 1 : 0,
             plot_text(s.point_labels[kept[k]]).c_str());
    }
    plschr(0, text_scale);
  }
}

void draw_panel(const Panel& panel, double vx0, double vx1, double vy0, double vy1) {
  Range xr, yr, y2r;
  std::vector<PLFLT> xs, ys;
  for (const auto& s : panel.series) {
    drawable_points(s, panel, xs, ys);
    Range& r = s.secondary && panel.y2 ? y2r : yr;
    for (std::size_t i = 0; i < xs.size(); ++i) {
      xr = {std::min(xr.lo, xs[i]), std::max(xr.hi, xs[i])};
      r = {std::min(r.lo, ys[i]), std::max(r.hi, ys[i])};
    }
  }
  const bool no_data = xr.empty();
  xr = axis_range(panel.x, xr);
  yr = axis_range(panel.y, yr);

  plvpor(vx0, vx1, vy0, vy1);
  plwind(xr.lo, xr.hi, yr.lo, yr.hi);
  plwidth(1.0);
  pllsty(1);
  plcol0(kGridSlot);
  plbox(panel.x.log ? "gl" : "g", 0, 0, panel.y.log ? "gl" : "g", 0, 0);

  plwidth(2.2);
  draw_panel_series(panel, false, xr, yr);
  if (panel.y2) {
    // The secondary series in their own window over the same viewport, then its axis on the right.
    y2r = axis_range(*panel.y2, y2r);
    plwind(xr.lo, xr.hi, y2r.lo, y2r.hi);
    draw_panel_series(panel, true, xr, y2r);
    pllsty(1);
    plwidth(1.2);
    plcol0(kInkSlot);
    plslabelfunc(panel.y2->log ? plain_log_label : plain_linear_label, nullptr);
    plbox("", 0, 0, panel.y2->log ? "cmstvlo" : "cmstvo", 0, 0);
    plmtex("r", 5.0, 0.5, 0.5, plot_text(panel.y2->label).c_str());
    plwind(xr.lo, xr.hi, yr.lo, yr.hi);
  }
  pllsty(1);
  plwidth(1.2);
  plcol0(kInkSlot);
  std::string xopt = "bcnst", yopt = panel.y2 ? "bnstv" : "bcnstv";
  if (panel.x.log) xopt += "lo";
  if (panel.y.log) yopt += "lo";
  plslabelfunc(plain_log_label, nullptr);
  plbox(xopt.c_str(), 0, 0, yopt.c_str(), 0, 0);
  plmtex("b", 3.0, 0.5, 0.5, plot_text(panel.x.label).c_str());
  plmtex("l", 4.2, 0.5, 0.5, plot_text(panel.y.label).c_str());
  if (!panel.title.empty()) plmtex("t", 0.9, 0.5, 0.5, plot_text(panel.title).c_str());
  if (no_data) plptex((xr.lo + xr.hi) / 2, (yr.lo + yr.hi) / 2, 1, 0, 0.5, "no data");
}

void draw_legend(const Figure& figure, double vx0, double vx1, double vy0, double vy1) {
  if (!figure.legend || figure.panels.empty()) return;
  std::vector<const Series*> entries;
  for (const auto& s : figure.panels.front().series)
    if (!s.label.empty()) entries.push_back(&s);
  if (entries.empty()) return;
  const auto n = static_cast<PLINT>(entries.size());
  std::vector<PLINT> opts, text_colours, line_colours, line_styles, symbol_colours, symbol_numbers;
  std::vector<PLFLT> line_widths, symbol_scales;
  std::vector<std::string> texts;
  std::vector<const char*> text_ptrs, symbol_ptrs;
  for (const Series* s : entries) {
    PLINT opt = 0;
    if (s->line) opt |= PL_LEGEND_LINE;
    if (s->markers) opt |= PL_LEGEND_SYMBOL;
    if (opt == 0) opt = PL_LEGEND_LINE;
    opts.push_back(opt);
    text_colours.push_back(kInkSlot);
    line_colours.push_back(colour_slot(s->colour));
    line_styles.push_back(line_style(*s));
    line_widths.push_back(2.6);
    symbol_colours.push_back(colour_slot(s->colour));
    // A large plot glyph would spill out of the legend box: capped there.
    symbol_scales.push_back(0.9 * std::min(s->marker_scale, 1.3));
    symbol_numbers.push_back(1);
    texts.push_back(plot_text(s->label));
  }
  for (std::size_t i = 0; i < entries.size(); ++i) {
    text_ptrs.push_back(texts[i].c_str());
    symbol_ptrs.push_back(marker_glyph(*entries[i]));
  }
  // The legend fills the strip right of the panels, from the top down, so it never hides a curve.
  plvpor(vx0, vx1, vy0, vy1);
  plwind(0, 1, 0, 1);
  PLFLT w = 0, h = 0;
  pllegend(&w, &h, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX,
           PL_POSITION_VIEWPORT | PL_POSITION_INSIDE | PL_POSITION_LEFT | PL_POSITION_TOP, 0.0, 0.0, 0.12,
           kBackgroundSlot, kInkSlot, 1, 0, 0, n, opts.data(), 0.6, 0.62, 2.0, 0.0, text_colours.data(),
           text_ptrs.data(), nullptr, nullptr, nullptr, nullptr, line_colours.data(), line_styles.data(),
           line_widths.data(), symbol_colours.data(), symbol_scales.data(), symbol_numbers.data(), symbol_ptrs.data());
}

void draw(const Figure& figure) {
  const double W = figure.width_px, H = figure.height_px;
  pladv(0);
  // Figure title across the top.
  plvpor(0, 1, 0, 1);
  plwind(0, 1, 0, 1);
  plcol0(kInkSlot);
  const double char_scale = kCharScale * kCharScaleHeightPx / H;
  plschr(0, char_scale * 1.15);
  plptex(0.5, 1 - (kFigureTitlePx * 0.55) / H, 1, 0, 0.5, plot_text(figure.title).c_str());
  plschr(0, char_scale);

  const double grid_x0 = kOuterPx / W;
  const double grid_x1 = 1 - (kOuterPx + (figure.legend ? kLegendWidthPx : 0)) / W;
  const double grid_y0 = kOuterPx / H, grid_y1 = 1 - kFigureTitlePx / H;
  const int cols = std::max(1, figure.columns);
  const int rows = std::max<int>(1, (static_cast<int>(figure.panels.size()) + cols - 1) / cols);
  const double cw = (grid_x1 - grid_x0) / cols, ch = (grid_y1 - grid_y0) / rows;
  for (std::size_t i = 0; i < figure.panels.size(); ++i) {
    const int r = static_cast<int>(i) / cols, c = static_cast<int>(i) % cols;
    const double x0 = grid_x0 + c * cw, y1 = grid_y1 - r * ch;
    const double right_px = figure.panels[i].y2 ? kPanelRightAxisPx : kPanelRightPx;
    draw_panel(figure.panels[i], x0 + kPanelLeftPx / W, x0 + cw - right_px / W, y1 - ch + kPanelBottomPx / H,
               y1 - kPanelTopPx / H);
  }
  draw_legend(figure, grid_x1, 1 - kOuterPx / W, grid_y0 + kPanelBottomPx / H, grid_y1 - kPanelTopPx / H);
}

bool has_device(const char* name) {
  // plgDevs fills caller-owned arrays; n is their capacity on entry and the device count on return.
  std::vector<const char*> menu_store(256), name_store(256);
  const char** menus = menu_store.data();
  const char** names = name_store.data();
  int n = static_cast<int>(name_store.size());
  plgDevs(&menus, &names, &n);
  for (int i = 0; i < n; ++i)
    if (std::strcmp(names[i], name) == 0) return true;
  return false;
}

void render_to(const Figure& figure, const char* device, const std::filesystem::path& file) {
  // The device list does not change while the process runs: ask once.
  static const bool png_ok = has_device("pngcairo"), svg_ok = has_device("svgcairo");
  if (!(std::strcmp(device, "pngcairo") == 0 ? png_ok : svg_ok))
    throw Error(file.string() + ": PLplot has no \"" + device +
                "\" device (install the Debian package plplot-driver-cairo)");
  std::error_code ec;
  std::filesystem::create_directories(file.parent_path(), ec);
  if (ec) throw Error(file.parent_path().string() + ": cannot create folder (" + ec.message() + ")");
  const auto temp = std::filesystem::path(file.string() + ".tmp." + std::to_string(::getpid()) + "." +
                                          std::to_string(std::random_device{}()));
  {
    // PLplot exits the process on errors it cannot report, so fail here first when the file cannot be made.
    std::FILE* probe = std::fopen(temp.c_str(), "wb");
    if (!probe) throw Error(file.string() + ": cannot write (cannot create " + temp.string() + ")");
    std::fclose(probe);
  }
  plsdev(device);
  plsfnam(temp.c_str());
  plspage(90, 90, figure.width_px, figure.height_px, 0, 0);
  set_palette();
  plinit();
  draw(figure);
  plend();
  std::filesystem::rename(temp, file, ec);
  if (ec) {
    std::filesystem::remove(temp, ec);
    throw Error(file.string() + ": cannot move the finished figure into place");
  }
}

// The figure's PNG pixels: PLplot's cairo memory device draws into an RGB buffer (white first: that device
// keeps what the buffer holds instead of painting the background), the same cairo drawing as the pngcairo
// device, which would also deflate the file inside plend, under the lock.
cv::Mat draw_to_memory(const Figure& figure, const std::filesystem::path& file) {
  static const bool mem_ok = has_device("memcairo");
  if (!mem_ok)
    throw Error(file.string() + ": PLplot has no \"memcairo\" device (install the Debian package plplot-driver-cairo)");
  cv::Mat rgb(figure.height_px, figure.width_px, CV_8UC3, cv::Scalar(255, 255, 255));
  plsdev("memcairo");
  plsmem(figure.width_px, figure.height_px, rgb.data);
  plspage(90, 90, figure.width_px, figure.height_px, 0, 0);
  set_palette();
  plinit();
  draw(figure);
  plend();
  return rgb;
}

// Deflates the drawn pixels into `file` (through a temporary name, then renamed into place); any thread.
void write_png_file(const cv::Mat& rgb, const std::filesystem::path& file) {
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  // zlib level 3 and the Up filter: files within ~20% of the cairo device's (its default level 6, adaptive
  // filters) in a sixth of its time; the adaptive filters alone took three quarters of it (15 -> 4 ms a figure).
  std::vector<unsigned char> bytes;
  try {
    bytes = encode_png(bgr, 3, PngRowFilter::kUp);
  } catch (const Error& e) {
    throw Error(file.string() + ": " + e.what());
  }
  write_file_atomically(file, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace

PendingFigure render_figure_async(const Figure& figure, const std::filesystem::path& stem) {
  // PLplot keeps its state in globals: one figure at a time; the PNG's deflate, the costly half, runs on its own
  // thread while the SVG (and the caller's next figures) are drawn.
  static std::mutex mutex;
  const auto png = std::filesystem::path(stem.string() + ".png");
  PendingFigure pending;
  {
    const std::lock_guard lock(mutex);
    cv::Mat rgb = draw_to_memory(figure, png);
    pending.png_ = std::async(std::launch::async, [rgb = std::move(rgb), png] { write_png_file(rgb, png); });
    render_to(figure, "svgcairo", stem.string() + ".svg");
  }
  return pending;
}

void PendingFigure::wait() {
  if (png_.valid()) png_.get();
}

PendingFigure::~PendingFigure() {
  if (png_.valid()) png_.wait();  // an error not asked for by wait() has nowhere to go
}

void render_figure(const Figure& figure, const std::filesystem::path& stem) {
  render_figure_async(figure, stem).wait();
}

}  // namespace vprbench::report::plots
