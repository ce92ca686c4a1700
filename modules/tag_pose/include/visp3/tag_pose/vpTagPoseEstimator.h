// SPDX-License-Identifier: GPL-3.0-or-later
/*!
  \file vpTagPoseEstimator.h
  \brief AprilTag detection and pose with a guard against lost tags and pose flips.
*/
#ifndef vpTagPoseEstimator_h
#define vpTagPoseEstimator_h

#include <vector>

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpImage.h>
#include <visp3/core/vpImagePoint.h>
#include <visp3/detection/vpDetectorAprilTag.h>

/*!
  \class vpTagPoseEstimator
  \ingroup group_tag_pose

  \brief Measures \f$ {}^c\mathbf{M}_o \f$ of one tag36h11 tag per image and only lets plausible poses through.

  Each call to track() detects the tag of the configured id with vpDetectorAprilTag (z aligned with the camera
  axis, the frame of vpSimulatedTagCamera), estimates its pose and classifies the frame:
  - #TAG_DETECTED: the pose is accepted and becomes get_cMo();
  - #TAG_LOST: no tag of that id in the image (out of view, too small, occluded);
  - #TAG_REJECTED_JUMP: the tag is seen but its pose moved more than a frame can allow from the last accepted one,
    typically the planar-pose ambiguity flipping the tilt sign. The measurement is kept in getMeasured_cMo() for
    inspection only.

  In the last two cases get_cMo() still holds the last accepted pose, so a controller never receives a wild value;
  it reads getStatus() to decide whether to hold or extrapolate.

  <b>Jump test.</b> With \f$ n \f$ one plus the frames lost since the last accepted pose (the camera may have moved
  while the tag was out of sight; rejected frames do not widen the test), the measurement is rejected when
  \f[ \theta\left({}^c\mathbf{R}_{o,\mathrm{last}}^{\top}\, {}^c\mathbf{R}_o\right) > n\,\theta_{\max}
      \quad\text{or}\quad \|{}^ct_o - {}^ct_{o,\mathrm{last}}\| > n\, t_{\max}. \f]
  Defaults: \f$ \theta_{\max} = 10^\circ \f$ and \f$ t_{\max} = 0.05 \f$ m per frame, i.e. 200 deg/s and 1 m/s at
  the paper's 20 Hz, while a tilt flip of a 20 deg tilted tag moves the rotation by about 40 deg, twice the tilt, in
  one frame. After setMaxConsecutiveRejections() rejections in a row (default
  10, 0.5 s at 20 Hz; 0 never gives in) the next measurement is accepted anyway: a stable pose that the guard keeps
  refusing means the reference itself was wrong, and holding it forever would be worse.

  <b>Pose method.</b> apriltag 3 reports corners with pixel centres at half-integer coordinates, ViSP (and its
  camera calibration) at integers, so the detector's own pose is computed from corners off by (0.5, 0.5) px. The
  estimator shifts them back, re-locates each black-border edge to sub-pixel precision (the grey level halfway
  between border and margin along the normal, then a line fit) and refines the pose by virtual visual servoing
  (vpPose::VIRTUAL_VS) from the detector's HOMOGRAPHY_VIRTUAL_VS estimate. Each step addresses the weak point of
  planar tags, the fronto-parallel view: there a tilt is a second-order effect on the image (at 0.8 m a 0.5 deg tilt
  of a 0.06 m tag moves its corners by 0.03 px, below apriltag's 0.1 to 0.3 px corner error), and the bare
  homography or the orthogonal iteration can be several degrees off. testTagPoseAccuracy checks every method over
  0.2 to 0.8 m and tilts of 0 to 40 deg; setPoseEstimationMethod(), setHalfPixelCorrection() and setEdgeRefinement()
  select the others.

  <b>Detector settings.</b> Quads are searched on an image decimated by 2 (setQuadDecimate()); decoding and the edges
  use the full image, so the decimation shortens the search without coarsening the corners the pose is computed
  from. The detector runs on one thread by default (setNbThreads()), so that in a control loop that shares the
  processor with a simulator or a robot driver it does not compete with them for a second core.

  \code
  #include <iostream>
  #include <visp3/tag_pose/vpTagPoseEstimator.h>
  #include <visp3/vision_sim/vpSimulatedTagCamera.h>

  int main()
  {
    vpSimulatedTagCamera camera;
    vpTagPoseEstimator estimator(camera.getTagSize(), camera.getTagId(), camera.getCameraParameters());
    vpImage<unsigned char> I;
    camera.acquire(I, vpHomogeneousMatrix(0.0, 0.0, 0.35, 0.0, 0.0, 0.0));
    if (estimator.track(I) == vpTagPoseEstimator::TAG_DETECTED) {
      std::cout << estimator.get_cMo() << std::endl;
    }
    return 0;
  }
  \endcode
*/
class VISP_EXPORT vpTagPoseEstimator
{
public:
  //! Outcome of the last track() call.
  enum vpTagStatus {
    TAG_DETECTED,     //!< Tag found and its pose accepted.
    TAG_LOST,         //!< No tag of the configured id in the image; get_cMo() holds the last accepted pose.
    TAG_REJECTED_JUMP //!< Tag found but its pose jumped; get_cMo() holds the last accepted pose.
  };

