#pragma once
// Starts the real dragfleetd binary (DRAGFLEETD_PATH) as a child process on an ephemeral loopback port with a
// database in a temporary directory, and stops it (SIGTERM, or SIGKILL for the crash test).
#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "tests/temp_dir.hpp"

namespace dragfleet::testing {

/// Runs a command; returns its exit code (-1 if it did not exit normally) and its stdout.
inline std::pair<int, std::string> run_with_status(const std::string& command) {
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) throw std::runtime_error("popen failed: " + command);
  std::string out;
  char buf[4096];
  std::size_t n = 0;
  while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) out.append(buf, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

/// Runs a command, returns its stdout (throws if it exits non-zero).
inline std::string run_capture(const std::string& command) {
  auto [rc, out] = run_with_status(command);
  if (rc != 0) throw std::runtime_error("command failed (" + std::to_string(rc) + "): " + command);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

inline std::string create_token(const std::string& db, const std::string& role) {
  return run_capture(std::string(DRAGFLEETD_PATH) + " token create --db '" + db + "' --role " + role + " --name test-" +
                     role + " 2>/dev/null");
}

class DaemonProcess {
 public:
  DaemonProcess(std::string db, std::string work_dir, std::vector<std::string> extra = {})
      : db_(std::move(db)), dir_(std::move(work_dir)), extra_(std::move(extra)) {}
  ~DaemonProcess() { stop(); }

  /// Starts the daemon and waits until it has written its port file.
  void start() {
    const std::string port_file = dir_ + "/port";
    std::filesystem::remove(port_file);
    std::vector<std::string> args = {DRAGFLEETD_PATH, "--db", db_, "--listen", "127.0.0.1:0", "--port-file", port_file,
                                     "--log-level", "warn"};
    args.insert(args.end(), extra_.begin(), extra_.end());
    pid_ = fork();
    if (pid_ < 0) throw std::runtime_error("fork failed");
    if (pid_ == 0) {
      const std::string log = dir_ + "/daemon.log";
      FILE* f = std::freopen(log.c_str(), "a", stderr);
      (void)f;
      std::vector<char*> argv;
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      execv(argv[0], argv.data());
      _exit(127);
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (std::chrono::steady_clock::now() < deadline) {
      std::ifstream in(port_file);
      unsigned port = 0;
      if (in >> port && port != 0) {
        port_ = static_cast<unsigned short>(port);
        return;
      }
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        throw std::runtime_error("dragfleetd exited during start-up; see " + dir_ + "/daemon.log");
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    throw std::runtime_error("dragfleetd did not write its port file within 20 s");
  }

  /// SIGTERM and wait (graceful); returns the exit status.
  int stop() { return signal_and_wait(SIGTERM); }
  /// SIGKILL and wait: the crash of the crash test.
  void kill9() { signal_and_wait(SIGKILL); }
  unsigned short port() const { return port_; }
  bool running() const { return pid_ > 0; }
  pid_t pid() const { return pid_; }

 private:
  int signal_and_wait(int sig) {
    if (pid_ <= 0) return 0;
    ::kill(pid_, sig);
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
  }

  std::string db_;
  std::string dir_;
  std::vector<std::string> extra_;
  pid_t pid_ = -1;
  unsigned short port_ = 0;
};

}  // namespace dragfleet::testing
