#include "eval/published_results.hpp"

#include <stdexcept>
#include <string>

namespace coral::eval {
namespace {

// Table II (\label{tab:result}): per sequence and metric, the columns EKF-RIO, Mono, Leg, Radar, Ours.
struct ResultRowData {
  std::string_view sequence, metric;
  std::array<double, 5> values;
};
constexpr ResultRowData kTableII[] = {
    {"Stair", "ATE_t", {6.117, 6.233, 2.024, 3.368, 1.562}},
    {"Stair", "ATE_r", {4.452, 8.672, 3.104, 3.038, 3.022}},
    {"Stair", "RTE_t", {7.110, 7.473, 4.167, 5.037, 2.823}},
    {"Stair", "RTE_r", {5.140, 5.214, 2.668, 2.668, 2.664}},
    {"Stair", "ATE_z", {5.514, 3.572, 0.804, 1.302, 0.717}},
    {"Under", "ATE_t", {8.945, 2.343, 2.470, 2.903, 1.685}},
    {"Under", "ATE_r", {6.972, 6.480, 1.583, 1.635, 1.804}},
    {"Under", "RTE_t", {9.842, 4.201, 3.478, 3.975, 2.417}},
    {"Under", "RTE_r", {7.370, 2.814, 1.801, 1.801, 1.791}},
    {"Under", "ATE_z", {8.336, 1.810, 2.010, 1.802, 0.666}},
    {"Narrow", "ATE_t", {2.503, 2.884, 1.485, 0.929, 0.757}},
    {"Narrow", "ATE_r", {7.585, 6.804, 2.962, 2.708, 2.745}},
    {"Narrow", "RTE_t", {3.950, 3.720, 2.483, 1.799, 1.340}},
    {"Narrow", "RTE_r", {7.941, 3.873, 2.844, 2.844, 2.845}},
    {"Narrow", "ATE_z", {1.264, 2.765, 0.928, 0.339, 0.211}},
    {"Trail", "ATE_t", {10.600, 6.854, 1.943, 6.374, 2.586}},
    {"Trail", "ATE_r", {14.891, 8.167, 2.482, 2.537, 2.485}},
    {"Trail", "RTE_t", {11.757, 9.281, 3.402, 9.665, 4.095}},
    {"Trail", "RTE_r", {16.184, 4.749, 3.044, 3.044, 3.039}},
    {"Trail", "ATE_z", {2.333, 6.314, 0.688, 2.499, 1.068}},
    {"Garage", "ATE_t", {2.519, 3.759, 1.305, 3.108, 1.494}},
    {"Garage", "ATE_r", {5.201, 6.454, 3.968, 3.961, 4.018}},
    {"Garage", "RTE_t", {2.484, 5.065, 2.217, 4.704, 2.137}},
    {"Garage", "RTE_r", {4.940, 3.920, 2.572, 2.572, 2.569}},
    {"Garage", "ATE_z", {1.850, 3.006, 0.575, 0.946, 0.695}},
    {"Building", "ATE_t", {13.205, 7.766, 5.215, 5.645, 4.922}},
    {"Building", "ATE_r", {16.462, 10.737, 8.716, 8.596, 8.781}},
    {"Building", "RTE_t", {15.361, 7.832, 6.148, 7.005, 5.176}},
    {"Building", "RTE_r", {20.253, 10.687, 10.516, 10.516, 10.510}},
    {"Building", "ATE_z", {7.946, 3.944, 2.418, 2.679, 1.167}},
};

// Table III (\label{tab:ablation1}): ATE_z per sequence, columns single/6-DoF, single/4-DoF,
// decoupled/6-DoF, decoupled/4-DoF (the first and last equal Mono and Radar of Table II).
struct RadarAblationRowData {
  std::string_view sequence;
  std::array<double, 4> values;
};
constexpr RadarAblationRowData kTableIII[] = {
    {"Stair", {3.572, 3.306, 2.384, 1.302}},  {"Under", {1.810, 2.030, 1.559, 1.802}},
    {"Narrow", {2.765, 2.293, 1.375, 0.339}}, {"Trail", {6.314, 6.271, 3.684, 2.499}},
    {"Garage", {3.006, 2.313, 1.520, 0.946}}, {"Building", {3.944, 4.229, 3.063, 2.679}},
};

// Table IV (\label{tab:ablation2}): per sequence and metric, columns w/o ("point") and with ("rolling")
// rolling contact (the latter equals Leg of Table II).
struct ContactAblationRowData {
  std::string_view sequence, metric;
  std::array<double, 2> values;
};
constexpr ContactAblationRowData kTableIV[] = {
    {"Stair", "ATE_t", {12.998, 2.024}}, {"Stair", "ATE_z", {1.610, 0.804}},
    {"Under", "ATE_t", {3.261, 2.470}},  {"Under", "ATE_z", {0.671, 2.010}},
    {"Narrow", "ATE_t", {5.953, 1.485}}, {"Narrow", "ATE_z", {0.368, 0.928}},
    {"Trail", "ATE_t", {2.378, 1.943}},  {"Trail", "ATE_z", {0.611, 0.688}},
    {"Garage", "ATE_t", {3.541, 1.305}}, {"Garage", "ATE_z", {1.094, 0.575}},
    {"Building", "ATE_t", {27.094, 5.215}}, {"Building", "ATE_z", {0.544, 2.418}},
};

std::vector<PublishedValue> collect() {
  std::vector<PublishedValue> all;
  for (const ResultRowData& r : kTableII)
    for (std::size_t c = 0; c < kPaperMethods.size(); ++c)
      all.push_back({kPaperResultTable, r.sequence, kPaperMethods[c], r.metric, r.values[c]});
  for (const RadarAblationRowData& r : kTableIII)
    for (std::size_t c = 0; c < kPaperRadarAblationVariants.size(); ++c)
      all.push_back({kPaperRadarAblationTable, r.sequence, kPaperRadarAblationVariants[c], "ATE_z", r.values[c]});
  for (const ContactAblationRowData& r : kTableIV)
    for (std::size_t c = 0; c < kPaperContactAblationVariants.size(); ++c)
      all.push_back({kPaperContactAblationTable, r.sequence, kPaperContactAblationVariants[c], r.metric, r.values[c]});
  return all;
}

}  // namespace

const std::vector<PublishedValue>& publishedValues() {
  static const std::vector<PublishedValue> all = collect();
  return all;
}

std::optional<double> publishedValue(std::string_view table, std::string_view sequence, std::string_view variant,
                                     std::string_view metric) {
  for (const PublishedValue& v : publishedValues())
    if (v.table == table && v.sequence == sequence && v.variant == variant && v.metric == metric) return v.value;
  return std::nullopt;
}

ResultTable publishedTable(std::string_view table) {
  ResultTable t;
  t.label = std::string(table);
  t.row_header = "sequence / metric";
  std::vector<std::string_view> variants;
  if (table == kPaperResultTable) {
    t.caption = "Paper Table II: ATE and RTE per method and sequence (m, deg)";
    variants.assign(kPaperMethods.begin(), kPaperMethods.end());
  } else if (table == kPaperRadarAblationTable) {
    t.caption = "Paper Table III: ATE_z (m) per RANSAC and optimisation";
    variants.assign(kPaperRadarAblationVariants.begin(), kPaperRadarAblationVariants.end());
  } else if (table == kPaperContactAblationTable) {
    t.caption = "Paper Table IV: Leg without and with rolling contact (m)";
    variants.assign(kPaperContactAblationVariants.begin(), kPaperContactAblationVariants.end());
  } else {
    throw std::invalid_argument("unknown published table '" + std::string(table) + "' (expected " +
                                std::string(kPaperResultTable) + ", " + std::string(kPaperRadarAblationTable) +
                                " or " + std::string(kPaperContactAblationTable) + ")");
  }
  for (std::string_view v : variants) t.columns.emplace_back(v);
  for (std::string_view sequence : kPaperSequences)
    for (std::string_view metric : kPaperMetrics) {
      std::vector<std::optional<MetricCell>> cells;
      bool any = false;
      for (std::string_view v : variants) {
        const std::optional<double> p = publishedValue(table, sequence, v, metric);
        any = any || p.has_value();
        cells.push_back(p ? std::optional<MetricCell>(MetricCell{*p, std::nullopt, std::nullopt, {}}) : std::nullopt);
      }
      if (any) t.addRow(std::string(sequence) + " / " + std::string(metric), std::move(cells));
    }
  return t;
}

}  // namespace coral::eval
