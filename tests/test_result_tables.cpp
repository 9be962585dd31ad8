// Result tables (eval/result_table) and the paper's published values (eval/published_results), checked
// cell by cell against the numbers printed in reference/co-ral-paper.tex.
#include <gtest/gtest.h>

#include <cmath>

#include "eval/published_results.hpp"
#include "eval/result_table.hpp"

namespace coral::eval {
namespace {

// Cells read from the .tex (\label{tab:result}, tab:ablation1, tab:ablation2), a few per table.
struct PaperCell {
  std::string_view table, sequence, variant, metric;
  double value;
};
const PaperCell kPaperCells[] = {
    {kPaperResultTable, "Stair", "Ours", "ATE_t", 1.562},
    {kPaperResultTable, "Stair", "EKF-RIO", "ATE_r", 4.452},
    {kPaperResultTable, "Under", "Leg", "ATE_r", 1.583},
    {kPaperResultTable, "Narrow", "Radar", "RTE_r", 2.844},
    {kPaperResultTable, "Trail", "EKF-RIO", "ATE_t", 10.600},
    {kPaperResultTable, "Garage", "Mono", "RTE_t", 5.065},
    {kPaperResultTable, "Building", "Ours", "ATE_z", 1.167},
    {kPaperResultTable, "Building", "EKF-RIO", "RTE_r", 20.253},
    {kPaperRadarAblationTable, "Stair", "single/4-DoF", "ATE_z", 3.306},
    {kPaperRadarAblationTable, "Trail", "decoupled/6-DoF", "ATE_z", 3.684},
    {kPaperRadarAblationTable, "Building", "decoupled/4-DoF", "ATE_z", 2.679},
    {kPaperContactAblationTable, "Stair", "point", "ATE_t", 12.998},
    {kPaperContactAblationTable, "Under", "point", "ATE_z", 0.671},
    {kPaperContactAblationTable, "Building", "point", "ATE_t", 27.094},
};

TEST(PublishedResults, CellsMatchThePaper) {
  for (const PaperCell& c : kPaperCells)
    EXPECT_EQ(publishedValue(c.table, c.sequence, c.variant, c.metric), c.value)
        << c.table << " " << c.sequence << " " << c.variant << " " << c.metric;
  // Cells the paper does not have.
  EXPECT_FALSE(publishedValue(kPaperResultTable, "Stair", "LiDAR", "ATE_t"));
  EXPECT_FALSE(publishedValue(kPaperContactAblationTable, "Stair", "point", "RTE_t"));
}

TEST(PublishedResults, TablesIIIAndIVAgreeWithTableII) {
  // The captions say: Table III's first and fourth columns are Mono and Radar of Table II, Table IV's
  // second column is Leg. A transcription slip in any of the three would show here.
  for (std::string_view s : kPaperSequences) {
    SCOPED_TRACE(std::string(s));
    EXPECT_EQ(publishedValue(kPaperRadarAblationTable, s, "single/6-DoF", "ATE_z"),
              publishedValue(kPaperResultTable, s, "Mono", "ATE_z"));
    EXPECT_EQ(publishedValue(kPaperRadarAblationTable, s, "decoupled/4-DoF", "ATE_z"),
              publishedValue(kPaperResultTable, s, "Radar", "ATE_z"));
    for (std::string_view metric : {"ATE_t", "ATE_z"})
      EXPECT_EQ(publishedValue(kPaperContactAblationTable, s, "rolling", metric),
                publishedValue(kPaperResultTable, s, "Leg", metric));
  }
  EXPECT_EQ(publishedValues().size(), 6u * 5u * 5u + 6u * 4u + 6u * 2u * 2u);
}

TEST(ResultTable, CellOverSeedsIsTheMeanAndSampleStandardDeviation) {
  const MetricCell c = cellOverSeeds({1.0, 2.0, 3.0, 6.0}, 2.5);
  EXPECT_DOUBLE_EQ(c.value, 3.0);
  ASSERT_TRUE(c.spread);
  EXPECT_DOUBLE_EQ(*c.spread, std::sqrt(14.0 / 3.0));
  EXPECT_EQ(c.paper, 2.5);
  const MetricCell one = cellOverSeeds({1.5});
  EXPECT_DOUBLE_EQ(one.value, 1.5);
  EXPECT_FALSE(one.spread);
  // A failed run (NaN) is left out; none left gives NaN.
  EXPECT_DOUBLE_EQ(cellOverSeeds({2.0, NAN, 4.0}).value, 3.0);
  EXPECT_TRUE(std::isnan(cellOverSeeds({NAN}).value));
}

ResultTable sample() {
  ResultTable t;
  t.caption = "Stair, 3 seeds";
  t.label = "tab:stair";
  t.row_header = "method";
  t.columns = {"ATE_t", "ATE_z"};
  t.addRow("Ours", {MetricCell{1.23456, 0.1, 1.562, {}}, MetricCell{0.5, std::nullopt, std::nullopt, {}}});
  t.addRow("a, b", {std::nullopt, MetricCell{0.25, std::nullopt, 0.717, {}}});
  return t;
}

TEST(ResultTable, MarkdownCsvAndLatexCarryEveryCell) {
  const ResultTable t = sample();
  EXPECT_EQ(toMarkdown(t),
            "**Stair, 3 seeds**\n\n"
            "| method | ATE_t | ATE_z |\n"
            "| --- | ---: | ---: |\n"
            "| Ours | 1.235 ± 0.100 (paper 1.562) | 0.500 |\n"
            "| a, b |  | 0.250 (paper 0.717) |\n");
  EXPECT_EQ(toCsv(t),
            "row,column,value,spread,paper,note\n"
            "Ours,ATE_t,1.23456,0.1,1.562,\n"
            "Ours,ATE_z,0.5,,,\n"
            "\"a, b\",ATE_z,0.25,,0.717,\n");
  EXPECT_EQ(toLatex(t),
            "\\begin{table}[t]\n\\centering\n\\caption{Stair, 3 seeds}\n\\label{tab:stair}\n"
            "\\begin{tabular}{l|cc}\n\\toprule\n"
            "method & ATE$_{t}$ & ATE$_{z}$ \\\\ \\midrule\n"
            "Ours & $1.235 \\pm 0.100$ (1.562) & $0.500$ \\\\\n"
            "a, b &  & $0.250$ (0.717) \\\\\n"
            "\\bottomrule\n\\end{tabular}\n\\end{table}\n");
}

TEST(ResultTable, RowsMustFitTheColumnsAndNamesAreEscaped) {
  ResultTable t = sample();
  EXPECT_THROW(t.addRow("short", {MetricCell{}}), std::invalid_argument);
  t.addRow("50% & more_x_y", {MetricCell{1.0, std::nullopt, std::nullopt, {}}, std::nullopt});
  const std::string latex = toLatex(t);
  EXPECT_NE(latex.find("50\\% \\& more\\_x\\_y"), std::string::npos);
  EXPECT_NE(toMarkdown(t).find("| 50% & more_x_y | 1.000 |"), std::string::npos);
}

TEST(PublishedResults, PublishedTablesRenderInThePaperLayout) {
  const ResultTable t2 = publishedTable(kPaperResultTable);
  EXPECT_EQ(t2.columns, (std::vector<std::string>{"EKF-RIO", "Mono", "Leg", "Radar", "Ours"}));
  ASSERT_EQ(t2.rows.size(), 30u);
  EXPECT_EQ(t2.rows[0].name, "Stair / ATE_t");
  EXPECT_DOUBLE_EQ(t2.rows[0].cells[4]->value, 1.562);
  EXPECT_EQ(publishedTable(kPaperRadarAblationTable).rows.size(), 6u);
  EXPECT_EQ(publishedTable(kPaperContactAblationTable).rows.size(), 12u);
  EXPECT_NE(toMarkdown(publishedTable(kPaperContactAblationTable)).find("| Building / ATE_t | 27.094 | 5.215 |"),
            std::string::npos);
  EXPECT_THROW(publishedTable("tab:dataset"), std::invalid_argument);
}

}  // namespace
}  // namespace coral::eval
