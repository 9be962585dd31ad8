// coral estimate: dataset -> one odometry method -> DIR/<method>.tum (the body pose at each radar frame)
// and DIR/<method>.log.json (what the method made of the data).
#include <cstdio>
#include <fstream>
#include <memory>

#include "apps/command.hpp"
#include "estimator/ekf_rio.hpp"
#include "messages/csv.hpp"
#include "messages/dataset.hpp"
#include "messages/tum_writer.hpp"

namespace fs = std::filesystem;

namespace coral::app {
namespace {

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string number(double value) {
  std::string out;
  msg::appendNumber(out, value);
  return out;
}

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out.flush()) throw std::runtime_error("cannot write " + path.string());
}

int estimateEkfRio(const msg::Dataset& dataset, const fs::path& out) {
  estimator::EkfRioOptions options;
  options.imu = estimator::imuNoiseFromMetadata(dataset.meta, dataset.directory);
  estimator::EkfRioRun run;
  try {
    run = estimator::runEkfRio(dataset, options);
  } catch (const estimator::EkfDivergence& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitFailed;
  }
  msg::writeTum((out / "ekf-rio.tum").string(), run.poses);
  std::string log = "{\n  \"method\": \"ekf-rio\",\n  \"dataset\": " + quoted(dataset.directory) + ",\n";
  log += "  \"rest\": {\"t_begin\": " + number(run.rest.t_begin) + ", \"t_end\": " + number(run.rest.t_end) + "},\n";
  log += "  \"poses\": " + std::to_string(run.poses.size()) + ",\n";
  log += "  \"scans\": " + std::to_string(run.scans) + ",\n";
  log += "  \"accepted\": " + std::to_string(run.accepted) + ",\n";
  log += "  \"zero_velocity\": " + std::to_string(run.zero_velocity) + ",\n";
  log += "  \"gated\": " + std::to_string(run.gated) + ",\n";
  log += "  \"no_estimate\": " + std::to_string(run.no_estimate) + ",\n";
  log += "  \"no_estimate_reasons\": {";
  bool first = true;
  for (const auto& [reason, count] : run.no_estimate_reasons)
    log += std::string(first ? "" : ", ") + quoted(reason) + ": " + std::to_string(count), first = false;
  log += "},\n  \"before_start\": " + std::to_string(run.before_start) + ",\n";
  log += "  \"ignored_imu\": " + std::to_string(run.ignored_imu) + "\n}\n";
  writeText(out / "ekf-rio.log.json", log);
  std::printf("ekf-rio: %ld scans: %ld updates accepted, %ld zero-velocity, %ld gated out, %ld without an estimate, "
              "%ld before the rest period\nwrote %s\n",
              run.scans, run.accepted, run.zero_velocity, run.gated, run.no_estimate, run.before_start,
              (out / "ekf-rio.tum").c_str());
  return 0;
}

// The methods by name (paper Table II); each writes DIR/<name>.tum and DIR/<name>.log.json.
struct Method {
  const char* name;
  int (*run)(const msg::Dataset&, const fs::path&);
};
const Method kMethods[] = {
    {"ekf-rio", estimateEkfRio},
};

}  // namespace

Command addEstimateCommand(CLI::App& app) {
  auto* cli = app.add_subcommand("estimate", "run an odometry method on a dataset and write its trajectory (TUM)");
  struct Args {
    std::string dataset, method, out;
    bool force = false;
  };
  auto args = std::make_shared<Args>();
  std::vector<std::string> names;
  for (const Method& m : kMethods) names.push_back(m.name);
  cli->add_option("dataset", args->dataset, "dataset folder (coral sim's output, or converted real data)")->required();
  cli->add_option("--method", args->method, "odometry method")->required()->check(CLI::IsMember(names));
  cli->add_option("--out", args->out, "output folder, new or empty")->required();
  cli->add_flag("--force", args->force, "write into a folder that already holds results");
  return {cli, [args] {
            const msg::Dataset dataset = msg::readDataset(args->dataset);
            prepareOutput(args->out, args->force);
            for (const Method& m : kMethods)
              if (args->method == m.name) return m.run(dataset, args->out);
            return kExitBadInput;  // unreachable: CLI11 checked the name
          }};
}

}  // namespace coral::app
