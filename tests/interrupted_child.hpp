#pragma once
// Helpers of the tests that interrupt `coral run` and `coral ablate` mid-run: the command as a child
// process (its stdout on a pipe, so the test can wait for a line), and a check that every file a folder
// holds is whole (what an interrupted run must leave: whole files or none).
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/test_support.hpp"

extern char** environ;

namespace coral::test {

class Child {
 public:
  // Starts argv (argv[0] the program's path); its stderr goes to stderr_path.
  Child(const std::vector<std::string>& argv, const std::string& stderr_path) {
    int fds[2];
    if (::pipe(fds) != 0) return;
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&actions, fds[0]);
    posix_spawn_file_actions_addclose(&actions, fds[1]);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    if (posix_spawn(&pid_, args[0], &actions, nullptr, args.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
    ::close(fds[1]);
    out_ = fds[0];
  }
  ~Child() {
    if (pid_ > 0 && status_ < 0) ::kill(pid_, SIGKILL), wait();
    if (out_ >= 0) ::close(out_);
  }

  pid_t pid() const { return pid_; }
  const std::string& output() const { return output_; }

  // Reads stdout until it holds `text`; false when the child closed it first.
  bool waitForOutput(const std::string& text) {
    while (output_.find(text) == std::string::npos)
      if (!readSome()) return false;
    return true;
  }

  // Waits until `path` exists (checked every millisecond); false when the child ended first.
  bool waitForFile(const std::filesystem::path& path) {
    while (!std::filesystem::exists(path)) {
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        status_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        return false;
      }
      ::usleep(1000);
    }
    return true;
  }

  void signal(int signal) const { ::kill(pid_, signal); }

  // Reads the rest of stdout and returns the exit status (128 + signal when a signal ended it).
  int wait() {
    while (readSome()) {
    }
    if (status_ < 0) {
      int status = 0;
      ::waitpid(pid_, &status, 0);
      status_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    }
    return status_;
  }

 private:
  bool readSome() {
    char buffer[4096];
    const ssize_t n = ::read(out_, buffer, sizeof(buffer));
    if (n <= 0) return false;
    output_.append(buffer, static_cast<std::size_t>(n));
    return true;
  }

  pid_t pid_ = -1;
  int out_ = -1;
  int status_ = -1;
  std::string output_;
};

// The number of fields of a CSV line, commas inside double quotes not counted.
inline std::size_t csvFields(const std::string& line) {
  std::size_t fields = 1;
  bool quoted = false;
  for (char c : line)
    if (c == '"') quoted = !quoted;
    else if (c == ',' && !quoted) ++fields;
  return fields;
}

// What is not whole under `root`, one line per file: a temporary file of an atomic write left behind, an
// empty or unterminated CSV or TUM file, a CSV row with another field count than its header, a TUM row
// without 8 fields, JSON that does not parse. Empty when everything is whole.
inline std::vector<std::string> brokenFiles(const std::filesystem::path& root) {
  std::vector<std::string> broken;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    if (!entry.is_regular_file()) continue;
    const std::string name = entry.path().filename().string(), ext = entry.path().extension().string();
    const std::string where = std::filesystem::relative(entry.path(), root).string();
    if (name.find(".part-") != std::string::npos) broken.push_back(where + ": a temporary file");
    if (ext == ".json") {
      try {
        const nlohmann::json whole = nlohmann::json::parse(slurp(entry.path()));  // throws when cut short
        static_cast<void>(whole);
      } catch (const nlohmann::json::exception& e) {
        broken.push_back(where + ": " + e.what());
      }
    }
    if (ext != ".csv" && ext != ".tum") continue;
    const std::string text = slurp(entry.path());
    if (text.empty() || text.back() != '\n') {
      broken.push_back(where + (text.empty() ? ": empty" : ": its last line is cut"));
      continue;
    }
    std::ifstream in(entry.path());
    std::size_t header = 0;
    int line_number = 0;
    for (std::string line; std::getline(in, line);) {
      ++line_number;
      if (ext == ".csv") {
        if (header == 0) header = csvFields(line);
        else if (csvFields(line) != header) {
          broken.push_back(where + ":" + std::to_string(line_number) + ": not " + std::to_string(header) + " fields");
          break;
        }
      } else if (!line.empty() && line[0] != '#') {
        std::istringstream fields(line);
        std::size_t n = 0;
        for (std::string f; fields >> f;) ++n;
        if (n != 8) {
          broken.push_back(where + ":" + std::to_string(line_number) + ": " + std::to_string(n) + " fields, not 8");
          break;
        }
      }
    }
  }
  return broken;
}

}  // namespace coral::test
