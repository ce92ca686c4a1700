// SPDX-License-Identifier: GPL-3.0-or-later
// Other programs (gnuplot, ffmpeg) started without a shell, with a time limit, and stopped with the program.
#ifndef sovs_child_process_h
#define sovs_child_process_h

#include <string>
#include <sys/types.h>
#include <vector>

namespace sovs
{
//! How a child program runs.
struct ChildOptions {
  //! in [s]: the child's whole life; past it the child gets SIGTERM, then SIGKILL.
  double time_limit = 60.;
  //! in [s]: the longest a write waits for the child to take its input; past it, as for time_limit.
  double idle_limit = 60.;
  //! in [s]: how long the child may still run after an interruption (interruptChildren()) before it gets SIGTERM.
  double interrupt_grace = 0.;
  /*!
    The interruptionCount() from which on an interruption stops the child; -1 for the count at its start. A caller
    that starts children one after another passes the count from before the first, so that a child started after an
    interruption is stopped too.
  */
  long interruption_baseline = -1;
  //! Where the child's standard output goes: captured (ChildResult::out) or discarded.
  bool capture_stdout = true;
};

//! How a child program ended.
struct ChildResult {
  int exit_status = -1;     //!< its exit status, -1 when a signal ended it
  int signal = 0;           //!< the signal that ended it, 0 when it exited
  bool timed_out = false;   //!< stopped by this process at a time limit
  bool interrupted = false; //!< stopped by this process after interruptChildren()
  std::string out;          //!< its standard output, when captured
  std::string err;          //!< its standard error
  //! Exited with status 0.
  bool ok() const { return exit_status == 0; }
  //! "exit status 2", "signal 9", "stopped after its time limit of 0.5 s", ...
  std::string describe() const;
  //! The last \e n non-empty lines of the standard error, joined by " | ", or "(no message)".
  std::string lastErrorLines(size_t n = 3) const;
};

/*!
  A child program, started by posix_spawnp from an argument vector (no shell, so an argument is passed as it is
  whatever characters it holds), in its own process group with the default signal dispositions. Its standard input is
  a socket written by write() (a child that stopped reading makes write() fail, not raise SIGPIPE); its standard
  output and error are pipes read while waiting, so that a child filling them cannot block. Every wait polls with a
  deadline: past ChildOptions::time_limit, ChildOptions::idle_limit, or the grace after interruptChildren(), the
  whole process group gets SIGTERM, then SIGKILL one second later. The destructor stops a child still running.
*/
class ChildProcess
{
public:
  /*!
    Starts the program.
    \param argv [in] : The program (looked up in the PATH when it has no '/') and its arguments.
    \exception vpException::ioError : The program is not found or cannot be executed; the message names it.
    \exception vpException::badValue : An empty argument vector, or a non-positive or non-finite limit.
  */
  ChildProcess(const std::vector<std::string> &argv, const ChildOptions &options = ChildOptions());
  ~ChildProcess();
  ChildProcess(const ChildProcess &) = delete;
  ChildProcess &operator=(const ChildProcess &) = delete;

  /*!
    Writes to the child's standard input, reading its output meanwhile.
    \return false when the child does not take the data: it closed its input or ended, or it was stopped at a limit
    or after an interruption (then the child is stopped; finish() says how it ended).
  */
  bool write(const char *data, size_t size);
  //! Closes the standard input, waits for the child to end (within the limits) and says how it ended.
  ChildResult finish();
  //! The child's process id (its process group's too).
  pid_t pid() const { return child; }

private:
  void pump(int timeout_ms);
  bool overdue();
  void stop(bool timed_out);
  bool reap(bool block);

  std::string program;
  ChildOptions opt;
  pid_t child = -1, group = -1; // child is -1 once it is reaped
  int in_fd = -1, out_fd = -1, err_fd = -1;
  double start = 0., idle_since = 0., interrupted_at = -1.;
  unsigned long interruptions = 0;
  bool finished = false, input_closed = false;
  ChildResult result;
};

/*!
  Runs a program to its end: \e input on its standard input, its output captured.
  \exception vpException::ioError : As ChildProcess.
*/
ChildResult runChild(const std::vector<std::string> &argv, const std::string &input = "",
                     const ChildOptions &options = ChildOptions());

//! The full path of an executable file found in the PATH (or \e name itself when it holds a '/'), empty if none.
std::string findProgram(const std::string &name);

/*!
  Tells the running children that this process was interrupted: each is stopped (after its
  ChildOptions::interrupt_grace). Async-signal-safe: meant for a SIGINT or SIGTERM handler.
*/
void interruptChildren();

//! How many times interruptChildren() was called.
unsigned long interruptionCount();
} // namespace sovs

#endif
