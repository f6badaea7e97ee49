#pragma once
/// \file Child processes the way a launcher needs them (`linecrew launch`, the integration
/// tests): started with their own argument vector and environment additions, standard input
/// from a pipe the parent writes, standard output and error merged into a pipe the parent reads
/// line by line, signalled and reaped by their process id.

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace linecrew::dds {

/// One child. The destructor kills it (SIGKILL, by its pid) if it still runs and reaps it.
class ChildProcess {
 public:
  /// Start `argv[0]` (a path; not searched on PATH) with `argv`, the parent's environment plus
  /// `env` (NAME, value). Throws std::runtime_error when it cannot be started.
  ChildProcess(std::vector<std::string> argv,
               std::vector<std::pair<std::string, std::string>> env = {});
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  /// Write `text` to its standard input; false when it no longer reads.
  bool write_input(const std::string& text);
  /// Close its standard input (it sees end of file).
  void close_input();
  /// Complete output lines available now (non-blocking); output after the last newline stays
  /// buffered until the line completes or the child exits.
  std::vector<std::string> read_lines();
  /// Send `signal` (by pid) unless it was reaped already.
  void signal(int signal);
  /// Reap it if it exited; its exit code (128 + signal when killed by one) once it did.
  std::optional<int> poll_exit();
  /// Wait up to `timeout` for it to exit.
  std::optional<int> wait_for(std::chrono::milliseconds timeout);
  /// SIGTERM, up to `grace` for it to exit, then SIGKILL; its exit code.
  int stop(std::chrono::milliseconds grace);
  /// The file descriptor of its output pipe (for poll()).
  int output_fd() const { return out_; }

 private:
  pid_t pid_ = -1;
  int in_ = -1;
  int out_ = -1;
  std::string partial_;
  std::optional<int> exit_;
};

}  // namespace linecrew::dds
