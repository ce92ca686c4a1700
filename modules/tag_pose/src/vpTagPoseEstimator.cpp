// SPDX-License-Identifier: GPL-3.0-or-later
#include <visp3/tag_pose/vpTagPoseEstimator.h>

#include <cmath>
#include <map>

#include <visp3/core/vpException.h>
#include <visp3/core/vpMath.h>
#include <visp3/core/vpPixelMeterConversion.h>
#include <visp3/core/vpThetaUVector.h>
#include <visp3/vision/vpPose.h>

namespace
{
// tag36h11: the black border and the 6x6 data cells inside it span 8 cells; the family holds 587 codes.
const double borderCells = 8.0;
const int nbTag36h11Ids = 587;
// apriltag thresholds the decimated image in 4x4 tiles and reads past its buffers when a side has no whole tile.
const unsigned int thresholdTile = 4;

// The checks of the constructor's arguments run before the detector is built (its tag family tables take about
// 0.2 s), so that a bad argument fails at once.
// From 0.1 mm to 100 m: a 1e-300 m tag underflows the pose's SVD (GSL aborts), and no camera resolves the first.
double checkedTagSize(double tagSize)
{
  if (!(tagSize >= 1e-4 && tagSize <= 100.0)) {
    throw vpException(vpException::badValue, "vpTagPoseEstimator: tag size %g m must be in [0.0001, 100] m", tagSize);
  }
  return tagSize;
}

int checkedTagId(int tagId)
{
  if (tagId < 0 || tagId >= nbTag36h11Ids) {
    throw vpException(vpException::badValue, "vpTagPoseEstimator: tag id %d is not a tag36h11 id (0 to %d)", tagId,
                      nbTag36h11Ids - 1);
  }
  return tagId;
}

// apriltag's pose asserts (aborts) on non-finite intrinsics, on focal lengths of 1e6 px or a principal point 5e5 px
// away (its orthogonal iteration meets a singular matrix), and a negative focal length mirrors the pose. The bounds
// are those of real cameras: a focal length of 1 px (a pixel 45 deg wide) to 1e5 px, pixels at most 4 times higher
// than wide or the converse, a principal point within 1e5 px of the image origin.
const vpCameraParameters &checkedCamera(const vpCameraParameters &cam)
{
  if (cam.get_projModel() != vpCameraParameters::perspectiveProjWithoutDistortion) {
    throw vpException(vpException::badValue,
                      "vpTagPoseEstimator: camera model %d has distortion; give the intrinsics without distortion",
                      static_cast<int>(cam.get_projModel()));
  }
  const double px = cam.get_px(), py = cam.get_py(), u0 = cam.get_u0(), v0 = cam.get_v0();
  if (!(px >= 1.0 && px <= 1e5 && py >= 1.0 && py <= 1e5)) {
    throw vpException(vpException::badValue,
                      "vpTagPoseEstimator: focal lengths px = %g, py = %g px must be in [1, 1e5]", px, py);
  }
  if (!(py <= 4.0 * px && px <= 4.0 * py)) {
    throw vpException(vpException::badValue,
                      "vpTagPoseEstimator: focal lengths px = %g, py = %g px differ by more than a factor of 4", px,
                      py);
  }
  if (!(std::fabs(u0) <= 1e5 && std::fabs(v0) <= 1e5)) {
    throw vpException(vpException::badValue,
                      "vpTagPoseEstimator: principal point (%g, %g) px must be within 1e5 px of the image origin", u0,
                      v0);
  }
  return cam;
}
} // namespace

/*!
  \param tagSize [in] : black-border side in m, 0.0001 to 100.
  \param tagId [in] : tag36h11 identifier to follow, 0 to 586; other tags in the image are ignored.
  \param cam [in] : intrinsic parameters without distortion: px and py in [1, 1e5] px and within a factor of 4 of
  each other, u0 and v0 within 1e5 px of 0.

  \exception vpException::badValue when the tag size, the id or the intrinsics are not as above.
*/
vpTagPoseEstimator::vpTagPoseEstimator(double tagSize, int tagId, const vpCameraParameters &cam)
    : m_tagSize(checkedTagSize(tagSize)), m_tagId(checkedTagId(tagId)), m_cam(checkedCamera(cam)),
      m_detector(vpDetectorAprilTag::TAG_36h11, vpDetectorAprilTag::HOMOGRAPHY_VIRTUAL_VS), m_quadDecimate(2.0f),
      m_halfPixelCorrection(true), m_edgeRefinement(true), m_maxRotation(vpMath::rad(10.0)), m_maxTranslation(0.05),
      m_maxRejections(10), m_status(TAG_LOST), m_hasPose(false), m_nbLostSinceAccepted(0), m_nbRejections(0), m_cMo(),
      m_cMo_measured(), m_corners()
{
  m_detector.setZAlignedWithCameraAxis(true);
  m_detector.setAprilTagQuadDecimate(m_quadDecimate);
  m_detector.setAprilTagNbThreads(1);
}

