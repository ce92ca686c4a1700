// SPDX-License-Identifier: GPL-3.0-or-later
/*
  sovs::ChildProcess with real children: exit statuses, the time limit, standard input through a pipe, a child that
  never reads its input or floods its output, a missing program, arguments passed without a shell, an interruption,
  and what a stopped child leaves in its process group.
*/
#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

#include <gtest/gtest.h>

#include <visp3/core/vpException.h>
#include <visp3/core/vpIoTools.h>

#include "childProcess.h"

namespace
{
const std::string work = SOVS_TEST_DIR;

sovs::ChildOptions limits(double time_limit, double idle_limit = 60.)
{
  sovs::ChildOptions o;
  o.time_limit = time_limit;
  o.idle_limit = idle_limit;
  return o;
}

// A process that has ended: no longer listed, or a zombie waiting for its parent.
bool ended(long pid)
{
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line))
    return true;
  const size_t paren = line.rfind(')');
  return paren != std::string::npos && paren + 2 < line.size() && line[paren + 2] == 'Z';
}
} // namespace

TEST(ChildProcess, ExitStatuses)
{
  const sovs::ChildResult t = sovs::runChild({"true"});
  EXPECT_TRUE(t.ok());
  EXPECT_EQ(t.exit_status, 0);
  EXPECT_EQ(t.signal, 0);
  const sovs::ChildResult f = sovs::runChild({"/bin/false"});
  EXPECT_FALSE(f.ok());
  EXPECT_EQ(f.exit_status, 1);
  EXPECT_FALSE(f.timed_out);
  EXPECT_EQ(f.describe(), "exit status 1");
}

