// SPDX-License-Identifier: GPL-3.0-or-later
/*!
  \file vpSimulatedTagCamera.h
  \brief Camera that renders a tag36h11 AprilTag seen from a given pose.
*/
#ifndef vpSimulatedTagCamera_h
#define vpSimulatedTagCamera_h

#include <vector>

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpGaussRand.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpImage.h>
#include <visp3/core/vpImagePoint.h>
#include <visp3/core/vpPoint.h>
#include <visp3/robot/vpImageSimulator.h>
#include <visp3/vision_sim/vpAprilTagTexture.h>

/*!
  \class vpSimulatedTagCamera
  \ingroup group_vision_sim

  \brief Renders what a pinhole camera sees of a planar AprilTag: the image a real wrist camera would deliver.

  The tag frame \f$ \mathcal{F}_o \f$ has its origin at the tag centre, \f$ x_o \f$ along the texture's columns,
  \f$ y_o \f$ along its rows and \f$ z_o = x_o \times y_o \f$ into the tag, away from the printed face. It is the
  frame vpDetectorAprilTag returns with setZAlignedWithCameraAxis(true): \f$ {}^c\mathbf{M}_o = \mathbf{I} \f$
  except \f$ {}^ct_{o,z} > 0 \f$ is the tag seen face-on and upright.

  The default camera is the Kinova Gen3 wrist colour sensor at 1280x720 (ros_kortex_vision calibration, no
  distortion): \f$ p_x = 1297.672904 \f$, \f$ p_y = 1298.631344 \f$, \f$ u_0 = 620.914026 \f$,
  \f$ v_0 = 238.280325 \f$ px. Note the principal point, 122 px above the image centre.

  <b>Tag size.</b> The size is the side of the black border in metres (what pose estimation needs); the white margin
  lies outside it. The default, 0.06 m, suits the paper's Table II (tag at (0.39, 0.10, -0.01) m, Rz(180 deg), in the
  base):
  - at the final pose, \f$ {}^{c^*}t_o = (-0.083, 0.018, 0.35) \f$ m, the black border stays in the 1280x720 view
    for sizes up to 0.164 m, with a margin of one cell up to 0.131 m;
  - at the initial pose, \f$ {}^{c}t_o = (0.092, 0.101, 0.317) \f$ m, the tag centre projects 63 px above the
    bottom edge of the image, so no tag larger than 0.028 m is entirely in view there, whatever the size chosen
    above it (at 640x480 tags up to 0.033 m are);
  - a smaller tag spans fewer pixels, so the same corner error in pixels tilts its pose more at range, while a
    0.08 m tag leaves the 720 px high image at 0.2 m and 40 deg of tilt.
  0.06 m stays in view from 0.2 m; testTagPoseAccuracy checks the pose it gives up to 0.8 m. Pass another size to the
  constructor when a scenario needs it.

  <b>Rendering.</b> The image is vpImageSimulator's, bilinear texture interpolation included, drawn over the pixels
  the tag can cover only, so that a tag close to the camera costs in proportion to its projected area and not to
  its bounding box (vpImageSimulator itself is used when a texture corner is behind the camera). vpImageSimulator
  maps the 3D corners it is given to the centres of the texture's corner pixels, so an \f$ N \f$-pixel texture
  spread over the physical square would show its \f$ N \f$ pixels on \f$ N-1 \f$ pixel pitches. The corners used
  are therefore those of the centres of the corner texels, the physical square shrunk by \f$ (N-1)/N \f$ about its
  centre; the rendered black border then lands on the projection of getTagCorners() (testSimulatedTagCamera checks
  the detected corners against it). Bilinear interpolation spreads each texture edge over one texel, which plays the
  part of the lens blur and carries the sub-pixel edge position; with the default 8 pixels per bit that ramp is 1.5
  to 6 px wide over 0.2 to 0.8 m. setSupersampling() averages f x f sub-pixels instead (area sampling), at f^2 times
  the render time; it is off by default. Optional Gaussian blur and seeded Gaussian grey-level noise approximate a
  real sensor.

  \code
  #include <visp3/vision_sim/vpSimulatedTagCamera.h>

  int main()
  {
    vpSimulatedTagCamera camera; // Gen3 1280x720, tag36h11 id 0, 0.06 m
    vpImage<unsigned char> I;
    camera.acquire(I, vpHomogeneousMatrix(0.0, 0.0, 0.35, 0.0, 0.0, 0.0));
    return camera.isTagInView(vpHomogeneousMatrix(0.0, 0.0, 0.35, 0.0, 0.0, 0.0)) ? 0 : 1;
  }
  \endcode
*/
class VISP_EXPORT vpSimulatedTagCamera
{
public:
  static constexpr unsigned int gen3Width = 1280; //!< Gen3 colour stream width used by default, in px.
  static constexpr unsigned int gen3Height = 720; //!< Gen3 colour stream height used by default, in px.

