#include "process.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace fpx::evaluation::process {

namespace {

int open_or_throw(const std::filesystem::path& path, int flags) {
  const int fd = ::open(path.c_str(), flags | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(path.string() + ": " + std::strerror(errno));
  return fd;
}

int exit_code(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 255;
}

}  // namespace

SignalBlock::SignalBlock() {
  sigemptyset(&blocked_);
  for (int s : {SIGCHLD, SIGINT, SIGTERM, SIGHUP}) sigaddset(&blocked_, s);
  sigprocmask(SIG_BLOCK, &blocked_, &previous_);
}

SignalBlock::~SignalBlock() { sigprocmask(SIG_SETMASK, &previous_, nullptr); }

int SignalBlock::wait_signal() const {
  int s = 0;
  while ((s = sigwaitinfo(&blocked_, nullptr)) <= 0)
    if (errno != EINTR)
      throw std::runtime_error(std::string("sigwaitinfo: ") + std::strerror(errno));
  if (s != SIGCHLD) return s;
  // A terminal's ^C reaches the children too: their exits must not count as
  // failures when the sweep itself is being stopped.
  sigset_t stop;
  sigemptyset(&stop);
  for (int t : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&stop, t);
  const timespec now{0, 0};
  const int pending = sigtimedwait(&stop, nullptr, &now);
  return pending > 0 ? pending : s;
}

pid_t spawn(const Spawn& spawn, const SignalBlock& signals) {
  std::vector<std::string> args{"fpx"};
  args.insert(args.end(), spawn.args.begin(), spawn.args.end());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  const int in = open_or_throw("/dev/null", O_RDONLY);
  const int log = open_or_throw(spawn.log_path, O_WRONLY | O_CREAT | O_APPEND);
  int out = log;
  if (!spawn.stdout_path.empty()) {
    try {
      out = open_or_throw(spawn.stdout_path, O_WRONLY | O_CREAT | O_TRUNC);
    } catch (...) {
      ::close(in);
      ::close(log);
      throw;
    }
  }
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid == 0) {
    // Only async-signal-safe calls from here on.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);
    ::dup2(in, 0);
    ::dup2(out, 1);
    ::dup2(log, 2);
    sigprocmask(SIG_SETMASK, &signals.previous_mask(), nullptr);
    ::execv(spawn.executable.c_str(), argv.data());
    static const char message[] = "fpx sweep: cannot execute the fpx binary\n";
    [[maybe_unused]] const auto n = ::write(2, message, sizeof message - 1);
    ::_exit(127);
  }
  const int fork_errno = errno;
  ::close(in);
  ::close(log);
  if (out != log) ::close(out);
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(fork_errno));
  return pid;
}

std::optional<Exit> reap_any() {
  int status = 0;
  const pid_t pid = ::waitpid(-1, &status, WNOHANG);
  if (pid <= 0) return std::nullopt;
  return Exit{pid, exit_code(status)};
}

Exit reap(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return {pid, 255};
  return {pid, exit_code(status)};
}

FileLock::FileLock(const std::filesystem::path& path, Mode mode, bool wait) {
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  fd_ = open_or_throw(path, O_RDWR | O_CREAT);
  const int op = (mode == Mode::kShared ? LOCK_SH : LOCK_EX) | (wait ? 0 : LOCK_NB);
  while (true) {
    if (::flock(fd_, op) == 0) {
      held_ = true;
      return;
    }
    if (errno == EINTR) continue;
    if (errno == EWOULDBLOCK) return;
    const int error = errno;
    ::close(fd_);
    fd_ = -1;
    throw std::runtime_error(path.string() + ": flock: " + std::strerror(error));
  }
}

FileLock::~FileLock() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace fpx::evaluation::process
