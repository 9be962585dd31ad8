#pragma once
// `coral ablate`'s tables and the paper's claims, from the scores of many `coral run`s:
//   Table II   EKF-RIO, Mono, Leg, Radar, Ours x ATE_t, ATE_r, RTE_t, RTE_r, ATE_z per sequence
//   Table III  ATE_z for RANSAC single/decoupled x 6-DoF/4-DoF (the radar factor alone, as the paper)
//   Table IV   ATE_t and ATE_z of Leg without and with rolling contact
// each cell the mean (and standard deviation) over seeds, beside the paper's published value where the
// scenario is one of its six sequences; and every claim of the paper checked on them, with the numbers.
#include <string>
#include <vector>

#include "eval/result_table.hpp"
#include "experiments/scenario_run.hpp"

namespace coral::experiments {

// The variants the three tables need: the five methods, radar-single (single/4-DoF), radar-6dof
// (decoupled/6-DoF) and leg-point (Leg without rolling contact).
const std::vector<std::string>& ablationVariants();

// The paper's name of a scenario in any case ("stair", "Stair" -> "Stair"), or "" when it is none of the six.
std::string paperSequence(const std::string& scenario);

struct ScenarioScores {
  std::string scenario;
  std::vector<VariantScore> scores;  // all seeds, all variants
};

struct Claim {
  std::string statement;
  std::string scenario;
  bool holds = false;
  std::string evidence;  // the numbers compared
};

struct Ablation {
  eval::ResultTable table2, table3, table4;
  std::vector<Claim> claims;
};

Ablation ablate(const std::vector<ScenarioScores>& scenarios);

// The claims as a Markdown list, and one line of totals per statement.
std::string claimsMarkdown(const std::vector<Claim>& claims);

}  // namespace coral::experiments
