#include "render/pipe_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace coral::render {

PipeProcess::PipeProcess(const std::vector<std::string>& argv) : program_(argv.at(0)) {
  // A child that dies early must surface as an error from write(), not kill this process with SIGPIPE.
  std::signal(SIGPIPE, SIG_IGN);
  char stderr_template[] = "/tmp/coral-pipe-XXXXXX";
  const int err_fd = mkstemp(stderr_template);
  if (err_fd < 0) throw std::runtime_error("cannot create a temporary file for " + program_ + "'s messages");
  stderr_path_ = stderr_template;
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) {
    close(err_fd);
    throw std::runtime_error("cannot open a pipe to " + program_ + ": " + std::strerror(errno));
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, err_fd, STDERR_FILENO);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const int status = posix_spawnp(&pid_, program_.c_str(), &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[0]);
  close(err_fd);
  if (status != 0) {
    close(fds[1]);
    std::remove(stderr_path_.c_str());
    throw std::runtime_error("cannot start " + program_ + " (is it installed? scripts/setup.sh installs it): " +
                             std::strerror(status));
  }
  stdin_fd_ = fds[1];
}

PipeProcess::~PipeProcess() {
  if (stdin_fd_ >= 0) close(stdin_fd_);
  if (pid_ > 0) waitpid(pid_, nullptr, 0);
  if (!stderr_path_.empty()) std::remove(stderr_path_.c_str());
}

void PipeProcess::write(const void* data, std::size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(stdin_fd_, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      finish();  // throws with the child's own words
      throw std::runtime_error(program_ + " stopped reading its input");
    }
    p += n;
    size -= static_cast<std::size_t>(n);
  }
}

void PipeProcess::finish() {
  if (stdin_fd_ >= 0) close(stdin_fd_), stdin_fd_ = -1;
  int status = 0;
  if (pid_ > 0) {
    while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
  }
  std::ifstream err(stderr_path_);
  std::stringstream text;
  text << err.rdbuf();
  std::remove(stderr_path_.c_str());
  stderr_path_.clear();
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return;
  std::string message = text.str();
  if (message.size() > 600) message = "..." + message.substr(message.size() - 600);
  for (char& c : message)
    if (c == '\n' || c == '\r') c = ' ';
  throw std::runtime_error(program_ + " failed (" +
                           (WIFEXITED(status) ? "exit " + std::to_string(WEXITSTATUS(status)) : std::string("killed")) +
                           "): " + message);
}

}  // namespace coral::render
