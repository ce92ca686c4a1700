// SPDX-License-Identifier: GPL-3.0-or-later
/*
  Videos of the study's runs, made headless: sovs-experiments --video on a short section III run, checked with
  ffprobe and on the decoded frames; a section IV video shows the rendered tag; bad input gives a coded exception or
  a message and a failure exit status.
*/
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

#include <gtest/gtest.h>

#include <visp3/core/vpException.h>
#include <visp3/core/vpIoTools.h>

#include "video.h"

namespace
{
const std::string exe = SOVS_EXPERIMENTS_EXE;
const std::string work = SOVS_TEST_DIR;
const std::string fixed_run = "fixed-L1_SO_L1_Lv_noise0_seed1", real_run = "real-L1_SO_L1_fd_noise0_seed1";
const unsigned int width = 1280, height = 720;

// Runs a shell command; its standard output and error, and its exit status.
std::string shell(const std::string &command, int &status)
{
  std::string out;
  FILE *p = popen((command + " 2>&1").c_str(), "r");
  if (!p) {
    status = -1;
    return out;
  }
  char buffer[4096];
  size_t n;
  while ((n = fread(buffer, 1, sizeof(buffer), p)) > 0)
    out.append(buffer, n);
  const int rc = pclose(p);
  status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  return out;
}

std::string makeRun(const std::string &scenario, const std::string &options, const std::string &dir)
{
  vpIoTools::remove(dir);
  int status = 0;
  const std::string out = shell(exe + " --scenario " + scenario + " --controller SO --noise 0 " + options +
                                    " --no-plots --quiet --video --out " + dir,
                                status);
  EXPECT_EQ(status, 0) << out;
  return out;
}

// ffprobe's key=value lines for the video stream and the container.
std::string probe(const std::string &mp4)
{
  int status = 0;
  const std::string out = shell("ffprobe -v error -select_streams v:0 -count_frames -show_entries "
                                "stream=codec_name,width,height,nb_read_frames:format=duration -of "
                                "default=noprint_wrappers=1 " +
                                    mp4,
                                status);
  EXPECT_EQ(status, 0) << out;
  return out;
}

double field(const std::string &probed, const std::string &key)
{
  const size_t at = probed.find(key + "=");
  if (at == std::string::npos)
    return -1.;
  return std::atof(probed.c_str() + at + key.size() + 1);
}

// Every frame of a video, decoded by ffmpeg to grey levels.
std::vector<std::vector<unsigned char>> decode(const std::string &mp4)
{
  std::vector<std::vector<unsigned char>> frames;
  FILE *p = popen(("ffmpeg -v error -i " + mp4 + " -f rawvideo -pix_fmt gray -").c_str(), "r");
  if (!p)
    return frames;
  std::vector<unsigned char> frame(width * height);
  while (fread(frame.data(), 1, frame.size(), p) == frame.size())
    frames.push_back(frame);
  pclose(p);
  return frames;
}

// Fraction of the pixels of the arm's half (640x540, top left) whose grey level changed by more than 24.
double armChange(const std::vector<unsigned char> &a, const std::vector<unsigned char> &b)
{
  unsigned int n = 0;
  for (unsigned int v = 0; v < 540; ++v)
    for (unsigned int u = 0; u < 640; ++u)
      if (std::abs(a[v * width + u] - b[v * width + u]) > 24)
        ++n;
  return n / (640. * 540.);
}

// Copy of a CSV with its lines passed through a filter.
template <typename F> void rewrite(const std::string &from, const std::string &to, F filter)
{
  std::ifstream in(from);
  std::ofstream out(to);
  std::string line;
  for (size_t i = 0; std::getline(in, line); ++i)
    out << filter(i, line) << "\n";
}

class RunVideo : public ::testing::Test
{
protected:
  static void SetUpTestSuite()
  {
    // SO-PBVS from Table I: t_conv 1.7 s; at 4 s the error is 1e-5 of its start (critically damped, kp 11.56).
    makeRun("fixed-L1", "--duration 4", work + "/fixed");
  }
  const std::string csv = work + "/fixed/" + fixed_run + ".csv", mp4 = work + "/fixed/" + fixed_run + ".mp4";
};
} // namespace

TEST_F(RunVideo, FfprobeReportsFramesSizeAndDuration)
{
  ASSERT_TRUE(vpIoTools::checkFilename(mp4));
  const std::string p = probe(mp4);
  EXPECT_NE(p.find("codec_name=h264"), std::string::npos) << p;
  EXPECT_EQ(field(p, "width"), 1280.) << p;
  EXPECT_EQ(field(p, "height"), 720.) << p;
  // 0 to 4 s at 25 frames per second, both ends: 101 frames of 40 ms.
  EXPECT_EQ(field(p, "nb_read_frames"), 101.) << p;
  EXPECT_NEAR(field(p, "duration"), 4.04, 1e-3) << p;
  EXPECT_FALSE(vpIoTools::checkFilename(mp4 + ".ffmpeg.log")) << "ffmpeg's log is removed after a success";
}

TEST_F(RunVideo, TheArmMovesThenSettles)
{
  const std::vector<std::vector<unsigned char>> frames = decode(mp4);
  ASSERT_EQ(frames.size(), 101u);
  // 0.4 s and 1.4 s: the camera travels about 0.4 m between them and the links sweep across the picture (3 % of
  // the half changes). 1 % (3500 px) is about the area of one link at this framing: links must move by about their
  // own width to pass.
  const double moving = armChange(frames[10], frames[35]);
  // 3.96 s and 4 s: the camera moves by less than 0.01 mm (no pixel changes). 0.1 % (350 px) is a third of what a
  // one-pixel shift of the arm's outline changes; the encoder's noise stays below the 24-level threshold.
  const double settled = armChange(frames[99], frames[100]);
  std::cout << "changed pixels in the arm's half: " << 100 * moving << " % (0.4 s to 1.4 s), " << 100 * settled
            << " % (last two frames)" << std::endl;
  EXPECT_GT(moving, 0.01);
  EXPECT_LT(settled, 0.001);
}