/*!
  Detect the tag in \e I, estimate its pose and run the jump test (see the class documentation).

  \return the status of this frame, also given by getStatus().

  \exception vpException::dimensionError when a side of \e I is shorter than getMinImageSide().
*/
vpTagPoseEstimator::vpTagStatus vpTagPoseEstimator::track(const vpImage<unsigned char> &I)
{
  const unsigned int side = getMinImageSide();
  if (I.getWidth() < side || I.getHeight() < side) {
    throw vpException(vpException::dimensionError,
                      "vpTagPoseEstimator::track: image size %ux%u, the detector needs at least %ux%u at quad "
                      "decimation %g",
                      I.getWidth(), I.getHeight(), side, side, static_cast<double>(m_quadDecimate));
  }
  if (!measure(I)) {
    // The camera may move while the tag is out of sight, so each lost frame widens the next jump test.
    ++m_nbLostSinceAccepted;
    m_status = TAG_LOST;
    return m_status;
  }

  bool accept = !m_hasPose;
  if (m_hasPose) {
    const vpHomogeneousMatrix lastMmeasured = m_cMo.inverse() * m_cMo_measured;
    const double rotation = vpThetaUVector(lastMmeasured.getRotationMatrix()).getTheta();
    const double translation = (m_cMo_measured.getTranslationVector() - m_cMo.getTranslationVector()).frobeniusNorm();
    const double n = 1.0 + m_nbLostSinceAccepted;
    accept = rotation <= n * m_maxRotation && translation <= n * m_maxTranslation;
    if (!accept && m_maxRejections > 0 && m_nbRejections >= m_maxRejections) {
      accept = true;
    }
  }

  if (accept) {
    m_cMo = m_cMo_measured;
    m_hasPose = true;
    m_nbLostSinceAccepted = 0;
    m_nbRejections = 0;
    m_status = TAG_DETECTED;
  } else {
    ++m_nbRejections;
    m_status = TAG_REJECTED_JUMP;
  }
  return m_status;
}

bool vpTagPoseEstimator::measure(const vpImage<unsigned char> &I)
{
  if (!m_detector.detect(I)) {
    return false;
  }
  const std::vector<int> ids = m_detector.getTagsId();
  size_t index = ids.size();
  for (size_t k = 0; k < ids.size(); ++k) {
    if (ids[k] == m_tagId) {
      index = k;
      break;
    }
  }
  if (index == ids.size()) {
    return false;
  }

  vpHomogeneousMatrix cMo;
  if (!m_detector.getPose(index, m_tagSize, m_cam, cMo)) {
    return false;
  }
  // apriltag puts pixel centres at half-integers, ViSP at integers.
  m_corners = m_detector.getPolygon(index);
  for (vpImagePoint &ip : m_corners) {
    ip.set_uv(ip.get_u() - 0.5, ip.get_v() - 0.5);
  }

  if (m_edgeRefinement) {
    refineCorners(I);
  }
  if (m_halfPixelCorrection || m_edgeRefinement) {
    const std::map<int, double> sizes = {{m_tagId, m_tagSize}};
    std::vector<vpPoint> points = m_detector.getTagsPoints3D(std::vector<int>(1, m_tagId), sizes)[0];
    vpPose pose;
    for (size_t k = 0; k < points.size(); ++k) {
      double x = 0.0, y = 0.0;
      vpPixelMeterConversion::convertPoint(m_cam, m_corners[k], x, y);
      points[k].set_x(x);
      points[k].set_y(y);
      pose.addPoint(points[k]);
    }
    pose.computePose(vpPose::VIRTUAL_VS, cMo);
  }

  for (unsigned int i = 0; i < 3; ++i) {
    for (unsigned int j = 0; j < 4; ++j) {
      if (!std::isfinite(cMo[i][j])) {
        return false;
      }
    }
  }
  // A tag behind the camera is the pose solver failing (seen with extreme intrinsics), not a measurement.
  if (!(cMo[2][3] > 0.0)) {
    return false;
  }
  m_cMo_measured = cMo;
  return true;
}

