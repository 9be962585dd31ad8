#pragma once
// Helpers the test files share: a file's bytes, a scratch folder that removes itself, running a command (the
// `coral` binary among them) for its exit status and output, a scenario's head, an exception's message.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>

namespace coral::test {

// The whole file, byte for byte ("" when it cannot be read).
inline std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

// The head of a scenario file up to its route's segments: seed 1, 10 s at 0.85 m/s on a 2 m wide route.
inline std::string scenarioHead(const std::string& name) {
  return "name: " + name + "\nseed: 1\nduration: 10\nspeed: 0.85\nroute:\n  width: 2.0\n  segments:\n";
}

// The message of the exception of type E that f() throws ("" when it throws none).
template <class E, class F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "";
}

// An empty folder of this process's own (coral_<name>_<pid> in the temp folder), emptied if it was left over,
// and removed with everything in it when the ScratchDir goes: a run of the suite must leave nothing behind
// (the folders of every run piled up in the temp folder until the disk was full).
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name)
      : path_(std::filesystem::temp_directory_path() / ("coral_" + name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  // Moved, the folder goes with the new owner (a helper may hand its folder to the caller).
  ScratchDir(ScratchDir&& other) noexcept : path_(std::exchange(other.path_, {})) {}
  ScratchDir& operator=(ScratchDir&&) = delete;
  // Never throws: a folder it cannot remove (a mount point still busy, say) is no test's failure.
  ~ScratchDir() {
    std::error_code ignored;
    if (!path_.empty()) std::filesystem::remove_all(path_, ignored);
  }

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::filesystem::path& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

// The exit status of a shell command (-1 when it did not exit normally, e.g. killed by a signal).
inline int exitStatus(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

struct Result {
  int status = -1;     // the exit code
  std::string output;  // stdout and stderr together
};

inline Result runCommand(const std::string& command) {
  Result r;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) r.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

#ifdef CORAL_BINARY  // defined for the tests that run `coral` (tests/CMakeLists.txt)
inline Result runCoral(const std::string& arguments) { return runCommand(std::string(CORAL_BINARY) + " " + arguments); }
#endif

}  // namespace coral::test
