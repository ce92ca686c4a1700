// SPDX-License-Identifier: GPL-3.0-or-later
#include <visp3/vision_sim/vpAprilTagTexture.h>

#include <visp3/core/vpException.h>

namespace
{
// tag36h11 codes of identifiers 0 to 15, as published with apriltag 3; the remaining 571 codes are not needed by
// this module and are left out rather than carried around unused.
const uint64_t tag36h11Codes[] = {0xd7e00984bULL, 0xdda664ca7ULL, 0xdc4a1c821ULL, 0xe17b470e9ULL,
                                  0xef91d01b1ULL, 0xf429cdd73ULL, 0x05da29225ULL, 0x1106cba43ULL,
                                  0x223bed79dULL, 0x21f51213cULL, 0x33eb19ca6ULL, 0x3f76eb0f8ULL,
                                  0x469a97414ULL, 0x45dcfe0b0ULL, 0x4a6465f72ULL, 0x51801db96ULL};

// Top-left quadrant of the apriltag 3 bit spiral, (column, row) inside the black border.
const unsigned int quadrantX[9] = {1, 2, 3, 4, 5, 2, 3, 4, 3};
const unsigned int quadrantY[9] = {1, 1, 1, 1, 1, 2, 2, 2, 3};

const unsigned char black = 0;
const unsigned char white = 255;
} // namespace

/*!
  Build the texture.

  \param tagId [in] : tag36h11 identifier, in [0, getNbIds()).
  \param pixelsPerBit [in] : side of one cell in pixels, at least 1.
  \param marginCells [in] : white cells around the black border, at least 1.

  \exception vpException::badValue when a parameter is out of range.
*/
vpAprilTagTexture::vpAprilTagTexture(int tagId, unsigned int pixelsPerBit, unsigned int marginCells)
    : m_tagId(tagId), m_pixelsPerBit(pixelsPerBit), m_marginCells(marginCells), m_I()
{
  if (pixelsPerBit < 1 || pixelsPerBit > 256) {
    throw vpException(vpException::badValue, "vpAprilTagTexture: pixelsPerBit %u is out of [1, 256]", pixelsPerBit);
  }
  if (marginCells < 1 || marginCells > 64) {
    throw vpException(vpException::badValue, "vpAprilTagTexture: marginCells %u is out of [1, 64]", marginCells);
  }
  build();
}

/*!
  36-bit tag36h11 code of \e tagId, most significant bit first in the drawing order.

  \exception vpException::badValue when \e tagId is not one of the stored identifiers.
*/
uint64_t vpAprilTagTexture::getCode(int tagId)
{
  if (tagId < 0 || tagId >= getNbIds()) {
    throw vpException(vpException::badValue, "vpAprilTagTexture: tag id %d is out of the stored range [0, %d]", tagId,
                      getNbIds() - 1);
  }
  return tag36h11Codes[tagId];
}

//! Number of tag36h11 identifiers whose code is stored, from 0.
int vpAprilTagTexture::getNbIds()
{
  return static_cast<int>(sizeof(tag36h11Codes) / sizeof(tag36h11Codes[0]));
}

/*!
  Data cell of bit \e k (0 = most significant of the 36).

  \param k [in] : bit index in [0, 36).
  \param x [out] : column in [1, 6], counted from the top-left corner of the black border.
  \param y [out] : row in [1, 6].
*/
void vpAprilTagTexture::getBitPosition(unsigned int k, unsigned int &x, unsigned int &y)
{
  if (k >= nbDataBits) {
    throw vpException(vpException::badValue, "vpAprilTagTexture: bit index %u is out of [0, %u)", k, nbDataBits);
  }
  x = quadrantX[k % 9];
  y = quadrantY[k % 9];
  for (unsigned int turn = 0; turn < k / 9; ++turn) {
    const unsigned int xTurned = blackBorderCells - 1 - y;
    y = x;
    x = xTurned;
  }
}

void vpAprilTagTexture::build()
{
  const uint64_t code = getCode(m_tagId);
  const unsigned int nbCells = getNbCells();
  // Cell grid first, then one resize-and-fill per cell: simpler than mapping pixels back to cells.
  vpImage<unsigned char> cells(nbCells, nbCells, white);
  for (unsigned int i = m_marginCells; i < m_marginCells + blackBorderCells; ++i) {
    for (unsigned int j = m_marginCells; j < m_marginCells + blackBorderCells; ++j) {
      cells[i][j] = black;
    }
  }
  for (unsigned int k = 0; k < nbDataBits; ++k) {
    unsigned int x = 0, y = 0;
    getBitPosition(k, x, y);
    if ((code >> (nbDataBits - 1 - k)) & 1ULL) {
      cells[m_marginCells + y][m_marginCells + x] = white;
    }
  }

  const unsigned int side = nbCells * m_pixelsPerBit;
  m_I.resize(side, side);
  for (unsigned int i = 0; i < side; ++i) {
    for (unsigned int j = 0; j < side; ++j) {
      m_I[i][j] = cells[i / m_pixelsPerBit][j / m_pixelsPerBit];
    }
  }
}
