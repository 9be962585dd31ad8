#include "experiments/sweep_plan.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "experiments/incomplete_marker.hpp"
#include "experiments/run_spec.hpp"
#include "experiments/text_file.hpp"

namespace fs = std::filesystem;

namespace coral::experiments {
namespace {

using json = nlohmann::ordered_json;

std::string readText(const fs::path& path) {
  std::string text;
  if (!readTextFile(path, text)) throw sim::ScenarioError(path.string() + ": cannot read the file");
  return text;
}


std::string joined(const std::vector<std::string>& items) {
  std::string s;
  for (const std::string& i : items) s += (s.empty() ? "" : ",") + i;
  return s;
}

// A folder-name part: the point's label and a '-', spaces as '-' and anything else but [A-Za-z0-9._=+-] as '_'.
std::string folderPart(const SweepPoint& point) {
  if (point.label.empty()) return "";
  std::string s = point.label + "-";
  for (char& c : s)
    if (c == ' ')
      c = '-';
    else if (!std::isalnum(static_cast<unsigned char>(c)) && std::string("._=+-").find(c) == std::string::npos)
      c = '_';
  return s;
}

std::vector<std::string> taskArgv(const SweepRequest& request, const fs::path& folder, std::uint64_t seed) {
  std::vector<std::string> argv = {
      request.coral,          "run", (folder / "scenario.yaml").string(), "--seed", std::to_string(seed), "--methods",
      joined(request.methods)};
  if (!request.variants.empty()) argv.insert(argv.end(), {"--variants", joined(request.variants)});
  if (request.duration) argv.insert(argv.end(), {"--duration", std::to_string(*request.duration)});
  if (request.kind == "attribute") argv.push_back("--frontends");  // the mechanisms' figures per point
  if (!request.plots) argv.push_back("--no-plots");
  // The folder holds the task's log before `coral run` starts: --force lets it write beside it.
  argv.insert(argv.end(), {"--out", folder.string(), "--quiet", "--force"});
  return argv;
}

json requestJson(const SweepRequest& r) {
  json points = json::array();
  for (const SweepPoint& p : r.points) {
    json a = json::array();
    for (const auto& [k, v] : p.assignments) a.push_back({k, v});
    points.push_back({{"label", p.label}, {"assignments", a}});
  }
  return {{"kind", r.kind},
          {"scenarios", r.scenarios},
          {"seed_count", r.seeds.count},
          {"seed_list", r.seeds.list},
          {"points", points},
          {"methods", r.methods},
          {"variants", r.variants},
          {"duration", r.duration ? json(*r.duration) : json(nullptr)},
          {"plots", r.plots},
          {"coral", r.coral}};
}

SweepRequest requestFromJson(const json& j) {
  SweepRequest r;
  r.kind = j.at("kind").get<std::string>();
  r.scenarios = j.at("scenarios").get<std::vector<std::string>>();
  r.seeds.count = j.at("seed_count").get<unsigned>();
  r.seeds.list = j.at("seed_list").get<std::vector<std::uint64_t>>();
  r.points.clear();
  for (const json& p : j.at("points")) {
    SweepPoint point{{}, p.at("label").get<std::string>()};
    for (const json& a : p.at("assignments")) point.assignments.emplace_back(a.at(0), a.at(1));
    r.points.push_back(point);
  }
  r.methods = j.at("methods").get<std::vector<std::string>>();
  r.variants = j.at("variants").get<std::vector<std::string>>();
  if (!j.at("duration").is_null()) r.duration = j.at("duration").get<double>();
  r.plots = j.value("plots", true);  // sweeps planned before the key existed ran with plots
  r.coral = j.at("coral").get<std::string>();
  return r;
}

json taskJson(const SweepTask& t) {
  json a = json::array();
  for (const auto& [k, v] : t.assignments) a.push_back({k, v});
  return {{"scenario", t.scenario}, {"source", t.source}, {"point", t.point}, {"assignments", a},
          {"seed", t.seed},         {"folder", t.folder}, {"argv", t.argv}};
}

SweepTask taskFromJson(const json& j) {
  SweepTask t;
  t.scenario = j.at("scenario");
  t.source = j.at("source");
  t.point = j.at("point");
  for (const json& a : j.at("assignments")) t.assignments.emplace_back(a.at(0), a.at(1));
  t.seed = j.at("seed");
  t.folder = j.at("folder");
  t.argv = j.at("argv").get<std::vector<std::string>>();
  return t;
}

// The tasks of the earlier sweep in `out`; none when it left no readable plan (then every task is redone).
std::vector<SweepTask> previousTasks(const std::string& out) {
  if (!fs::exists(fs::path(out) / "sweep.json")) return {};
  try {
    return readSweepPlan(out).tasks;
  } catch (const std::exception&) {
    return {};
  }
}

// A task of the earlier sweep in `out` that ended with the same command line and scenario (--resume).
bool endedBefore(const std::vector<SweepTask>& previous, const SweepTask& task, const fs::path& folder,
                 const std::string& scenario_text) {
  const auto same = std::find_if(previous.begin(), previous.end(),
                                 [&](const SweepTask& p) { return p.folder == task.folder && p.argv == task.argv; });
  std::string code, scenario;
  if (same == previous.end() || !readTextFile(folder / "exit_code", code) || fs::exists(folder / kIncompleteMarker))
    return false;
  return (code == "0\n" || code == "1\n") && readTextFile(folder / "scenario.yaml", scenario) &&
         scenario == scenario_text;
}

}  // namespace

std::string SweepTask::name() const {
  return scenario + " seed " + std::to_string(seed) + (point.empty() ? "" : " (" + point + ")");
}

SweepPlan planSweep(const SweepRequest& request, const std::string& out, bool resume) {
  SweepPlan plan{fs::absolute(out).lexically_normal().string(), request, {}, {}};
  std::vector<std::string> scenario_texts;  // per task; nothing is written until every task is judged
  for (const std::string& source : request.scenarios) {
    const std::string text = readText(source);
    for (const SweepPoint& point : request.points) {
      const std::string edited = applyAssignments(text, point.assignments);
      const std::string where = point.label.empty() ? source : source + " with --set " + point.label;
      const sim::Scenario scenario = parseRunSpec(edited, where).scenario;  // the schema judges every key
      for (const std::uint64_t seed : request.seeds.seedsFor(scenario.seed)) {
        SweepTask task{scenario.name, source, point.label, point.assignments, seed, {}, {}};
        task.folder = "runs/" + scenario.name + "-" + folderPart(point) + std::to_string(seed);
        for (const SweepTask& other : plan.tasks)
          if (other.folder == task.folder)
            throw std::invalid_argument("two tasks would share the folder " + task.folder +
                                        " (the same scenario name twice?)");
        task.argv = taskArgv(request, fs::path(plan.out) / task.folder, seed);
        plan.tasks.push_back(std::move(task));
        scenario_texts.push_back(edited);
      }
    }
  }
  const std::vector<SweepTask> previous = resume ? previousTasks(plan.out) : std::vector<SweepTask>{};
  json tasks = json::array();
  for (std::size_t i = 0; i < plan.tasks.size(); ++i) {
    const fs::path folder = fs::path(plan.out) / plan.tasks[i].folder;
    if (resume) plan.kept.push_back(endedBefore(previous, plan.tasks[i], folder, scenario_texts[i]));
    tasks.push_back(taskJson(plan.tasks[i]));
    if (resume && plan.kept.back()) continue;
    if (resume) fs::remove_all(folder);  // what an unfinished task left
    fs::create_directories(folder);
    // An earlier sweep's status in the folder (--force) would pass for this one's.
    for (const char* stale : {"exit_code", "slurm_state", "metrics.csv"}) fs::remove(folder / stale);
    writeFileAtomically(folder / "scenario.yaml", scenario_texts[i]);
  }
  writeFileAtomically(fs::path(plan.out) / "sweep.json",
                json{{"request", requestJson(request)}, {"tasks", tasks}}.dump(2) + "\n");
  return plan;
}

SweepPlan readSweepPlan(const std::string& out) {
  const fs::path path = fs::path(out) / "sweep.json";
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": no such file (is " + out + " the output folder of a sweep?)");
  try {
    const json j = json::parse(in);
    SweepPlan plan{fs::absolute(out).lexically_normal().string(), requestFromJson(j.at("request")), {}, {}};
    for (const json& t : j.at("tasks")) plan.tasks.push_back(taskFromJson(t));
    return plan;
  } catch (const json::exception& e) {
    throw std::runtime_error(path.string() + ": not a sweep's plan (" + e.what() + ")");
  }
}

std::string taskLogPath(const SweepPlan& plan, const SweepTask& task) {
  return (fs::path(plan.out) / task.folder / "coral-run.log").string();
}

std::string taskExitCodePath(const SweepPlan& plan, const SweepTask& task) {
  return (fs::path(plan.out) / task.folder / "exit_code").string();
}

}  // namespace coral::experiments
