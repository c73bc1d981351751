#pragma once
// Child processes for the sweep runner (POSIX): spawn with redirected output,
// reap, wait for a child or a termination signal, and advisory file locks.

#include <sys/types.h>

#include <csignal>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace fpx::evaluation::process {

/// Blocks SIGCHLD, SIGINT, SIGTERM and SIGHUP for the scope, so they are taken
/// with wait_signal() instead of handlers; children get the previous mask back.
class SignalBlock {
 public:
  SignalBlock();
  ~SignalBlock();
  SignalBlock(const SignalBlock&) = delete;
  SignalBlock& operator=(const SignalBlock&) = delete;
  const sigset_t& previous_mask() const { return previous_; }
  /// Waits for one of the blocked signals; returns its number. A pending
  /// SIGINT, SIGTERM or SIGHUP is returned before SIGCHLD.
  int wait_signal() const;

 private:
  sigset_t blocked_{};
  sigset_t previous_{};
};

struct Spawn {
  std::string executable;             ///< path passed to execv
  std::vector<std::string> args;      ///< argv[1..]
  std::filesystem::path stdout_path;  ///< truncated; empty: stdout goes to the log
  std::filesystem::path log_path;     ///< stderr, appended
};

/// Forks and executes `spawn` with stdin from /dev/null. The child dies with
/// SIGKILL if the parent dies (PR_SET_PDEATHSIG). Throws std::runtime_error
/// when the log or stdout file cannot be opened or fork fails.
pid_t spawn(const Spawn& spawn, const SignalBlock& signals);

struct Exit {
  pid_t pid = 0;
  int code = 0;  ///< exit status, or 128 + signal number when killed
};

/// A child that has exited, without blocking; nullopt when none has.
std::optional<Exit> reap_any();

/// Blocks until `pid` has exited.
Exit reap(pid_t pid);

/// flock(2) on `path` (created if missing); released when destroyed.
class FileLock {
 public:
  enum class Mode { kShared, kExclusive };
  /// `wait` false: returns an unheld lock when another process holds it.
  FileLock(const std::filesystem::path& path, Mode mode, bool wait);
  ~FileLock();
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;
  bool held() const { return held_; }

 private:
  int fd_ = -1;
  bool held_ = false;
};

}  // namespace fpx::evaluation::process
