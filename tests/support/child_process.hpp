#pragma once
// Starts a test helper process and stops it, for multi-process tests.
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <stdexcept>
#include <string>
#include <vector>

extern char** environ;

namespace slamnav::testing {

class ChildProcess {
 public:
  // With `pipes`, the child's stdin is a pipe (write_stdin) and its stdout and stderr go to
  // one pipe (read_output, read_output_until).
  explicit ChildProcess(std::vector<std::string> argv, bool pipes = false) {
    std::vector<char*> args;
    for (auto& a : argv) args.push_back(a.data());
    args.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    int in[2] = {-1, -1};
    int out[2] = {-1, -1};
    if (pipes) {
      if (pipe(in) != 0 || pipe(out) != 0) throw std::runtime_error("pipe failed");
      posix_spawn_file_actions_adddup2(&actions, in[0], STDIN_FILENO);
      posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
      posix_spawn_file_actions_adddup2(&actions, out[1], STDERR_FILENO);
      posix_spawn_file_actions_addclose(&actions, in[1]);
      posix_spawn_file_actions_addclose(&actions, out[0]);
    }
    const int rc = posix_spawn(&pid_, args[0], &actions, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) throw std::runtime_error("cannot start " + argv[0]);
    if (pipes) {
      close(in[0]);
      close(out[1]);
      stdin_fd_ = in[1];
      stdout_fd_ = out[0];
    }
  }
  ~ChildProcess() {
    if (stdin_fd_ >= 0) close(stdin_fd_);
    if (stdout_fd_ >= 0) close(stdout_fd_);
    if (pid_ > 0 && !exited_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }

  void write_stdin(const std::string& text) {
    if (::write(stdin_fd_, text.data(), text.size()) != static_cast<ssize_t>(text.size())) {
      throw std::runtime_error("cannot write to the child's stdin");
    }
  }
  // What the child printed until `marker` appeared (or, with an empty marker, until it
  // closed its output), or `timeout_ms` of silence.
  std::string read_output_until(const std::string& marker, int timeout_ms) {
    char buf[512];
    while (marker.empty() || output_.find(marker) == std::string::npos) {
      pollfd pfd{stdout_fd_, POLLIN, 0};
      if (::poll(&pfd, 1, timeout_ms) <= 0) break;
      const ssize_t n = ::read(stdout_fd_, buf, sizeof(buf));
      if (n <= 0) break;
      output_.append(buf, static_cast<size_t>(n));
    }
    return output_;
  }
  std::string read_output(int timeout_ms) { return read_output_until("", timeout_ms); }
  // Waits for the exit; returns the exit code, or -1 if killed by a signal.
  int wait() {
    if (!exited_) waitpid(pid_, &status_, 0);
    exited_ = true;
    pid_ = -1;
    return WIFEXITED(status_) ? WEXITSTATUS(status_) : -1;
  }
  // True until the child has exited; after that wait() returns its code at once.
  pid_t pid() const { return pid_; }

  bool running() {
    if (pid_ < 0 || exited_) return false;
    const pid_t r = waitpid(pid_, &status_, WNOHANG);
    exited_ = r == pid_;
    return !exited_;
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // Sends `signal` and waits for the exit; returns the exit code, or -1 if killed by a signal.
  int stop(int signal = SIGTERM) {
    if (exited_) return wait();
    kill(pid_, signal);
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

 private:
  pid_t pid_ = -1;
  bool exited_ = false;
  int status_ = 0;
  int stdin_fd_ = -1;
  int stdout_fd_ = -1;
  std::string output_;
};

}  // namespace slamnav::testing