TEST(ChildProcess, StandardErrorIsCaptured)
{
  const sovs::ChildResult r = sovs::runChild({"ls", "/nonexistent-folder-of-the-test"});
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.lastErrorLines().find("/nonexistent-folder-of-the-test"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST(ChildProcess, TimeLimitStopsTheChild)
{
  const sovs::ChildResult r = sovs::runChild({"sleep", "100"}, "", limits(0.5));
  EXPECT_TRUE(r.timed_out);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.signal, SIGTERM);
  EXPECT_NE(r.describe().find("time limit"), std::string::npos) << r.describe();
}

TEST(ChildProcess, CatEchoesItsInput)
{
  // 4 MB, far more than a pipe holds: the output must be read while the input is written.
  std::string input;
  for (unsigned int i = 0; input.size() < 4000000; ++i)
    input += "line " + std::to_string(i) + " ';\"$x` \\\n";
  const sovs::ChildResult r = sovs::runChild({"cat"}, input, limits(60.));
  EXPECT_TRUE(r.ok()) << r.describe();
  EXPECT_EQ(r.out.size(), input.size());
  EXPECT_TRUE(r.out == input);
}

TEST(ChildProcess, AChildThatNeverReadsCannotBlockTheWriter)
{
  const std::string input(16 << 20, 'x');
  sovs::ChildProcess child({"sleep", "100"}, limits(100., 0.5));
  EXPECT_FALSE(child.write(input.data(), input.size()));
  const sovs::ChildResult r = child.finish();
  EXPECT_TRUE(r.timed_out);
  EXPECT_EQ(r.signal, SIGTERM);
}

TEST(ChildProcess, AChildThatClosesItsInputFailsTheWrite)
{
  const std::string input(16 << 20, 'x');
  sovs::ChildProcess child({"true"}, limits(60.));
  EXPECT_FALSE(child.write(input.data(), input.size()));
  const sovs::ChildResult r = child.finish();
  EXPECT_TRUE(r.ok()) << r.describe();
  EXPECT_FALSE(r.timed_out);
}

TEST(ChildProcess, AFloodOfOutputIsReadWithoutInput)
{
  const sovs::ChildResult r = sovs::runChild({"head", "-c", "10000000", "/dev/zero"}, "", limits(60.));
  EXPECT_TRUE(r.ok()) << r.describe();
  EXPECT_EQ(r.out.size(), 10000000u);
}

TEST(ChildProcess, AMissingProgramIsNamed)
{
  try {
    sovs::runChild({"sovs-no-such-program", "--version"});
    FAIL() << "a missing program was started";
  } catch (const vpException &e) {
    EXPECT_EQ(e.getCode(), vpException::ioError);
    EXPECT_NE(std::string(e.getMessage()).find("'sovs-no-such-program' is not found in the PATH"), std::string::npos)
        << e.getMessage();
  }
  try {
    sovs::runChild({"/nonexistent/sovs-no-such-program"});
    FAIL() << "a missing program was started";
  } catch (const vpException &e) {
    EXPECT_EQ(e.getCode(), vpException::ioError);
    EXPECT_NE(std::string(e.getMessage()).find("no program '/nonexistent/sovs-no-such-program'"), std::string::npos)
        << e.getMessage();
  }
  EXPECT_EQ(sovs::findProgram("sovs-no-such-program"), "");
  EXPECT_NE(sovs::findProgram("cat"), "");
  EXPECT_EQ(sovs::findProgram("/"), "") << "a folder is not a program";
}

TEST(ChildProcess, ArgumentsArePassedLiterally)
{
  vpIoTools::remove(work);
  vpIoTools::makeDirectory(work);
  const std::string touched = work + "/F";
  const std::string argument = "x';touch " + touched + ";' \"$(touch " + touched + ")\" `touch " + touched + "` *";
  const sovs::ChildResult r = sovs::runChild({"printf", "%s", argument});
  EXPECT_TRUE(r.ok()) << r.describe();
  EXPECT_EQ(r.out, argument);
  EXPECT_FALSE(vpIoTools::checkFilename(touched)) << "an argument was run by a shell";
}

TEST(ChildProcess, AnInterruptionStopsTheChild)
{
  sovs::ChildProcess child({"sleep", "100"}, limits(100.));
  sovs::interruptChildren();
  const sovs::ChildResult r = child.finish();
  EXPECT_TRUE(r.interrupted);
  EXPECT_FALSE(r.timed_out);
  EXPECT_EQ(r.signal, SIGTERM);
  // A child started after the interruption runs as usual.
  EXPECT_TRUE(sovs::runChild({"true"}).ok());
}

TEST(ChildProcess, AChildStartedAfterAnInterruptionSinceItsBaselineIsStopped)
{
  sovs::ChildOptions o = limits(100.);
  o.interruption_baseline = static_cast<long>(sovs::interruptionCount());
  sovs::interruptChildren();
  const sovs::ChildResult r = sovs::runChild({"sleep", "100"}, "", o);
  EXPECT_TRUE(r.interrupted);
  EXPECT_EQ(r.signal, SIGTERM);
}

TEST(ChildProcess, AGraceLetsTheChildFinish)
{
  // cat ends as soon as its input is closed, well within the grace after the interruption.
  sovs::ChildOptions o = limits(100.);
  o.interrupt_grace = 60.;
  sovs::ChildProcess child({"cat"}, o);
  sovs::interruptChildren();
  EXPECT_TRUE(child.write("abc", 3));
  const sovs::ChildResult r = child.finish();
  EXPECT_TRUE(r.ok()) << r.describe();
  EXPECT_FALSE(r.interrupted);
  EXPECT_EQ(r.out, "abc");
}

TEST(ChildProcess, TheWholeProcessGroupIsStopped)
{
  // sh prints the process id of its background sleep, then waits for it; both are stopped at the limit.
  sovs::ChildProcess child({"sh", "-c", "sleep 100 & echo $!; wait"}, limits(1.));
  const sovs::ChildResult r = child.finish();
  EXPECT_TRUE(r.timed_out);
  const long grandchild = std::atol(r.out.c_str());
  ASSERT_GT(grandchild, 0) << r.out;
  // The signals are sent when finish() returns; the grandchild, which nobody here waits for, ends when the system
  // gets to it.
  bool gone = ended(grandchild);
  for (int i = 0; i < 200 && !gone; ++i) {
    usleep(50000);
    gone = ended(grandchild);
  }
  EXPECT_TRUE(gone) << "the child's own child " << grandchild << " is still running 10 s after it was stopped";
}

TEST(ChildProcess, TheChildGetsNoOtherDescriptor)
{
  // A file opened without close-on-exec, as std::ofstream opens it, at descriptor 100.
  vpIoTools::makeDirectory(work);
  const int fd = open((work + "/open-file").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(dup2(fd, 100), 100);
  close(fd);
  const sovs::ChildResult r = sovs::runChild({"ls", "/proc/self/fd"});
  close(100);
  EXPECT_TRUE(r.ok()) << r.describe();
  std::istringstream listed(r.out);
  std::string entry;
  std::vector<std::string> fds;
  while (listed >> entry)
    fds.push_back(entry);
  EXPECT_NE(std::find(fds.begin(), fds.end(), "2"), fds.end()) << r.out;
  EXPECT_EQ(std::find(fds.begin(), fds.end(), "100"), fds.end()) << "descriptor 100 reached the child: " << r.out;
}

TEST(ChildProcess, BadLimitsAreRefused)
{
  for (double limit : {0., -1., std::nan("")}) {
    try {
      sovs::ChildProcess child({"true"}, limits(limit));
      FAIL() << "time limit " << limit << " accepted";
    } catch (const vpException &e) {
      EXPECT_EQ(e.getCode(), vpException::badValue);
      EXPECT_NE(std::string(e.getMessage()).find("ChildProcess::ChildProcess: time limit"), std::string::npos)
          << e.getMessage();
    }
  }
  EXPECT_THROW(sovs::ChildProcess child({}), vpException);
}
