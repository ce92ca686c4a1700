// SPDX-License-Identifier: GPL-3.0-or-later
// The generated texture must decode, with ViSP's bundled apriltag 3, to the identifier it was built from.
#include <visp3/vision_sim/vpAprilTagTexture.h>

#include <gtest/gtest.h>

#include <visp3/core/vpException.h>
#include <visp3/detection/vpDetectorAprilTag.h>

namespace
{
// Pastes the texture in a larger white image so the detector sees the tag away from the image border.
vpImage<unsigned char> padded(const vpImage<unsigned char> &texture, unsigned int pad)
{
  vpImage<unsigned char> I(texture.getHeight() + 2 * pad, texture.getWidth() + 2 * pad, 255);
  for (unsigned int i = 0; i < texture.getHeight(); ++i) {
    for (unsigned int j = 0; j < texture.getWidth(); ++j) {
      I[i + pad][j + pad] = texture[i][j];
    }
  }
  return I;
}
} // namespace

TEST(vpAprilTagTexture, BitLayoutMatchesApriltag3Spiral)
{
  // apriltag 3 tag36h11 bit_x / bit_y tables (0-based inside the black border, plus one).
  const unsigned int bitX[36] = {1, 2, 3, 4, 5, 2, 3, 4, 3, 6, 6, 6, 6, 6, 5, 5, 5, 4,
                                 6, 5, 4, 3, 2, 5, 4, 3, 4, 1, 1, 1, 1, 1, 2, 2, 2, 3};
  const unsigned int bitY[36] = {1, 1, 1, 1, 1, 2, 2, 2, 3, 1, 2, 3, 4, 5, 2, 3, 4, 3,
                                 6, 6, 6, 6, 6, 5, 5, 5, 4, 6, 5, 4, 3, 2, 5, 4, 3, 4};
  for (unsigned int k = 0; k < 36; ++k) {
    unsigned int x = 0, y = 0;
    vpAprilTagTexture::getBitPosition(k, x, y);
    EXPECT_EQ(x, bitX[k]) << "bit " << k;
    EXPECT_EQ(y, bitY[k]) << "bit " << k;
  }
}

TEST(vpAprilTagTexture, GeometryOfTheTexture)
{
  vpAprilTagTexture texture(0, 4, 2);
  EXPECT_EQ(texture.getImage().getWidth(), 48u);
  EXPECT_EQ(texture.getImage().getHeight(), 48u);
  EXPECT_DOUBLE_EQ(texture.getExtentRatio(), 12.0 / 8.0);
  const vpImage<unsigned char> &I = texture.getImage();
  EXPECT_EQ(I[0][0], 255);   // margin
  EXPECT_EQ(I[8][8], 0);     // black border, top-left cell
  EXPECT_EQ(I[39][39], 0);   // black border, bottom-right cell
  EXPECT_EQ(I[40][40], 255); // margin again
}

TEST(vpAprilTagTexture, DetectedWithTheRightId)
{
  vpDetectorAprilTag detector(vpDetectorAprilTag::TAG_36h11);
  for (int id = 0; id < vpAprilTagTexture::getNbIds(); ++id) {
    for (unsigned int ppb : {3u, 8u}) {
      vpAprilTagTexture texture(id, ppb, 1);
      ASSERT_TRUE(detector.detect(padded(texture.getImage(), 20))) << "id " << id << " ppb " << ppb;
      ASSERT_EQ(detector.getNbObjects(), 1u);
      EXPECT_EQ(detector.getTagsId()[0], id) << "ppb " << ppb;
      EXPECT_EQ(detector.getMessage(0), "36h11 id: " + std::to_string(id));
    }
  }
}

TEST(vpAprilTagTexture, MirroredTextureIsNotDecoded)
{
  // A mirror image is not a valid tag36h11 code: guards against a transposed bit layout that still decodes.
  vpAprilTagTexture texture(5, 6, 1);
  vpImage<unsigned char> I = texture.getImage();
  vpImage<unsigned char> M(I.getHeight(), I.getWidth());
  for (unsigned int i = 0; i < I.getHeight(); ++i) {
    for (unsigned int j = 0; j < I.getWidth(); ++j) {
      M[i][j] = I[i][I.getWidth() - 1 - j];
    }
  }
  vpDetectorAprilTag detector(vpDetectorAprilTag::TAG_36h11);
  detector.detect(padded(M, 20));
  for (int id : detector.getTagsId()) {
    EXPECT_NE(id, 5);
  }
}

TEST(vpAprilTagTexture, BadInputsThrow)
{
  EXPECT_THROW(vpAprilTagTexture(-1), vpException);
  EXPECT_THROW((vpAprilTagTexture(vpAprilTagTexture::getNbIds())), vpException); // an expression, not a declaration
  EXPECT_THROW(vpAprilTagTexture(0, 0), vpException);
  EXPECT_THROW(vpAprilTagTexture(0, 4, 0), vpException);
  try {
    vpAprilTagTexture(99);
    FAIL() << "no exception";
  } catch (const vpException &e) {
    EXPECT_EQ(e.getCode(), vpException::badValue);
    EXPECT_NE(std::string(e.getMessage()).find("99"), std::string::npos) << e.getMessage();
  }
}