namespace
{
// Bilinear grey level at (u, v); the caller keeps (u, v) at least one pixel inside the image.
double sampleBilinear(const vpImage<unsigned char> &I, double u, double v)
{
  const unsigned int j = static_cast<unsigned int>(u);
  const unsigned int i = static_cast<unsigned int>(v);
  const double a = u - j, b = v - i;
  return (1.0 - b) * ((1.0 - a) * I[i][j] + a * I[i][j + 1]) + b * ((1.0 - a) * I[i + 1][j] + a * I[i + 1][j + 1]);
}

// Total least squares line through points: returns a point on it and its unit direction.
bool fitLine(const std::vector<vpImagePoint> &points, vpImagePoint &p0, double &du, double &dv)
{
  if (points.size() < 3) {
    return false;
  }
  double mu = 0.0, mv = 0.0;
  for (const vpImagePoint &p : points) {
    mu += p.get_u();
    mv += p.get_v();
  }
  mu /= static_cast<double>(points.size());
  mv /= static_cast<double>(points.size());
  double suu = 0.0, suv = 0.0, svv = 0.0;
  for (const vpImagePoint &p : points) {
    suu += (p.get_u() - mu) * (p.get_u() - mu);
    suv += (p.get_u() - mu) * (p.get_v() - mv);
    svv += (p.get_v() - mv) * (p.get_v() - mv);
  }
  const double angle = 0.5 * std::atan2(2.0 * suv, suu - svv);
  du = std::cos(angle);
  dv = std::sin(angle);
  p0.set_uv(mu, mv);
  return true;
}
} // namespace

// apriltag's corners come from a line fit on the segmented quad boundary and are off by 0.1 to 0.3 px, which a
// fronto-parallel view turns into a degree of tilt error. Each black-border edge is re-located where the grey
// level crosses halfway between the black border and the white margin, along the normal, every pixel between the
// corners; a line is fitted to those points and adjacent lines are intersected.
void vpTagPoseEstimator::refineCorners(const vpImage<unsigned char> &I)
{
  const size_t nb = m_corners.size();
  if (nb != 4) {
    return;
  }
  const double margin = 2.0;
  std::vector<vpImagePoint> linePoint(4);
  std::vector<double> lineDu(4), lineDv(4);
  for (size_t k = 0; k < 4; ++k) {
    const vpImagePoint &c0 = m_corners[k];
    const vpImagePoint &c1 = m_corners[(k + 1) % 4];
    const double length = vpImagePoint::distance(c0, c1);
    // The black border is one eighth of the side: keep the scan inside it and inside the white margin.
    const double range = std::min(4.0, 0.3 * length / borderCells);
    if (range < 1.0) {
      return;
    }
    const double du = (c1.get_u() - c0.get_u()) / length, dv = (c1.get_v() - c0.get_v()) / length;
    double nu = -dv, nv = du;
    // Orient the normal outwards, away from the opposite corners.
    const vpImagePoint &c2 = m_corners[(k + 2) % 4];
    if ((c2.get_u() - c0.get_u()) * nu + (c2.get_v() - c0.get_v()) * nv > 0.0) {
      nu = -nu;
      nv = -nv;
    }
    std::vector<vpImagePoint> edge;
    const double step = 0.25;
    for (double t = 0.15 * length; t <= 0.85 * length; t += 1.0) {
      const double pu = c0.get_u() + t * du, pv = c0.get_v() + t * dv;
      const double uMin = std::min(pu - range * nu, pu + range * nu), uMax = std::max(pu - range * nu, pu + range * nu);
      const double vMin = std::min(pv - range * nv, pv + range * nv), vMax = std::max(pv - range * nv, pv + range * nv);
      if (uMin < margin || vMin < margin || uMax > I.getWidth() - margin || vMax > I.getHeight() - margin) {
        continue;
      }
      const double inside = sampleBilinear(I, pu - range * nu, pv - range * nv);
      const double outside = sampleBilinear(I, pu + range * nu, pv + range * nv);
      if (outside - inside < 20.0) {
        continue; // no contrast: occlusion or a glancing view
      }
      const double mid = 0.5 * (inside + outside);
      double previous = inside;
      for (double s = -range + step; s <= range + 1e-9; s += step) {
        const double value = sampleBilinear(I, pu + s * nu, pv + s * nv);
        if (value >= mid && previous < mid) {
          const double sCross = s - step * (value - mid) / (value - previous);
          vpImagePoint ip;
          ip.set_uv(pu + sCross * nu, pv + sCross * nv);
          edge.push_back(ip);
          break;
        }
        previous = value;
      }
    }
    if (!fitLine(edge, linePoint[k], lineDu[k], lineDv[k])) {
      return;
    }
  }
  // Corner k is where edge k-1 (ending at it) meets edge k (starting from it).
  std::vector<vpImagePoint> refined(4);
  for (size_t k = 0; k < 4; ++k) {
    const size_t a = (k + 3) % 4, b = k;
    const double det = lineDu[a] * (-lineDv[b]) - lineDv[a] * (-lineDu[b]);
    if (std::fabs(det) < 1e-6) {
      return;
    }
    const double ru = linePoint[b].get_u() - linePoint[a].get_u(), rv = linePoint[b].get_v() - linePoint[a].get_v();
    const double ta = (ru * (-lineDv[b]) - rv * (-lineDu[b])) / det;
    refined[k].set_uv(linePoint[a].get_u() + ta * lineDu[a], linePoint[a].get_v() + ta * lineDv[a]);
    if (vpImagePoint::distance(refined[k], m_corners[k]) > 2.0) {
      return; // the fit went astray; keep the detector's corners
    }
  }
  m_corners = refined;
}

