// SPDX-License-Identifier: GPL-3.0-or-later
/*!
  \file vpAprilTagTexture.h
  \brief Texture of a tag36h11 AprilTag generated from its family code.
*/
#ifndef vpAprilTagTexture_h
#define vpAprilTagTexture_h

#include <cstdint>

#include <visp3/core/vpImage.h>

/*!
  \class vpAprilTagTexture
  \ingroup group_vision_sim

  \brief Grey-level image of an AprilTag of the tag36h11 family, built from the 36-bit family code.

  The marker is a square of cells. From the outside in:
  - \e margin white cells (at least 1, the white border the detector needs to see the black quad),
  - 1 black border cell, whose outer edge is the tag size used by pose estimation (the "black-border side"),
  - 6x6 data cells: bit = 1 is white, bit = 0 is black.

  So the black border spans 8 cells and the texture \f$ 8 + 2\,m \f$ cells, each cell \e pixelsPerBit pixels wide.

  The data bits follow the apriltag 3 layout (the library ViSP bundles): bit \f$ k \f$ of the code, counted from
  the most significant of the 36 bits, is drawn at data cell \f$ (x_k, y_k) \f$, \f$ x \f$ the column and \f$ y \f$
  the row in \f$ [1, 6] \f$ inside the black border. The first 9 cells are the top-left quadrant
  \f[ (1,1)\,(2,1)\,(3,1)\,(4,1)\,(5,1)\,(2,2)\,(3,2)\,(4,2)\,(3,3) \f]
  and each following group of 9 is the previous one turned by a quarter turn clockwise about the centre,
  \f$ (x, y) \mapsto (7 - y,\, x) \f$. The codes of the first getNbIds() identifiers are stored.

  \code
  #include <visp3/vision_sim/vpAprilTagTexture.h>
  #include <visp3/detection/vpDetectorAprilTag.h>

  int main()
  {
    vpAprilTagTexture texture(3, 10, 2); // id 3, 10 pixels per cell, 2 white margin cells: 120x120 px
    vpDetectorAprilTag detector(vpDetectorAprilTag::TAG_36h11);
    detector.detect(texture.getImage());
    return detector.getTagsId().at(0) == 3 ? 0 : 1;
  }
  \endcode
*/
class VISP_EXPORT vpAprilTagTexture
{
public:
  static constexpr unsigned int nbDataBits = 36;      //!< Payload bits of a tag36h11 code.
  static constexpr unsigned int blackBorderCells = 8; //!< Cells spanned by the black border, data included.

  explicit vpAprilTagTexture(int tagId = 0, unsigned int pixelsPerBit = 8, unsigned int marginCells = 1);

  static uint64_t getCode(int tagId);
  static int getNbIds();
  static void getBitPosition(unsigned int k, unsigned int &x, unsigned int &y);

  //! Generated texture, (8 + 2 margin) x pixelsPerBit pixels square.
  const vpImage<unsigned char> &getImage() const { return m_I; }
  //! Cells along one side of the texture, margins included.
  unsigned int getNbCells() const { return blackBorderCells + 2 * m_marginCells; }
  //! Texture side divided by the black-border side: scales a physical tag size to the texture's extent.
  double getExtentRatio() const { return static_cast<double>(getNbCells()) / blackBorderCells; }
  //! White cells around the black border.
  unsigned int getMarginCells() const { return m_marginCells; }
  //! Side of one cell, in px.
  unsigned int getPixelsPerBit() const { return m_pixelsPerBit; }
  //! tag36h11 identifier drawn.
  int getTagId() const { return m_tagId; }

private:
  void build();

  int m_tagId;
  unsigned int m_pixelsPerBit;
  unsigned int m_marginCells;
  vpImage<unsigned char> m_I;
};

#endif
