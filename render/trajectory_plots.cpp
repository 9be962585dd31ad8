#include "render/trajectory_plots.hpp"

#include <charconv>
#include <stdexcept>

#include "render/method_style.hpp"
#include "render/pipe_process.hpp"
#include "render/trajectory_alignment.hpp"

namespace coral::render {
namespace {

// gnuplot single-quoted string: a quote is written twice.
std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\n' || c == '\r') continue;
    out += c;
    if (c == '\'') out += '\'';
  }
  return out + "'";
}

// The data block of series i: prefix + i (built by appending: GCC 12 misreads blockName('m', i) as
// an overlapping copy, its bug 105329).
std::string blockName(char prefix, std::size_t i) {
  std::string name(1, prefix);
  name += std::to_string(i);
  return name;
}

void number(std::string& out, double v) {
  char text[32];
  out.append(text, std::to_chars(text, text + sizeof(text), v).ptr);
}

// A named inline data block ($name << EOD ... EOD) of rows, thinned evenly to at most max_points.
template <typename Row>
void dataBlock(std::string& script, const std::string& name, std::size_t size, std::size_t max_points, Row row) {
  script += "$" + name + " << EOD\n";
  const std::size_t step = size > max_points ? (size + max_points - 1) / max_points : 1;
  for (std::size_t i = 0; i < size; i += step) row(i), script += '\n';
  if ((size - 1) % step != 0) row(size - 1), script += '\n';  // always the last point
  script += "EOD\n";
}

// Runs gnuplot on `setup` + `plot`, once into <stem>.png and once into <stem>.svg.
std::vector<std::string> draw(const std::string& stem, const std::string& setup, const std::string& plot,
                              const PlotOptions& o, const std::string& key_title = "") {
  const std::string size = std::to_string(o.width) + "," + std::to_string(o.height);
  std::string script = setup;
  if (!o.title.empty()) script += "set title " + quoted(o.title) + "\n";
  script += "set grid\nset key outside top center horizontal box opaque\n";
  if (!key_title.empty()) script += "set key title " + quoted(key_title) + "\n";
  script += "set terminal pngcairo noenhanced size " + size + " font 'Sans,11'\nset output " + quoted(stem + ".png") +
            "\n" + plot + "\n";
  script += "set terminal svg noenhanced size " + size + " font 'Sans,11' background '#ffffff'\nset output " +
            quoted(stem + ".svg") + "\nreplot\nunset output\nexit\n";
  PipeProcess gnuplot({"gnuplot"});
  gnuplot.write(script);
  gnuplot.finish();
  return {stem + ".png", stem + ".svg"};
}

std::string line(const std::string& block, const std::string& columns, const Colour& c, const std::string& title,
                 double width) {
  return "$" + block + " using " + columns + " with lines lw " + std::to_string(width) + " lc rgb '" + c.hex() +
         "' title " + quoted(title);
}

}  // namespace

std::vector<std::string> plotTrajectories(const std::string& stem, const std::vector<msg::PoseStamped>& ground_truth,
                                          const std::vector<NamedTrajectory>& estimates,
                                          const std::string& legend_note, const PlotOptions& options) {
  if (ground_truth.empty()) throw std::invalid_argument("plotTrajectories: the ground truth has no poses");
  for (const NamedTrajectory& e : estimates)
    if (e.poses.empty()) throw std::invalid_argument("plotTrajectories: estimate '" + e.name + "' has no poses");
  // Columns: x y z, distance travelled along the ground truth at that time.
  const std::vector<double> travelled = travelledDistance(ground_truth);
  std::vector<double> gt_t(ground_truth.size());
  for (std::size_t i = 0; i < gt_t.size(); ++i) gt_t[i] = ground_truth[i].t;
  auto distanceAt = [&](double t) {
    const std::size_t k = std::lower_bound(gt_t.begin(), gt_t.end(), t) - gt_t.begin();
    return travelled[std::min(k, travelled.size() - 1)];
  };
  std::string data;
  auto rows = [&](const std::string& name, const std::vector<msg::PoseStamped>& poses) {
    dataBlock(data, name, poses.size(), options.max_points, [&](std::size_t i) {
      const Eigen::Vector3d& p = poses[i].position;
      number(data, p.x()), data += ' ', number(data, p.y()), data += ' ', number(data, p.z()), data += ' ';
      number(data, distanceAt(poses[i].t));
    });
  };
  rows("truth", ground_truth);
  for (std::size_t i = 0; i < estimates.size(); ++i) rows(blockName('m', i), estimates[i].poses);
  auto curves = [&](const std::string& columns) {
    std::string plot = "plot " + line("truth", columns, kTruthPlotColour, "ground truth", 2.5);
    for (std::size_t i = 0; i < estimates.size(); ++i)
      plot += ", " + line(blockName('m', i), columns, methodColour(estimates[i].name, static_cast<int>(i)),
                          estimates[i].name, 1.8);
    return plot;
  };
  std::vector<std::string> written =
      draw(stem + "_top", data + "set size ratio -1\nset xlabel 'x (m)'\nset ylabel 'y (m)'\n", curves("1:2"), options, legend_note);
  for (const std::string& f :
       draw(stem + "_side", data + "set xlabel 'distance along the ground truth (m)'\nset ylabel 'z (m)'\n",
            curves("4:3"), options, legend_note))
    written.push_back(f);
  return written;
}

std::vector<std::string> plotErrorOverTime(const std::string& stem, const std::vector<ErrorSeries>& series,
                                           const std::string& y_label, const PlotOptions& options) {
  if (series.empty()) throw std::invalid_argument("plotErrorOverTime: no series to plot");
  std::string data, plot = "plot ";
  for (std::size_t i = 0; i < series.size(); ++i) {
    const ErrorSeries& s = series[i];
    if (s.t.empty() || s.t.size() != s.value.size())
      throw std::invalid_argument("plotErrorOverTime: series '" + s.method + "' is empty or its t and values differ in length");
    const std::string name = blockName('e', i);
    dataBlock(data, name, s.t.size(), options.max_points, [&](std::size_t k) {
      number(data, s.t[k]), data += ' ', number(data, s.value[k]);
    });
    if (i > 0) plot += ", ";
    plot += line(name, "1:2", methodColour(s.method, static_cast<int>(i)), s.method, 1.8);
  }
  return draw(stem, data + "set xlabel 'time (s)'\nset ylabel " + quoted(y_label) + "\nset yrange [0:*]\n", plot, options);
}

ErrorSeries positionErrorOverTime(const NamedTrajectory& estimate, const std::vector<msg::PoseStamped>& ground_truth) {
  ErrorSeries e{estimate.name, {}, {}};
  for (const msg::PoseStamped& p : estimate.poses) {
    e.t.push_back(p.t);
    e.value.push_back((poseAt(ground_truth, p.t).position - p.position).norm());
  }
  return e;
}

}  // namespace coral::render
