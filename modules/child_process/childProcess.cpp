// SPDX-License-Identifier: GPL-3.0-or-later
#include "childProcess.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sstream>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <visp3/core/vpException.h>

extern char **environ;

namespace sovs
{
namespace
{
std::atomic<unsigned long> interruption_count{0};
static_assert(std::atomic<unsigned long>::is_always_lock_free, "interruptChildren() must be async-signal-safe");

// in [s], on a clock that does not jump
double now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// How long after SIGTERM a child that is still there gets SIGKILL, in [s].
const double kill_grace = 1.;
// The longest single wait, so that the limits and interruptions are seen in time, in [ms].
const int poll_period_ms = 50;

void closeFd(int &fd)
{
  if (fd >= 0)
    close(fd);
  fd = -1;
}

// Reads what is there; false at the end of the file (or an error), when the descriptor is closed.
bool drain(int &fd, std::string *to)
{
  char buffer[65536];
  for (;;) {
    const ssize_t n = read(fd, buffer, sizeof(buffer));
    if (n > 0) {
      if (to)
        to->append(buffer, static_cast<size_t>(n));
      continue;
    }
    if (n < 0 && errno == EINTR)
      continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK))
      return true;
    closeFd(fd);
    return false;
  }
}

// What the child wrote on its standard output and error so far.
void drainOutputs(int &out_fd, int &err_fd, ChildResult &result)
{
  if (out_fd >= 0)
    drain(out_fd, &result.out);
  if (err_fd >= 0)
    drain(err_fd, &result.err);
}

// An executable regular file (not a folder, which access() also passes).
bool executable(const std::string &path)
{
  struct stat st;
  return stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && access(path.c_str(), X_OK) == 0;
}
} // namespace

std::string ChildResult::describe() const
{
  std::string what = signal ? "signal " + std::to_string(signal) : "exit status " + std::to_string(exit_status);
  if (timed_out)
    what = "stopped at its time limit (" + what + ")";
  else if (interrupted)
    what = "stopped after an interruption (" + what + ")";
  return what;
}

std::string ChildResult::lastErrorLines(size_t n) const
{
  std::vector<std::string> lines;
  std::stringstream ss(err);
  std::string line;
  while (std::getline(ss, line))
    if (!line.empty())
      lines.push_back(line);
  std::string joined;
  for (size_t i = lines.size() > n ? lines.size() - n : 0; i < lines.size(); ++i)
    joined += (joined.empty() ? "" : " | ") + lines[i];
  return joined.empty() ? "(no message)" : joined;
}

ChildProcess::ChildProcess(const std::vector<std::string> &argv, const ChildOptions &options) : opt(options)
{
  if (argv.empty() || argv[0].empty())
    throw vpException(vpException::badValue, "ChildProcess::ChildProcess: no program to start");
  program = argv[0];
  for (double limit : {opt.time_limit, opt.idle_limit})
    if (!(limit > 0.))
      throw vpException(vpException::badValue, "ChildProcess::ChildProcess: time limit %g s for '%s'", limit,
                        program.c_str());
  if (!(opt.interrupt_grace >= 0.))
    throw vpException(vpException::badValue, "ChildProcess::ChildProcess: interruption grace %g s for '%s'",
                      opt.interrupt_grace, program.c_str());

  int in[2] = {-1, -1}, out[2] = {-1, -1}, err[2] = {-1, -1};
  auto closeAll = [&]() {
    for (int *p : {in, out, err})
      for (int i = 0; i < 2; ++i)
        closeFd(p[i]);
  };
  // Every descriptor close-on-exec: a child started at the same time by another thread must not hold these ends.
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, in) != 0 ||
      (opt.capture_stdout && pipe2(out, O_CLOEXEC) != 0) || pipe2(err, O_CLOEXEC) != 0) {
    const int e = errno;
    closeAll();
    throw vpException(vpException::ioError, "ChildProcess::ChildProcess: cannot make the pipes of '%s': %s",
                      program.c_str(), std::strerror(e));
  }
  std::vector<char *> args;
  for (const std::string &a : argv)
    args.push_back(const_cast<char *>(a.c_str()));
  args.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in[1], STDIN_FILENO);
  if (opt.capture_stdout)
    posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
  else
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, err[1], STDERR_FILENO);
#if defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 34))
  // Nothing else of this process: files opened without close-on-exec (std::ofstream's) stay out of the child.
  posix_spawn_file_actions_addclosefrom_np(&actions, STDERR_FILENO + 1);
#endif
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  // Its own process group: a Ctrl-C in the terminal reaches this process, which then stops the child.
  sigset_t defaults, none;
  sigemptyset(&defaults);
  for (int s : {SIGINT, SIGTERM, SIGPIPE, SIGHUP, SIGQUIT})
    sigaddset(&defaults, s);
  sigemptyset(&none);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
  posix_spawnattr_setpgroup(&attributes, 0);
  posix_spawnattr_setsigdefault(&attributes, &defaults);
  posix_spawnattr_setsigmask(&attributes, &none);
  interruptions = opt.interruption_baseline >= 0 ? static_cast<unsigned long>(opt.interruption_baseline)
                                                 : interruption_count.load();
  const int rc = posix_spawnp(&child, program.c_str(), &actions, &attributes, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  closeFd(in[1]);
  closeFd(out[1]);
  closeFd(err[1]);
  if (rc != 0) {
    child = -1;
    closeAll();
    if (rc == ENOENT)
      throw vpException(vpException::ioError,
                        program.find('/') == std::string::npos
                            ? "ChildProcess::ChildProcess: the program '%s' is not found in the PATH"
                            : "ChildProcess::ChildProcess: no program '%s'",
                        program.c_str());
    throw vpException(vpException::ioError, "ChildProcess::ChildProcess: cannot start '%s': %s", program.c_str(),
                      std::strerror(rc));
  }
  group = child;
  in_fd = in[0];
  out_fd = out[0];
  err_fd = err[0];
  for (int fd : {in_fd, out_fd, err_fd})
    if (fd >= 0)
      fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) | O_NONBLOCK);
  start = idle_since = now();
}

