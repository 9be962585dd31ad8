#include "experiments/ablation.hpp"

#include <cmath>
#include <cstdio>
#include <map>

#include "eval/published_results.hpp"

namespace coral::experiments {

const std::vector<std::string>& ablationVariants() {
  static const std::vector<std::string> variants = {"ekf-rio", "mono", "leg", "radar", "coral",
                                                    "radar-single", "radar-6dof", "leg-point"};
  return variants;
}

std::string paperSequence(const std::string& scenario) {
  auto lower = [](std::string_view text) {
    std::string out(text);
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
  };
  for (std::string_view s : eval::kPaperSequences)
    if (lower(scenario) == lower(s)) return std::string(s);
  return "";
}

namespace {

using Metric = double VariantScore::*;

std::string label(const ScenarioScores& s) {
  const std::string paper = paperSequence(s.scenario);
  return paper.empty() ? s.scenario : paper;
}

std::optional<eval::MetricCell> cell(const ScenarioScores& s, const std::string& variant, Metric metric,
                                     std::string_view table, std::string_view paper_variant, std::string_view paper_metric) {
  const MeanSpread ms = overSeeds(s.scores, variant, metric);
  if (ms.n == 0) return std::nullopt;
  const std::string sequence = paperSequence(s.scenario);
  std::optional<double> paper;
  if (!sequence.empty()) paper = eval::publishedValue(table, sequence, paper_variant, paper_metric);
  return eval::MetricCell{ms.mean, ms.spread, paper};
}

double mean(const ScenarioScores& s, const std::string& variant, Metric metric) {
  return overSeeds(s.scores, variant, metric).mean;  // NaN when not measured
}

std::string fmt(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.3f", v);
  return text;
}

void compareLower(std::vector<Claim>& claims, const ScenarioScores& s, const std::string& statement,
                  const std::string& better, const std::string& worse, Metric metric, const std::string& metric_name) {
  const double a = mean(s, better, metric), b = mean(s, worse, metric);
  if (!std::isfinite(a) || !std::isfinite(b)) return;
  claims.push_back({statement, s.scenario, a < b,
                    metric_name + ": " + better + " " + fmt(a) + " vs " + worse + " " + fmt(b)});
}

}  // namespace

Ablation ablate(const std::vector<ScenarioScores>& scenarios) {
  Ablation out;
  const std::array<Metric, 5> metrics = {&VariantScore::ate_t, &VariantScore::ate_r, &VariantScore::rte_t,
                                         &VariantScore::rte_r, &VariantScore::ate_z};
  const std::array<std::string, 5> methods = {"ekf-rio", "mono", "leg", "radar", "coral"};

  out.table2.caption = "Table II: trajectory errors per method (m, deg), mean over seeds, paper's value in brackets";
  out.table2.label = "tab:result";
  out.table2.row_header = "sequence / metric";
  for (std::string_view m : eval::kPaperMethods) out.table2.columns.emplace_back(m);
  out.table3.caption = "Table III: ATE_z (m) of the radar factor alone per RANSAC and optimisation";
  out.table3.label = "tab:ablation1";
  out.table3.row_header = "sequence";
  for (std::string_view v : eval::kPaperRadarAblationVariants) out.table3.columns.emplace_back(v);
  out.table4.caption = "Table IV: Leg without and with rolling contact (m)";
  out.table4.label = "tab:ablation2";
  out.table4.row_header = "sequence / metric";
  for (std::string_view v : eval::kPaperContactAblationVariants) out.table4.columns.emplace_back(v);

  for (const ScenarioScores& s : scenarios) {
    for (std::size_t k = 0; k < metrics.size(); ++k) {
      std::vector<std::optional<eval::MetricCell>> cells;
      for (std::size_t m = 0; m < methods.size(); ++m)
        cells.push_back(cell(s, methods[m], metrics[k], eval::kPaperResultTable, eval::kPaperMethods[m],
                             eval::kPaperMetrics[k]));
      out.table2.addRow(label(s) + " / " + std::string(eval::kPaperMetrics[k]), std::move(cells));
    }
    const std::array<std::string, 4> radar_variants = {"mono", "radar-single", "radar-6dof", "radar"};
    std::vector<std::optional<eval::MetricCell>> row3;
    for (std::size_t v = 0; v < radar_variants.size(); ++v)
      row3.push_back(cell(s, radar_variants[v], &VariantScore::ate_z, eval::kPaperRadarAblationTable,
                          eval::kPaperRadarAblationVariants[v], "ATE_z"));
    out.table3.addRow(label(s), std::move(row3));
    for (const auto& [metric, name] : {std::pair{&VariantScore::ate_t, "ATE_t"}, std::pair{&VariantScore::ate_z, "ATE_z"}}) {
      out.table4.addRow(label(s) + " / " + name,
                        {cell(s, "leg-point", metric, eval::kPaperContactAblationTable, "point", name),
                         cell(s, "leg", metric, eval::kPaperContactAblationTable, "rolling", name)});
    }

    // The paper's claims (§V-C to §V-F), each on this scenario's means.
    compareLower(out.claims, s, "decoupled RANSAC gives lower ATE_z than single RANSAC (4-DoF)", "radar",
                 "radar-single", &VariantScore::ate_z, "ATE_z");
    compareLower(out.claims, s, "decoupled RANSAC gives lower ATE_z than single RANSAC (6-DoF)", "radar-6dof", "mono",
                 &VariantScore::ate_z, "ATE_z");
    compareLower(out.claims, s, "4-DoF gives lower ATE_z than 6-DoF with decoupled RANSAC", "radar", "radar-6dof",
                 &VariantScore::ate_z, "ATE_z");
    compareLower(out.claims, s, "rolling contact gives lower ATE_t than point contact", "leg", "leg-point",
                 &VariantScore::ate_t, "ATE_t");
    const double coral = mean(s, "coral", &VariantScore::ate_t), leg = mean(s, "leg", &VariantScore::ate_t),
                 radar = mean(s, "radar", &VariantScore::ate_t);
    if (std::isfinite(coral) && std::isfinite(leg) && std::isfinite(radar)) {
      out.claims.push_back({"coral is no worse than the better of leg and radar in ATE_t", s.scenario,
                            coral <= std::min(leg, radar),
                            "ATE_t: coral " + fmt(coral) + ", leg " + fmt(leg) + ", radar " + fmt(radar)});
      // Stress: one sensor drifts (its ATE_t at least twice the other's); coral stays with the other, i.e.
      // within a quarter of the gap between them.
      const bool occlusion = s.scenario.find("occlusion") != std::string::npos;
      const bool slip = s.scenario.find("ice") != std::string::npos || s.scenario.find("slip") != std::string::npos;
      if (occlusion)
        out.claims.push_back({"under radar occlusion coral stays close to leg while radar drifts", s.scenario,
                              radar >= 2.0 * leg && coral <= leg + 0.25 * (radar - leg),
                              "ATE_t: radar " + fmt(radar) + " (drifts if >= 2x leg), coral " + fmt(coral) +
                                  " (close if <= leg + 1/4 of the gap), leg " + fmt(leg)});
      if (slip)
        out.claims.push_back({"under foot slip coral stays close to radar while leg drifts", s.scenario,
                              leg >= 2.0 * radar && coral <= radar + 0.25 * (leg - radar),
                              "ATE_t: leg " + fmt(leg) + " (drifts if >= 2x radar), coral " + fmt(coral) +
                                  " (close if <= radar + 1/4 of the gap), radar " + fmt(radar)});
    }
  }
  return out;
}

std::string claimsMarkdown(const std::vector<Claim>& claims) {
  std::map<std::string, std::pair<int, int>> totals;  // statement -> (holds, checked)
  std::vector<std::string> order;
  std::string md;
  for (const Claim& c : claims) {
    if (!totals.count(c.statement)) order.push_back(c.statement);
    auto& [holds, checked] = totals[c.statement];
    holds += c.holds ? 1 : 0;
    ++checked;
  }
  for (const std::string& statement : order) {
    const auto [holds, checked] = totals[statement];
    md += "- **" + statement + "**: holds on " + std::to_string(holds) + " of " + std::to_string(checked) + "\n";
    for (const Claim& c : claims)
      if (c.statement == statement)
        md += "  - " + c.scenario + ": " + (c.holds ? "yes" : "NO") + " (" + c.evidence + ")\n";
  }
  return md;
}

}  // namespace coral::experiments
