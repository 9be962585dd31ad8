#include "apps/command.hpp"

#include <ctime>
#include <stdexcept>

namespace fs = std::filesystem;

namespace coral::app {

void prepareOutput(const fs::path& out, bool force) {
  if (fs::exists(out) && !fs::is_directory(out)) throw std::runtime_error("--out '" + out.string() + "' is a file");
  if (fs::exists(out) && !fs::is_empty(out) && !force)
    throw std::runtime_error("--out '" + out.string() + "' already holds results; choose another folder or pass --force");
  fs::create_directories(out);
}

std::string defaultOutput(const std::string& name) {
  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof(stamp), "%Y%m%d-%H%M%S", std::localtime(&now));
  return "runs/" + name + "-" + stamp;
}

}  // namespace coral::app