ChildProcess::~ChildProcess()
{
  if (finished || child <= 0)
    return;
  closeFd(in_fd);
  stop(false);
  closeFd(out_fd);
  closeFd(err_fd);
}

bool ChildProcess::overdue()
{
  const double t = now();
  if (t - start > opt.time_limit || t - idle_since > opt.idle_limit) {
    stop(true);
    return true;
  }
  if (interruption_count != interruptions && interrupted_at < 0.)
    interrupted_at = t;
  if (interrupted_at >= 0. && t - interrupted_at >= opt.interrupt_grace) {
    result.interrupted = true;
    stop(false);
    return true;
  }
  return false;
}

void ChildProcess::pump(int timeout_ms)
{
  pollfd fds[2];
  nfds_t n = 0;
  for (int fd : {out_fd, err_fd})
    if (fd >= 0)
      fds[n++] = {fd, POLLIN, 0};
  if (n == 0) {
    if (timeout_ms > 0)
      poll(nullptr, 0, timeout_ms);
    return;
  }
  if (poll(fds, n, timeout_ms) <= 0)
    return;
  drainOutputs(out_fd, err_fd, result);
}

bool ChildProcess::reap(bool block)
{
  if (child <= 0)
    return true;
  int status = 0;
  pid_t r;
  while ((r = waitpid(child, &status, block ? 0 : WNOHANG)) < 0 && errno == EINTR) {
  }
  if (r == 0)
    return false;
  if (r == child) {
    if (WIFEXITED(status)) {
      result.exit_status = WEXITSTATUS(status);
    } else if (WIFSIGNALED(status)) {
      result.exit_status = -1;
      result.signal = WTERMSIG(status);
    }
  }
  child = -1;
  return true;
}

void ChildProcess::stop(bool timed_out)
{
  if (timed_out)
    result.timed_out = true;
  closeFd(in_fd);
  if (group <= 0)
    return;
  if (child <= 0) { // ended, but what it started holds its pipes
    kill(-group, SIGKILL);
    return;
  }
  kill(-group, SIGTERM);
  const double t0 = now();
  while (!reap(false)) {
    if (now() - t0 > kill_grace) {
      kill(-group, SIGKILL);
      reap(true);
      break;
    }
    pump(10);
  }
  kill(-group, SIGKILL); // what the child left in its group
}

bool ChildProcess::write(const char *data, size_t size)
{
  size_t sent = 0;
  while (sent < size) {
    if (in_fd < 0 || child <= 0 || overdue())
      return false;
    pollfd fds[3];
    nfds_t n = 0;
    fds[n++] = {in_fd, POLLOUT, 0};
    for (int fd : {out_fd, err_fd})
      if (fd >= 0)
        fds[n++] = {fd, POLLIN, 0};
    if (poll(fds, n, poll_period_ms) <= 0)
      continue;
    drainOutputs(out_fd, err_fd, result);
    if (!(fds[0].revents & (POLLOUT | POLLERR | POLLHUP)))
      continue;
    const ssize_t k = send(in_fd, data + sent, size - sent, MSG_NOSIGNAL | MSG_DONTWAIT);
    if (k > 0) {
      sent += static_cast<size_t>(k);
      idle_since = now();
    } else if (k < 0 && (errno == EINTR || errno == EAGAIN || errno == EWOULDBLOCK)) {
      continue;
    } else {
      closeFd(in_fd); // the child closed its input
      return false;
    }
  }
  return true;
}

ChildResult ChildProcess::finish()
{
  if (finished)
    return result;
  if (!input_closed) {
    closeFd(in_fd);
    input_closed = true;
    idle_since = now();
  }
  // Until the child has ended and its output is read to the end (a program it started may still hold the pipes).
  while (child > 0 || out_fd >= 0 || err_fd >= 0) {
    if (child > 0)
      reap(false);
    if (overdue())
      break;
    pump(poll_period_ms);
  }
  // After a stop: what is left in the pipes, without waiting.
  for (int *fd : {&out_fd, &err_fd})
    if (*fd >= 0) {
      drain(*fd, fd == &out_fd ? &result.out : &result.err);
      closeFd(*fd);
    }
  finished = true;
  return result;
}

ChildResult runChild(const std::vector<std::string> &argv, const std::string &input, const ChildOptions &options)
{
  ChildProcess child(argv, options);
  if (!input.empty())
    child.write(input.data(), input.size());
  return child.finish();
}

std::string findProgram(const std::string &name)
{
  if (name.empty())
    return "";
  if (name.find('/') != std::string::npos)
    return executable(name) ? name : "";
  const char *path = std::getenv("PATH");
  std::stringstream ss(path ? path : "");
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    const std::string candidate = (dir.empty() ? std::string(".") : dir) + "/" + name;
    if (executable(candidate))
      return candidate;
  }
  return "";
}

void interruptChildren()
{
  ++interruption_count;
}

unsigned long interruptionCount()
{
  return interruption_count;
}
} // namespace sovs
