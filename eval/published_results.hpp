#pragma once
// The paper's published numbers (Jung, Yang, Kim: Co-RaL), transcribed from reference/co-ral-paper.tex,
// so every table this project makes can put its own result next to the paper's:
//   "tab:result"    Table II:  methods EKF-RIO, Mono, Leg, Radar, Ours x sequences x ATE_t (m), ATE_r (deg),
//                              RTE_t (m), RTE_r (deg), ATE_z (m)
//   "tab:ablation1" Table III: ATE_z (m) for RANSAC single/decoupled x optimisation 6-DoF/4-DoF
//   "tab:ablation2" Table IV:  ATE_t and ATE_z (m) of Leg without ("point") and with ("rolling") contact
// Names are the paper's; the project's method names map as EKF-RIO = ekf-rio, Mono = mono, Leg = leg,
// Radar = radar, Ours = coral.
#include <array>
#include <optional>
#include <string_view>
#include <vector>

#include "eval/result_table.hpp"

namespace coral::eval {

inline constexpr std::string_view kPaperResultTable = "tab:result";
inline constexpr std::string_view kPaperRadarAblationTable = "tab:ablation1";
inline constexpr std::string_view kPaperContactAblationTable = "tab:ablation2";

// The six sequences of paper Table I, in the paper's order.
inline constexpr std::array<std::string_view, 6> kPaperSequences = {"Stair", "Under", "Narrow",
                                                                    "Trail", "Garage", "Building"};
inline constexpr std::array<std::string_view, 5> kPaperMethods = {"EKF-RIO", "Mono", "Leg", "Radar", "Ours"};
inline constexpr std::array<std::string_view, 5> kPaperMetrics = {"ATE_t", "ATE_r", "RTE_t", "RTE_r", "ATE_z"};
// Table III's columns: RANSAC (single = w/o z-axis outlier reduction, decoupled = with) / optimisation.
inline constexpr std::array<std::string_view, 4> kPaperRadarAblationVariants = {"single/6-DoF", "single/4-DoF",
                                                                               "decoupled/6-DoF", "decoupled/4-DoF"};
// Table IV's columns: w/o and with rolling contact.
inline constexpr std::array<std::string_view, 2> kPaperContactAblationVariants = {"point", "rolling"};

struct PublishedValue {
  std::string_view table;     // one of the labels above
  std::string_view sequence;  // kPaperSequences
  std::string_view variant;   // method (Table II) or ablation variant (Tables III, IV)
  std::string_view metric;    // kPaperMetrics
  double value;               // m or deg, as printed
};

// Every published cell of Tables II-IV.
const std::vector<PublishedValue>& publishedValues();

// The published value of one cell, or nullopt when the paper has none.
std::optional<double> publishedValue(std::string_view table, std::string_view sequence, std::string_view variant,
                                     std::string_view metric);

// A published table as a ResultTable: rows "Sequence / metric", columns the variants, cells the printed
// values (as value). Throws std::invalid_argument for an unknown label.
ResultTable publishedTable(std::string_view table);

}  // namespace coral::eval