//! Forget the last accepted pose: the next detection is accepted without the jump test.
void vpTagPoseEstimator::reset()
{
  m_hasPose = false;
  m_status = TAG_LOST;
  m_nbLostSinceAccepted = 0;
  m_nbRejections = 0;
}

/*!
  New intrinsics (a recalibrated or zoomed camera), checked as the constructor's; the last pose is forgotten
  (reset()), since it was measured with the old ones.
*/
void vpTagPoseEstimator::setCameraParameters(const vpCameraParameters &cam)
{
  m_cam = checkedCamera(cam);
  reset();
}

//! New black-border side in m, 0.0001 to 100; the last pose is forgotten (reset()).
void vpTagPoseEstimator::setTagSize(double tagSize)
{
  m_tagSize = checkedTagSize(tagSize);
  reset();
}

/*!
  \param maxRotationPerFrame [in] : largest accepted rotation between consecutive frames in rad, > 0.
  \param maxTranslationPerFrame [in] : largest accepted translation between consecutive frames in m, > 0.
*/
void vpTagPoseEstimator::setJumpThresholds(double maxRotationPerFrame, double maxTranslationPerFrame)
{
  if (!(std::isfinite(maxRotationPerFrame) && maxRotationPerFrame > 0.0)) {
    throw vpException(vpException::badValue, "vpTagPoseEstimator: max rotation per frame %g rad must be > 0",
                      maxRotationPerFrame);
  }
  if (!(std::isfinite(maxTranslationPerFrame) && maxTranslationPerFrame > 0.0)) {
    throw vpException(vpException::badValue, "vpTagPoseEstimator: max translation per frame %g m must be > 0",
                      maxTranslationPerFrame);
  }
  m_maxRotation = maxRotationPerFrame;
  m_maxTranslation = maxTranslationPerFrame;
}

//! Pose method of vpDetectorAprilTag, refined afterwards when the half-pixel correction is on.
void vpTagPoseEstimator::setPoseEstimationMethod(vpDetectorAprilTag::vpPoseEstimationMethod method)
{
  switch (method) {
  case vpDetectorAprilTag::HOMOGRAPHY:
  case vpDetectorAprilTag::HOMOGRAPHY_VIRTUAL_VS:
  case vpDetectorAprilTag::DEMENTHON_VIRTUAL_VS:
  case vpDetectorAprilTag::LAGRANGE_VIRTUAL_VS:
  case vpDetectorAprilTag::BEST_RESIDUAL_VIRTUAL_VS:
  case vpDetectorAprilTag::HOMOGRAPHY_ORTHOGONAL_ITERATION:
    m_detector.setAprilTagPoseEstimationMethod(method);
    return;
  }
  throw vpException(vpException::badValue,
                    "vpTagPoseEstimator: pose estimation method %d is not one of vpDetectorAprilTag's",
                    static_cast<int>(method));
}

/*!
  Decimation of the image used for quad detection (decoding and corner refinement use the full image), 1 to 16:
  beyond, a 1280x720 image is decimated below 80x45 px, where no tag36h11 quad is found.
*/
void vpTagPoseEstimator::setQuadDecimate(float quadDecimate)
{
  if (!(std::isfinite(quadDecimate) && quadDecimate >= 1.0f && quadDecimate <= 16.0f)) {
    throw vpException(vpException::badValue, "vpTagPoseEstimator: quad decimate %g must be in [1, 16]",
                      static_cast<double>(quadDecimate));
  }
  m_quadDecimate = quadDecimate;
  m_detector.setAprilTagQuadDecimate(quadDecimate);
}

/*!
  Smallest width and height track() accepts: one 4x4 threshold tile of apriltag after decimation,
  4 ceil(quad decimate) px (8 px at the default decimation 2).
*/
unsigned int vpTagPoseEstimator::getMinImageSide() const
{
  return thresholdTile * static_cast<unsigned int>(std::ceil(m_quadDecimate));
}

//! Threads used by the detector, >= 1.
void vpTagPoseEstimator::setNbThreads(int nbThreads)
{
  if (nbThreads < 1) {
    throw vpException(vpException::badValue, "vpTagPoseEstimator: %d threads, at least 1 needed", nbThreads);
  }
  m_detector.setAprilTagNbThreads(nbThreads);
}
