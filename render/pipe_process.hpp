#pragma once
// A child process fed through its standard input: how render/ drives ffmpeg (video encoding) and gnuplot
// (plots), the Debian tools that do those jobs well, without a shell (arguments pass as they are, so paths
// with spaces or quotes are safe). The child's stdout is discarded, its stderr kept for the error message.
#include <cstddef>
#include <string>
#include <vector>

namespace coral::render {

class PipeProcess {
 public:
  // Starts argv[0] (looked up on PATH). Throws std::runtime_error if it cannot be started.
  explicit PipeProcess(const std::vector<std::string>& argv);
  ~PipeProcess();  // closes and waits if finish() was not called
  PipeProcess(const PipeProcess&) = delete;
  PipeProcess& operator=(const PipeProcess&) = delete;

  // Throws std::runtime_error when the child has gone (it exited early: see finish() for why).
  void write(const void* data, std::size_t size);
  void write(const std::string& text) { write(text.data(), text.size()); }
  // Closes the child's stdin and waits. Throws std::runtime_error naming the program, its exit status and
  // the last lines it wrote to stderr, unless it exited with 0.
  void finish();

 private:
  std::string program_;
  int pid_ = -1;
  int stdin_fd_ = -1;
  std::string stderr_path_;
};

}  // namespace coral::render
