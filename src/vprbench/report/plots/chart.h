#pragma once
// A small description of a line chart (one or more panels sharing one legend) and its rendering with PLplot's
// cairo devices to PNG and SVG. The figures of the report are built as data here and drawn by one renderer,
// so every figure gets the same fonts, palette and layout.
#include <filesystem>
#include <future>
#include <optional>
#include <string>
#include <vector>

namespace vprbench::report::plots {

enum class LineStyle { kSolid, kDashed, kDotted };

struct Series {
  std::string label;         // legend text; empty = not in the legend
  std::vector<double> x, y;  // non-finite points are dropped (and on a log axis, points <= 0)
  int colour = 0;            // palette index (plots/palette.h); kBlack/kGrey for reference lines
  LineStyle style = LineStyle::kSolid;
  bool markers = false;  // a dot at every point (sparse data: RecallRate@N, histograms)
  bool line = true;
  // The glyph drawn at each point when `markers` is set, in the plot and in the legend (empty = a bullet), and
  // its size relative to the text: a larger, distinct glyph marks single points (an invariance limit).
  std::string marker = {};
  double marker_scale = 1;
  // Drawn against the panel's second y axis (Panel::y2, on the right) instead of its y axis.
  bool secondary = false;
  // Text beside each point (matched by index; empty strings and a short list leave points unlabelled).
  std::vector<std::string> point_labels = {};
};

struct Axis {
  std::string label;               // with units, e.g. "Recall" or "Platform speed V (m/s)"
  std::optional<double> min, max;  // empty = from the data
  bool log = false;                // base-10 axis
};

struct Panel {
  std::string title;
  Axis x, y;
  std::optional<Axis> y2;  // a second y axis on the right, for the series marked `secondary`
  std::vector<Series> series;
};

struct Figure {
  std::string title;
  std::vector<Panel> panels;
  int columns = 1;  // panels are laid out row by row
  int width_px = 1200, height_px = 720;
  // The legend lists the series of the first panel (a multi-panel figure shows the same series in each).
  bool legend = true;
};

// Writes `<stem>.png` and `<stem>.svg` (each through a temporary name, then renamed into place).
// Throws vprbench::Error when the cairo devices are missing or a file cannot be written.
void render_figure(const Figure& figure, const std::filesystem::path& stem);

// A figure whose PNG file is still being written (deflated on a thread of its own).
class PendingFigure {
 public:
  PendingFigure() = default;
  PendingFigure(PendingFigure&&) = default;
  PendingFigure& operator=(PendingFigure&&) = default;
  ~PendingFigure();  // waits for the file
  void wait();       // waits for the file; throws vprbench::Error when it could not be written

 private:
  friend PendingFigure render_figure_async(const Figure& figure, const std::filesystem::path& stem);
  std::future<void> png_;
};

// render_figure that returns once the figure is drawn and its SVG written: the PNG is finished by the time
// wait() returns. Drawing stays one figure at a time (PLplot keeps its state in globals), so a report draws its
// next figures while the earlier ones' PNG files are deflated.
PendingFigure render_figure_async(const Figure& figure, const std::filesystem::path& stem);

}  // namespace vprbench::report::plots
