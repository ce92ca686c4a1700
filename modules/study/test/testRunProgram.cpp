// SPDX-License-Identifier: GPL-3.0-or-later
// runProgram(): the exit status of the program's work, or EXIT_FAILURE and one line on stderr naming the program and
// what went wrong, whatever the work throws.
#include <cstdlib>
#include <new>
#include <stdexcept>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include <visp3/core/vpException.h>
#include <visp3/study/study.h>

namespace
{
// The exit status of runProgram("prog", body) and what it wrote on stderr.
template <typename F> std::pair<int, std::string> run(F body)
{
  testing::internal::CaptureStderr();
  const int status = sovs::study::runProgram("prog", body);
  return {status, testing::internal::GetCapturedStderr()};
}
} // namespace

TEST(RunProgram, ReturnsTheStatusOfTheWork)
{
  EXPECT_EQ(run([]() { return 0; }), std::make_pair(0, std::string()));
  EXPECT_EQ(run([]() { return 130; }), std::make_pair(130, std::string()));
}

TEST(RunProgram, AnExceptionIsOneLineAndAFailure)
{
  EXPECT_EQ(run([]() -> int { throw vpException(vpException::badValue, "--x 3 is out of bounds"); }),
            std::make_pair(EXIT_FAILURE, std::string("prog: --x 3 is out of bounds\n")));
  EXPECT_EQ(run([]() -> int { throw std::bad_alloc(); }),
            std::make_pair(EXIT_FAILURE, std::string("prog: out of memory\n")));
  EXPECT_EQ(run([]() -> int { throw std::runtime_error("no such thing"); }),
            std::make_pair(EXIT_FAILURE, std::string("prog: no such thing\n")));
  EXPECT_EQ(run([]() -> int { throw 42; }), std::make_pair(EXIT_FAILURE, std::string("prog: unexpected error\n")));
}
