#include "eval/result_table.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "messages/csv.hpp"

namespace coral::eval {
namespace {

std::string fixed(double v, int decimals) {
  if (!std::isfinite(v)) return "n/a";
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", decimals, v);
  return buffer;
}

std::string markdownText(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|') out += '\\';
    out += c == '\n' ? ' ' : c;
  }
  return out;
}

std::string latexEscape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': case '%': case '$': case '#': case '_': case '{': case '}':
        out += '\\';
        out += c;
        break;
      case '~': out += "\\textasciitilde{}"; break;
      case '^': out += "\\textasciicircum{}"; break;
      case '\\': out += "\\textbackslash{}"; break;
      case '\n': out += ' '; break;
      default: out += c;
    }
  }
  return out;
}

// "ATE_t" -> "ATE$_{t}$" (the paper's notation); anything else escaped as text.
std::string latexName(const std::string& name) {
  const std::size_t u = name.find('_');
  if (u != std::string::npos && u > 0 && u + 1 < name.size() && name.find('_', u + 1) == std::string::npos) {
    bool plain = true;
    for (char c : name.substr(u + 1)) plain = plain && std::isalnum(static_cast<unsigned char>(c));
    if (plain) return latexEscape(name.substr(0, u)) + "$_{" + name.substr(u + 1) + "}$";
  }
  return latexEscape(name);
}

}  // namespace

MetricCell cellOverSeeds(const std::vector<double>& values, std::optional<double> paper) {
  MetricCell cell;
  cell.paper = paper;
  std::vector<double> finite;
  for (double v : values)
    if (std::isfinite(v)) finite.push_back(v);
  if (finite.empty()) return cell;
  double sum = 0.0;
  for (double v : finite) sum += v;
  const double n = static_cast<double>(finite.size());
  cell.value = sum / n;
  if (finite.size() >= 2) {
    double sq = 0.0;
    for (double v : finite) sq += (v - cell.value) * (v - cell.value);
    cell.spread = std::sqrt(sq / (n - 1.0));
  }
  return cell;
}

void ResultTable::addRow(std::string name, std::vector<std::optional<MetricCell>> cells,
                         std::vector<std::string> row_keys) {
  if (cells.size() != columns.size())
    throw std::invalid_argument("row '" + name + "' has " + std::to_string(cells.size()) + " cells for " +
                                std::to_string(columns.size()) + " columns");
  if (row_keys.size() != keys.size())
    throw std::invalid_argument("row '" + name + "' has " + std::to_string(row_keys.size()) + " keys for " +
                                std::to_string(keys.size()) + " key columns");
  rows.push_back({std::move(name), std::move(cells), std::move(row_keys)});
}

std::string toMarkdown(const ResultTable& table) {
  std::string s;
  if (!table.caption.empty()) s += "**" + markdownText(table.caption) + "**\n\n";
  s += "| " + markdownText(table.row_header) + " |";
  for (const std::string& k : table.keys) {
    s += ' ';
    s += markdownText(k);
    s += " |";
  }
  for (const std::string& c : table.columns) {
    s += ' ';
    s += markdownText(c);
    s += " |";
  }
  s += "\n| --- |";
  for (std::size_t i = 0; i < table.keys.size(); ++i) s += " --- |";
  for (std::size_t i = 0; i < table.columns.size(); ++i) s += " ---: |";
  s += '\n';
  for (const ResultRow& row : table.rows) {
    s += "| " + markdownText(row.name) + " |";
    for (const std::string& k : row.keys) {
      s += ' ';
      s += markdownText(k);
      s += " |";
    }
    for (const std::optional<MetricCell>& cell : row.cells) {
      s += ' ';
      if (cell) {
        s += fixed(cell->value, table.decimals);
        if (cell->spread) s += " ± " + fixed(*cell->spread, table.decimals);
        if (cell->paper) s += " (paper " + fixed(*cell->paper, table.decimals) + ")";
        if (!cell->note.empty()) s += " [" + markdownText(cell->note) + "]";
      }
      s += " |";
    }
    s += '\n';
  }
  return s;
}

std::string toCsv(const ResultTable& table) {
  std::string s = "row,";
  for (const std::string& k : table.keys) {
    msg::appendCsvField(s, k);
    s += ',';
  }
  s += "column,value,spread,paper,note\n";
  for (const ResultRow& row : table.rows)
    for (std::size_t c = 0; c < row.cells.size(); ++c) {
      const std::optional<MetricCell>& cell = row.cells[c];
      if (!cell) continue;
      msg::appendCsvField(s, row.name);
      s += ',';
      for (const std::string& k : row.keys) {
        msg::appendCsvField(s, k);
        s += ',';
      }
      msg::appendCsvField(s, table.columns[c]);
      s += ',';
      msg::appendNumber(s, cell->value);
      s += ',';
      if (cell->spread) msg::appendNumber(s, *cell->spread);
      s += ',';
      if (cell->paper) msg::appendNumber(s, *cell->paper);
      s += ',';
      msg::appendCsvField(s, cell->note);
      s += '\n';
    }
  return s;
}

std::string toLatex(const ResultTable& table) {
  std::string s = "\\begin{table}[t]\n\\centering\n";
  if (!table.caption.empty()) s += "\\caption{" + latexEscape(table.caption) + "}\n";
  if (!table.label.empty()) s += "\\label{" + table.label + "}\n";
  s += "\\begin{tabular}{l" + std::string(table.keys.size(), 'l') + "|" + std::string(table.columns.size(), 'c') +
       "}\n\\toprule\n";
  s += latexEscape(table.row_header);
  for (const std::string& k : table.keys) s += " & " + latexEscape(k);
  for (const std::string& c : table.columns) s += " & " + latexName(c);
  s += " \\\\ \\midrule\n";
  for (const ResultRow& row : table.rows) {
    s += latexEscape(row.name);
    for (const std::string& k : row.keys) s += " & " + latexEscape(k);
    for (const std::optional<MetricCell>& cell : row.cells) {
      s += " & ";
      if (!cell) continue;
      s += '$';
      s += fixed(cell->value, table.decimals);
      if (cell->spread) s += " \\pm " + fixed(*cell->spread, table.decimals);
      s += "$";
      if (cell->paper) s += " (" + fixed(*cell->paper, table.decimals) + ")";
      if (!cell->note.empty()) s += " [" + latexEscape(cell->note) + "]";
    }
    s += " \\\\\n";
  }
  s += "\\bottomrule\n\\end{tabular}\n\\end{table}\n";
  return s;
}

}  // namespace coral::eval