  //! Gen3 wrist colour camera at 1280x720, tag36h11 id 0 of 0.06 m black-border side, 8 texture pixels per bit.
  vpSimulatedTagCamera();
  /*!
    A camera of intrinsics \e cam and image size \e width x \e height px seeing the tag36h11 tag \e tagId of
    black-border side \e tagSize in m, its texture drawn with \e pixelsPerBit texture pixels per bit.
    Throws vpException::badValue for a size, id or intrinsic out of range.
  */
  vpSimulatedTagCamera(const vpCameraParameters &cam, unsigned int width, unsigned int height, double tagSize,
                       int tagId = 0, unsigned int pixelsPerBit = 8);

  //! Kinova Gen3 colour camera, 1280x720 stream (ros_kortex_vision calibration, no distortion).
  static vpCameraParameters getGen3ColorCamera720p();
  //! Throws vpException::badValue, naming \e who, when \e cMo is not finite or not a rigid transformation.
  static void checkPose(const vpHomogeneousMatrix &cMo, const char *who);

  //! Renders into \e I (resized to the camera's image) what the camera sees of the tag at pose \e cMo.
  void acquire(vpImage<unsigned char> &I, const vpHomogeneousMatrix &cMo);

  //! The four corners of the black border in the tag frame, in m: (-s/2, -s/2), (s/2, -s/2), (s/2, s/2), (-s/2, s/2).
  std::vector<vpPoint> getTagCorners() const;
  //! The projections in px of getTagCorners() at pose \e cMo.
  std::vector<vpImagePoint> projectTagCorners(const vpHomogeneousMatrix &cMo) const;
  //! True when the tag's face is seen at pose \e cMo with its four corners at least \e borderPixels inside the image.
  bool isTagInView(const vpHomogeneousMatrix &cMo, double borderPixels = 0.0) const;

  //! Grey level of the pixels the tag does not cover (default 128).
  void setBackgroundLevel(unsigned char level) { m_background = level; }
  //! Gaussian blur of standard deviation \e sigma in px after rendering (0: none, the default).
  void setBlur(double sigma);
  //! Gaussian grey-level noise of standard deviation \e sigma, from the random stream of \e seed (0: none).
  void setNoise(double sigma, long seed);
  //! Renders at \e factor times the resolution and averages each block (1: off, the default).
  void setSupersampling(unsigned int factor);
  //! The supersampling factor (1: off).
  unsigned int getSupersampling() const { return m_supersampling; }

  //! Intrinsic parameters of the rendering camera.
  const vpCameraParameters &getCameraParameters() const { return m_cam; }
  //! Image width in px.
  unsigned int getWidth() const { return m_width; }
  //! Image height in px.
  unsigned int getHeight() const { return m_height; }
  //! Black-border side in m.
  double getTagSize() const { return m_tagSize; }
  //! The tag36h11 id drawn.
  int getTagId() const { return m_texture.getTagId(); }
  //! The texture drawn on the tag.
  const vpAprilTagTexture &getTexture() const { return m_texture; }

private:
  void render(vpImage<unsigned char> &I, const vpCameraParameters &cam, const vpHomogeneousMatrix &cMo);
  bool mapTexture(vpImage<unsigned char> &I, const vpCameraParameters &cam, const vpHomogeneousMatrix &cMo);
  void renderSupersampled(vpImage<unsigned char> &I, const vpHomogeneousMatrix &cMo);

  vpCameraParameters m_cam;
  unsigned int m_width;
  unsigned int m_height;
  double m_tagSize;
  vpAprilTagTexture m_texture;
  std::vector<vpPoint> m_texelCorners; // tag frame, m: the 3D points of the texture's corner texel centres
  vpImageSimulator m_simulator;
  unsigned char m_background;
  double m_blurSigma;
  double m_noiseSigma;
  vpGaussRand m_noise;
  unsigned int m_supersampling;
  vpImage<unsigned char> m_Ihigh;
  std::vector<double> m_spanU, m_spanV; // texture coordinates of a row's pixels inside the tag, 2^-16 texel
};

#endif
