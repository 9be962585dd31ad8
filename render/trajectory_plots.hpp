#pragma once
// Trajectory plots of a run, drawn by gnuplot (Debian's gnuplot-nox) as PNG and SVG, for `coral plot` and
// the Markdown reports of `coral run` / `coral ablate`:
//   <stem>_top.{png,svg}    top-down view, x against y (equal scales), like the paper's Fig. 3
//   <stem>_side.{png,svg}   side view, z against the distance travelled along the ground truth
//   <stem>.{png,svg}        (plotErrorOverTime) a per-method error series against time, e.g. ATE
// Colours are fixed per method (method_style.hpp). Trajectories are plotted as given: align them first.
#include <string>
#include <vector>

#include "messages/messages.hpp"
#include "render/run_recording.hpp"

namespace coral::render {

struct PlotOptions {
  int width = 900, height = 700;  // px of the PNG; the SVG has the same size in its own units
  std::string title;              // e.g. the run's or scenario's name; empty: none
  // Series longer than this are thinned evenly (a 300 s ground truth at 1 kHz has 300 000 poses; a few
  // thousand points draw the same curve and keep the SVG small).
  std::size_t max_points = 4000;
};

// One method's error over time (t in s, value in the unit the plot's label names).
struct ErrorSeries {
  std::string method;
  std::vector<double> t, value;
};

// Writes <stem>_top and <stem>_side (PNG and SVG) and returns the paths written. `legend_note` heads the
// legend (e.g. "estimates aligned at first pose"). Throws std::invalid_argument on an
// empty ground truth or estimate, std::runtime_error when gnuplot fails (with its message).
std::vector<std::string> plotTrajectories(const std::string& stem, const std::vector<msg::PoseStamped>& ground_truth,
                                          const std::vector<NamedTrajectory>& estimates,
                                          const std::string& legend_note, const PlotOptions& options = {});

// Writes <stem>.png and <stem>.svg: every series against time, labelled `y_label`. Returns the paths.
// Throws std::invalid_argument on no series, an empty one, or t and value of different lengths.
std::vector<std::string> plotErrorOverTime(const std::string& stem, const std::vector<ErrorSeries>& series,
                                           const std::string& y_label, const PlotOptions& options = {});

// ||p_truth(t) - p_estimate(t)|| (m) at each pose of an (aligned) estimate, the truth interpolated at t.
ErrorSeries positionErrorOverTime(const NamedTrajectory& estimate, const std::vector<msg::PoseStamped>& ground_truth);

}  // namespace coral::render
