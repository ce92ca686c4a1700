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
  lies outside it. The default, 0.06 m, is a compromise measured on the paper's Table II camera poses with the tag at
  (0.39, 0.10, -0.01) m, Rz(180 deg), in the base (camera pose in the base taken as given, RPY read as extrinsic
  XYZ, which reproduces the table's \f$ {}^{c}t_o \f$ within 5 mm):
  - final pose, \f$ {}^{c^*}t_o = (-0.083, 0.018, 0.35) \f$ m: the black border stays in the 1280x720 view up to
    0.164 m, with a 1-cell margin up to 0.131 m;
  - initial pose, \f$ {}^{c}t_o = (0.092, 0.101, 0.317) \f$ m: the tag centre projects to \f$ v \approx 657 \f$ px,
    63 px above the bottom edge, so no tag larger than 0.028 m fits entirely; the Table II start is not a
    fully visible start at 1280x720 whatever the size (at 640x480 it is, up to 0.033 m).
  A small tag costs accuracy at range: over the sweep of vpTagPoseEstimator (0.2 to 0.8 m, tilts to 40 deg) the worst
  rotation error is 9.7 deg for 0.028 m, 3.8 deg for 0.04 m, 0.074 deg for 0.06 m; a 0.08 m tag, at 0.2 m and
  40 deg of tilt, leaves the 720 px high image. 0.06 m is the size that meets 3 mm / 0.5 deg up to 0.8 m and stays
  in view from 0.2 m, and keeps the desired view well inside the image. Pass
  another size to the constructor when a scenario needs it.

  <b>Rendering.</b> vpImageSimulator with bilinear texture interpolation. It maps the 3D corners it is given to the
  centres of the texture's corner pixels, so an \f$ N \f$-pixel texture spread over the physical square would show
  its \f$ N \f$ pixels on \f$ N-1 \f$ pixel pitches. The corners passed to it are therefore those of the centres
  of the corner texels, the physical square shrunk by \f$ (N-1)/N \f$ about its centre; the rendered black border
  then lands on the projection of getTagCorners(): detected corners are within 0.02 px of it, against 3.5 px at
  0.2 m without the correction (testSimulatedTagCamera). Bilinear interpolation spreads each texture edge over one
  texel, which plays the part of the lens blur and carries the sub-pixel edge position; with the default 8 pixels
  per bit that ramp is 1.5 to 6 px wide over 0.2 to 0.8 m. Coarser (4) or finer (16) textures made the frontal
  rotation error 6 times larger. setSupersampling() averages f x f sub-pixels instead (area sampling); it did not
  improve the pose and costs f^2 render time, so it is off by default. Optional Gaussian blur and seeded Gaussian
  grey-level noise approximate a real sensor.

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

  vpSimulatedTagCamera();
  vpSimulatedTagCamera(const vpCameraParameters &cam, unsigned int width, unsigned int height, double tagSize,
                       int tagId = 0, unsigned int pixelsPerBit = 8);

  static vpCameraParameters getGen3ColorCamera720p();
  static void checkPose(const vpHomogeneousMatrix &cMo, const char *who);

  void acquire(vpImage<unsigned char> &I, const vpHomogeneousMatrix &cMo);

  std::vector<vpPoint> getTagCorners() const;
  std::vector<vpImagePoint> projectTagCorners(const vpHomogeneousMatrix &cMo) const;
  bool isTagInView(const vpHomogeneousMatrix &cMo, double borderPixels = 0.0) const;

  void setBackgroundLevel(unsigned char level) { m_background = level; }
  void setBlur(double sigma);
  void setNoise(double sigma, long seed);
  void setSupersampling(unsigned int factor);
  unsigned int getSupersampling() const { return m_supersampling; }

  //! Intrinsic parameters of the rendering camera.
  const vpCameraParameters &getCameraParameters() const { return m_cam; }
  unsigned int getWidth() const { return m_width; }
  unsigned int getHeight() const { return m_height; }
  //! Black-border side in m.
  double getTagSize() const { return m_tagSize; }
  int getTagId() const { return m_texture.getTagId(); }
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