TEST_F(RunVideo, OneFrameAsAnImage)
{
  const study::RunLog log(csv);
  study::VideoOptions options;
  options.model_file = std::string(SOVS_DATA_DIR) + "/kinova_gen3.xml";
  study::FrameComposer composer("fixed-L1", log, options);
  EXPECT_EQ(composer.frames(), 101u);
  EXPECT_EQ(composer.frameAt(1.0), 25u);
  EXPECT_EQ(composer.frameAt(99.), 100u);
  vpImage<vpRGBa> F;
  composer.compose(25, F);
  EXPECT_EQ(F.getWidth(), width);
  EXPECT_EQ(F.getHeight(), height);
  EXPECT_THROW(composer.compose(101, F), vpException);
}

TEST(RunVideoSectionIV, TheCameraViewShowsTheRenderedTag)
{
  makeRun("real-L1", "--edot fd --duration 2", work + "/real");
  const std::string mp4 = work + "/real/" + real_run + ".mp4";
  EXPECT_EQ(field(probe(mp4), "nb_read_frames"), 51.);
  const std::vector<std::vector<unsigned char>> frames = decode(mp4);
  ASSERT_FALSE(frames.empty());
  // The camera's view (640x360 from (640, 90)): the tag's black cells and white margin on the grey background.
  unsigned int dark = 0, bright = 0;
  for (unsigned int v = 90; v < 450; ++v)
    for (unsigned int u = 640; u < 1280; ++u) {
      dark += frames[0][v * width + u] < 50;
      bright += frames[0][v * width + u] > 200;
    }
  EXPECT_GT(dark, 100u);
  EXPECT_GT(bright, 100u);
}

TEST_F(RunVideo, ClearErrors)
{
  const std::string dir = work + "/input";
  vpIoTools::remove(dir);
  vpIoTools::makeDirectory(dir);
  study::VideoOptions options;
  options.model_file = std::string(SOVS_DATA_DIR) + "/kinova_gen3.xml";
  const std::string good = csv;
  const study::RunLog full(good);

  EXPECT_THROW(study::RunLog(dir + "/missing.csv"), vpException);

  // Without the err_r column: the composer names it.
  const std::string no_err_r = dir + "/no-err_r.csv";
  size_t drop = 0;
  rewrite(good, no_err_r, [&](size_t i, const std::string &line) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string x;
    while (std::getline(ss, x, ','))
      f.push_back(x);
    if (i == 0)
      drop = static_cast<size_t>(std::find(f.begin(), f.end(), "err_r") - f.begin());
    std::string out;
    for (size_t c = 0; c < f.size(); ++c)
      if (c != drop)
        out += (out.empty() ? "" : ",") + f[c];
    return out;
  });
  const study::RunLog log(no_err_r);
  try {
    study::FrameComposer composer("fixed-L1", log, options);
    FAIL() << "a run without err_r was accepted";
  } catch (const vpException &e) {
    EXPECT_EQ(e.getCode(), vpException::badValue);
    EXPECT_NE(std::string(e.getMessage()).find("no column 'err_r'"), std::string::npos) << e.getMessage();
  }

  // A number that is not one: the line and the column are named.
  const std::string bad_number = dir + "/bad-number.csv";
  rewrite(good, bad_number, [](size_t i, const std::string &line) {
    const size_t second = line.find(',') + 1, third = line.find(',', second);
    return i == 5 ? line.substr(0, second) + "x" + line.substr(third) : line;
  });
  try {
    study::RunLog bad(bad_number);
    FAIL() << "a field 'x' was read as a number";
  } catch (const vpException &e) {
    EXPECT_NE(std::string(e.getMessage()).find("line 6"), std::string::npos) << e.getMessage();
    EXPECT_NE(std::string(e.getMessage()).find("'x' is not a number"), std::string::npos) << e.getMessage();
  }

  // A last line cut short, as an interrupted run leaves it: left out.
  const std::string cut = dir + "/cut.csv";
  rewrite(good, cut, [](size_t, const std::string &line) { return line; });
  std::ofstream(cut, std::ios::app) << "4.01,0.1,0.2";
  EXPECT_EQ(study::RunLog(cut).rows(), full.rows());

  // ffmpeg refusing the output: its own message comes back.
  try {
    std::atomic<bool> stop{false};
    study::writeVideo("fixed-L1", good, dir + "/out.not-a-video-format", options, stop);
    FAIL() << "ffmpeg's failure went unnoticed";
  } catch (const vpException &e) {
    EXPECT_EQ(e.getCode(), vpException::ioError);
    EXPECT_NE(std::string(e.getMessage()).find("ffmpeg failed"), std::string::npos) << e.getMessage();
  }

  // No ffmpeg in the PATH: --video says so before any run is made.
  int status = 0;
  const std::string out = shell(
      "env PATH=/nonexistent " + exe + " --scenario fixed-L1 --video --quiet --out " + dir + "/no-ffmpeg", status);
  EXPECT_NE(status, 0);
  EXPECT_NE(out.find("ffmpeg program, which is not in the PATH"), std::string::npos) << out;
  EXPECT_FALSE(vpIoTools::checkDirectory(dir + "/no-ffmpeg"));
}
