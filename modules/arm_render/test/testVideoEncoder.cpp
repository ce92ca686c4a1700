// SPDX-License-Identifier: GPL-3.0-or-later
/*
  vpVideoEncoder with the real ffmpeg: the frames written come back when the video is decoded, a frame of the wrong
  size or a call after finish() is refused and leaves the video as it was, bad arguments are refused before ffmpeg
  starts; isCompleteMp4() on boxes built by hand (32-bit, 64-bit and to-the-end sizes) and on a video cut short.
*/
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <visp3/arm_render/vpVideoEncoder.h>
#include <visp3/core/vpException.h>
#include <visp3/core/vpIoTools.h>

#include "../../sovs/test/sovsTestSupport.h"
#include "childProcess.h"

namespace
{
using sovs_test::throwsWith;

const std::string work = SOVS_TEST_DIR;
const unsigned int width = 64, height = 48;

// Frame i: red rising with u, green with v, blue with i.
vpImage<vpRGBa> frame(unsigned int i)
{
  vpImage<vpRGBa> F(height, width);
  for (unsigned int v = 0; v < height; ++v)
    for (unsigned int u = 0; u < width; ++u)
      F[v][u] = vpRGBa(static_cast<unsigned char>(4 * u), static_cast<unsigned char>(5 * v),
                       static_cast<unsigned char>(40 * i), 255);
  return F;
}

// The video decoded by ffmpeg, RGB, 3 bytes a pixel.
std::string decode(const std::string &mp4)
{
  const sovs::ChildResult r =
      sovs::runChild({"ffmpeg", "-loglevel", "error", "-i", mp4, "-f", "rawvideo", "-pix_fmt", "rgb24", "-"});
  EXPECT_TRUE(r.ok()) << r.describe() << ": " << r.err;
  return r.out;
}

// A video of frames 0 to n - 1 at 25 frames per second.
std::string writeVideo(const std::string &mp4, unsigned int n)
{
  vpVideoEncoder encoder(mp4, width, height, 25., 30.);
  for (unsigned int i = 0; i < n; ++i)
    encoder.write(frame(i));
  encoder.finish();
  return mp4;
}

std::string writeBytes(const std::string &path, const std::vector<unsigned char> &bytes)
{
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char *>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  return path;
}

// A box of 8 + n bytes, its size in 32 bits.
std::vector<unsigned char> box(const char *type, unsigned char n)
{
  std::vector<unsigned char> b = {0,
                                  0,
                                  0,
                                  static_cast<unsigned char>(8 + n),
                                  static_cast<unsigned char>(type[0]),
                                  static_cast<unsigned char>(type[1]),
                                  static_cast<unsigned char>(type[2]),
                                  static_cast<unsigned char>(type[3])};
  b.resize(8u + n, 0);
  return b;
}

std::vector<unsigned char> operator+(std::vector<unsigned char> a, const std::vector<unsigned char> &b)
{
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

class VideoEncoder : public ::testing::Test
{
protected:
  void SetUp() override
  {
    if (!vpVideoEncoder::isAvailable())
      GTEST_SKIP() << "no ffmpeg in the PATH";
    vpIoTools::makeDirectory(work);
  }
};
} // namespace

TEST_F(VideoEncoder, TheFramesWrittenComeBack)
{
  const std::string mp4 = writeVideo(work + "/frames.mp4", 5);
  EXPECT_TRUE(vpVideoEncoder::isCompleteMp4(mp4));
  const std::string rgb = decode(mp4);
  ASSERT_EQ(rgb.size(), 5u * width * height * 3);
  // H.264 at crf 20 with 4:2:0 chroma: each channel within 12 levels of what was written, on average.
  for (unsigned int i = 0; i < 5; ++i) {
    const vpImage<vpRGBa> F = frame(i);
    double error = 0.;
    for (unsigned int p = 0; p < width * height; ++p) {
      const unsigned char *c = reinterpret_cast<const unsigned char *>(rgb.data()) + 3 * (i * width * height + p);
      error += std::abs(c[0] - F.bitmap[p].R) + std::abs(c[1] - F.bitmap[p].G) + std::abs(c[2] - F.bitmap[p].B);
    }
    EXPECT_LT(error / (3. * width * height), 12.) << "frame " << i;
  }
}

TEST_F(VideoEncoder, AWrongFrameOrALateCallIsRefusedAndTheVideoGoesOn)
{
  const std::string mp4 = work + "/refused.mp4";
  vpVideoEncoder encoder(mp4, width, height, 10., 30.);
  encoder.write(frame(0));
  EXPECT_TRUE(throwsWith<vpException>([&]() { encoder.write(vpImage<vpRGBa>(height, width + 2)); },
                                      vpException::dimensionError, {"vpVideoEncoder::write", "66x48", "64x48"}));
  encoder.write(frame(1));
  encoder.finish();
  EXPECT_EQ(decode(mp4).size(), 2u * width * height * 3);
  EXPECT_TRUE(throwsWith<vpException>([&]() { encoder.write(frame(2)); }, vpException::notInitialized,
                                      {"vpVideoEncoder::write", mp4, "finished"}));
  EXPECT_TRUE(
      throwsWith<vpException>([&]() { encoder.finish(); }, vpException::notInitialized, {"vpVideoEncoder::finish"}));
}

TEST_F(VideoEncoder, BadArgumentsAreRefusedBeforeFfmpegStarts)
{
  const std::string mp4 = work + "/bad.mp4";
  vpIoTools::remove(mp4);
  EXPECT_TRUE(throwsWith<vpException>([&]() { vpVideoEncoder(work + "/bad.avi", width, height, 25., 30.); },
                                      vpException::badValue,
                                      {"vpVideoEncoder::vpVideoEncoder", "'" + work + "/bad.avi' is not a .mp4 file"}));
  EXPECT_FALSE(vpIoTools::checkFilename(work + "/bad.avi"));
  EXPECT_TRUE(throwsWith<vpException>([&]() { vpVideoEncoder(mp4, 63, height, 25., 30.); }, vpException::dimensionError,
                                      {"vpVideoEncoder::vpVideoEncoder", "63x48"}));
  EXPECT_TRUE(
      throwsWith<vpException>([&]() { vpVideoEncoder(mp4, 0, 0, 25., 30.); }, vpException::dimensionError, {"0x0"}));
  for (double fps : {0., 1e4, std::nan("")})
    EXPECT_TRUE(throwsWith<vpException>(
        [&]() { vpVideoEncoder(mp4, width, height, fps, 30.); }, vpException::badValue,
        {"vpVideoEncoder::vpVideoEncoder", "frames per second is out of bounds: 0.1 <= F <= 1000"}));
  EXPECT_TRUE(throwsWith<vpException>([&]() { vpVideoEncoder(mp4, width, height, 25., 0.); }, vpException::badValue,
                                      {"vpVideoEncoder::vpVideoEncoder", "time limit of 0 s"}));
  EXPECT_FALSE(vpIoTools::checkFilename(mp4));
  EXPECT_TRUE(throwsWith<vpException>([&]() { vpVideoEncoder(work + "/missing/a.mp4", width, height, 25., 30.); },
                                      vpException::ioError, {"cannot write '" + work + "/missing/a.mp4': no folder"}));

  const std::string path = std::getenv("PATH");
  setenv("PATH", "/nonexistent", 1);
  const bool available = vpVideoEncoder::isAvailable();
  bool refused = throwsWith<vpException>([&]() { vpVideoEncoder(mp4, width, height, 25., 30.); }, vpException::ioError,
                                         {"the ffmpeg program is not in the PATH"});
  setenv("PATH", path.c_str(), 1);
  EXPECT_FALSE(available);
  EXPECT_TRUE(refused);
  EXPECT_FALSE(vpIoTools::checkFilename(mp4));
}

TEST(CompleteMp4, BoxesThatCoverTheFileExactly)
{
  vpIoTools::makeDirectory(work);
  const std::vector<unsigned char> ftyp = box("ftyp", 8), moov = box("moov", 0);
  EXPECT_TRUE(vpVideoEncoder::isCompleteMp4(writeBytes(work + "/boxes.mp4", ftyp + moov + box("mdat", 4))));
  // mdat with a 64-bit size (1, then 8 bytes after the type), and with size 0: to the end of the file.
  std::vector<unsigned char> large = box("mdat", 12);
  large[3] = 1;
  large[15] = 20;
  EXPECT_TRUE(vpVideoEncoder::isCompleteMp4(writeBytes(work + "/large.mp4", ftyp + moov + large)));
  std::vector<unsigned char> to_end = box("mdat", 30);
  to_end[3] = 0;
  EXPECT_TRUE(vpVideoEncoder::isCompleteMp4(writeBytes(work + "/to-end.mp4", ftyp + moov + to_end)));

  // Cut short, one byte too many, ftyp not first, no moov, no mdat, empty, missing.
  const std::vector<unsigned char> whole = ftyp + moov + box("mdat", 4);
  EXPECT_FALSE(vpVideoEncoder::isCompleteMp4(
      writeBytes(work + "/cut.mp4", std::vector<unsigned char>(whole.begin(), whole.end() - 1))));
  EXPECT_FALSE(vpVideoEncoder::isCompleteMp4(writeBytes(work + "/long.mp4", whole + std::vector<unsigned char>{0})));
  EXPECT_FALSE(vpVideoEncoder::isCompleteMp4(writeBytes(work + "/moov-first.mp4", moov + ftyp + box("mdat", 4))));
  EXPECT_FALSE(vpVideoEncoder::isCompleteMp4(writeBytes(work + "/no-moov.mp4", ftyp + box("mdat", 4))));
  EXPECT_FALSE(vpVideoEncoder::isCompleteMp4(writeBytes(work + "/no-mdat.mp4", ftyp + moov)));
  EXPECT_FALSE(vpVideoEncoder::isCompleteMp4(writeBytes(work + "/empty.mp4", {})));
  EXPECT_FALSE(vpVideoEncoder::isCompleteMp4(work + "/missing.mp4"));
  // A box smaller than its header.
  std::vector<unsigned char> tiny = whole;
  tiny[16 + 3] = 4;
  EXPECT_FALSE(vpVideoEncoder::isCompleteMp4(writeBytes(work + "/tiny.mp4", tiny)));
}

TEST_F(VideoEncoder, AVideoCutShortIsNotComplete)
{
  const std::string mp4 = writeVideo(work + "/whole.mp4", 3);
  std::ifstream in(mp4, std::ios::binary);
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 100u);
  EXPECT_FALSE(vpVideoEncoder::isCompleteMp4(
      writeBytes(work + "/half.mp4", std::vector<unsigned char>(bytes.begin(), bytes.begin() + bytes.size() / 2))));
}