  vpTagPoseEstimator(double tagSize, int tagId, const vpCameraParameters &cam);

  vpTagStatus track(const vpImage<unsigned char> &I);
  void reset();

  //! Last accepted pose of the tag in the camera frame; meaningful once hasPose() is true.
  const vpHomogeneousMatrix &get_cMo() const { return m_cMo; }
  //! Pose measured in the last frame where the tag was seen, accepted or not.
  const vpHomogeneousMatrix &getMeasured_cMo() const { return m_cMo_measured; }
  //! Black-border corners of the last frame where the tag was seen, ViSP pixel convention, detector order.
  const std::vector<vpImagePoint> &getCorners() const { return m_corners; }
  //! Outcome of the last track().
  vpTagStatus getStatus() const { return m_status; }
  //! True once a pose was accepted since construction or reset().
  bool hasPose() const { return m_hasPose; }
  //! Jumps rejected in a row since the last accepted pose.
  unsigned int getNbConsecutiveRejections() const { return m_nbRejections; }
  //! The detector, for settings this class does not wrap.
  vpDetectorAprilTag &getDetector() { return m_detector; }

  //! Recompute the pose from corners in ViSP's pixel convention (default on); getCorners() always uses it.
  void setHalfPixelCorrection(bool correct) { m_halfPixelCorrection = correct; }
  //! Re-locate the black-border edges to sub-pixel precision before the pose refinement (default on).
  void setEdgeRefinement(bool refine) { m_edgeRefinement = refine; }
  void setCameraParameters(const vpCameraParameters &cam);
  void setTagSize(double tagSize);
  void setJumpThresholds(double maxRotationPerFrame, double maxTranslationPerFrame);
  //! After \e n rejections in a row the next measurement is accepted (default 10; 0: never).
  void setMaxConsecutiveRejections(unsigned int n) { m_maxRejections = n; }
  void setPoseEstimationMethod(vpDetectorAprilTag::vpPoseEstimationMethod method);
  void setQuadDecimate(float quadDecimate);
  void setNbThreads(int nbThreads);
  unsigned int getMinImageSide() const;

private:
  bool measure(const vpImage<unsigned char> &I);
  void refineCorners(const vpImage<unsigned char> &I);

  double m_tagSize;
  int m_tagId;
  vpCameraParameters m_cam; // checked, with the tag size and id, before m_detector is built
  vpDetectorAprilTag m_detector;
  float m_quadDecimate;
  bool m_halfPixelCorrection;
  bool m_edgeRefinement;
  double m_maxRotation;    // rad per frame
  double m_maxTranslation; // m per frame
  unsigned int m_maxRejections;

  vpTagStatus m_status;
  bool m_hasPose;
  unsigned int m_nbLostSinceAccepted;
  unsigned int m_nbRejections;
  vpHomogeneousMatrix m_cMo;
  vpHomogeneousMatrix m_cMo_measured;
  std::vector<vpImagePoint> m_corners;
};

#endif
