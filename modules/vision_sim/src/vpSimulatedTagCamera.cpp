#include <visp3/vision_sim/vpSimulatedTagCamera.h>

#include <algorithm>
#include <cmath>

#include <visp3/core/vpException.h>
#include <visp3/core/vpImageFilter.h>
#include <visp3/core/vpMeterPixelConversion.h>

namespace
{
const double defaultTagSize = 0.06;     // m, black-border side; see the class documentation
const unsigned int maxImageSide = 8192; // px, guards against a width/height read from garbage
// A tag closer than this to the camera plane is not imaged: the pinhole model and the simulator's clipping
// degenerate there, and no real lens focuses that close.
const double minDepth = 0.01; // m
const unsigned int defaultSupersampling = 1;
} // namespace

//! Gen3 wrist colour camera at 1280x720 with tag36h11 id 0 of 0.06 m black-border side.
vpSimulatedTagCamera::vpSimulatedTagCamera()
    : vpSimulatedTagCamera(getGen3ColorCamera720p(), gen3Width, gen3Height, defaultTagSize)
{
}

/*!
  \param cam [in] : intrinsic parameters of the rendering camera, without distortion.
  \param width [in] : image width in px.
  \param height [in] : image height in px.
  \param tagSize [in] : black-border side in m, > 0.
  \param tagId [in] : tag36h11 identifier.
  \param pixelsPerBit [in] : texture resolution. With bilinear interpolation a texel edge becomes a ramp one texel
  wide; 8 keeps that ramp under 5 px at 0.2 m for a 0.06 m tag while the texture stays 80x80.

  \exception vpException::badValue when the tag size is not positive and finite or the image size is 0 or larger
  than 8192.
*/
vpSimulatedTagCamera::vpSimulatedTagCamera(const vpCameraParameters &cam, unsigned int width, unsigned int height,
                                           double tagSize, int tagId, unsigned int pixelsPerBit)
    : m_cam(cam), m_width(width), m_height(height), m_tagSize(tagSize), m_texture(tagId, pixelsPerBit, 1),
      m_simulator(vpImageSimulator::GRAY_SCALED), m_background(128), m_blurSigma(0.0), m_noiseSigma(0.0), m_noise(),
      m_supersampling(defaultSupersampling), m_Ihigh()
{
  if (!(std::isfinite(tagSize) && tagSize > 0.0)) {
    throw vpException(vpException::badValue, "vpSimulatedTagCamera: tag size %g m must be > 0", tagSize);
  }
  if (width == 0 || height == 0 || width > maxImageSide || height > maxImageSide) {
    throw vpException(vpException::badValue, "vpSimulatedTagCamera: image size %ux%u is out of [1, %u]", width, height,
                      maxImageSide);
  }
  if (!(cam.get_px() > 0.0 && cam.get_py() > 0.0)) {
    throw vpException(vpException::badValue, "vpSimulatedTagCamera: focal lengths px=%g py=%g must be > 0",
                      cam.get_px(), cam.get_py());
  }

  // Texel-centre corners: see the class documentation for why the square is shrunk by (N-1)/N.
  const double N = static_cast<double>(m_texture.getImage().getWidth());
  const double a = 0.5 * m_tagSize * m_texture.getExtentRatio() * (N - 1.0) / N;
  std::vector<vpPoint> X(4);
  X[0].setWorldCoordinates(-a, -a, 0.0);
  X[1].setWorldCoordinates(a, -a, 0.0);
  X[2].setWorldCoordinates(a, a, 0.0);
  X[3].setWorldCoordinates(-a, a, 0.0);
  m_simulator.setInterpolationType(vpImageSimulator::BILINEAR_INTERPOLATION);
  m_simulator.init(m_texture.getImage(), X);
}

//! Kinova Gen3 colour camera, 1280x720 stream, ros_kortex_vision calibration (distortion coefficients all 0).
vpCameraParameters vpSimulatedTagCamera::getGen3ColorCamera720p()
{
  return vpCameraParameters(1297.672904, 1298.631344, 620.914026, 238.280325);
}

/*!
  Throw when \e cMo has a non-finite element or is not a rigid transformation.

  \param cMo [in] : pose to check.
  \param who [in] : name of the caller, put at the head of the message.
*/
void vpSimulatedTagCamera::checkPose(const vpHomogeneousMatrix &cMo, const char *who)
{
  for (unsigned int i = 0; i < 4; ++i) {
    for (unsigned int j = 0; j < 4; ++j) {
      if (!std::isfinite(cMo[i][j])) {
        throw vpException(vpException::badValue, "%s: cMo[%u][%u] = %g is not finite", who, i, j, cMo[i][j]);
      }
    }
  }
  if (!cMo.isAnHomogeneousMatrix(1e-6)) {
    throw vpException(vpException::badValue, "%s: cMo is not a rigid transformation (R not orthonormal to 1e-6)", who);
  }
}

/*!
  Render the image seen from \e cMo: the tag on a uniform background, then the optional blur and noise.

  \param I [out] : image, resized to the camera's width and height.
  \param cMo [in] : pose of the tag frame in the camera frame.

  \exception vpException::badValue when \e cMo is not a finite rigid transformation.
*/
void vpSimulatedTagCamera::acquire(vpImage<unsigned char> &I, const vpHomogeneousMatrix &cMo)
{
  checkPose(cMo, "vpSimulatedTagCamera::acquire");
  I.resize(m_height, m_width);
  I = m_background;

  bool inFront = true;
  for (const vpPoint &P : getTagCorners()) {
    vpPoint Pc = P;
    Pc.track(cMo);
    inFront = inFront && Pc.get_Z() > minDepth;
  }
  if (inFront) {
    m_simulator.setCameraPosition(cMo);
    if (m_supersampling == 1) {
      m_simulator.getImage(I, m_cam);
    } else {
      renderSupersampled(I);
    }
  }

  if (m_blurSigma > 0.0) {
    vpImage<double> Iblur;
    // Kernel of +-3 sigma, odd as vpImageFilter requires.
    const unsigned int size = 2 * static_cast<unsigned int>(std::ceil(3.0 * m_blurSigma)) + 1;
    vpImageFilter::gaussianBlur(I, Iblur, size, m_blurSigma);
    for (unsigned int k = 0; k < I.getSize(); ++k) {
      I.bitmap[k] = static_cast<unsigned char>(std::min(255.0, std::max(0.0, Iblur.bitmap[k] + 0.5)));
    }
  }
  if (m_noiseSigma > 0.0) {
    for (unsigned int k = 0; k < I.getSize(); ++k) {
      const double value = I.bitmap[k] + m_noise();
      I.bitmap[k] = static_cast<unsigned char>(std::min(255.0, std::max(0.0, value + 0.5)));
    }
  }
}

// Renders at m_supersampling times the resolution and averages each block: the grey level of an edge pixel then
// follows the fraction of it the tag covers, as on a real sensor, instead of jumping at the pixel centre.
void vpSimulatedTagCamera::renderSupersampled(vpImage<unsigned char> &I)
{
  const unsigned int f = m_supersampling;
  const double fd = static_cast<double>(f);
  // Sub-pixel centres of output pixel u sit at f u + k, k in [0, f): their mean is f u + (f - 1) / 2.
  const vpCameraParameters camHigh(fd * m_cam.get_px(), fd * m_cam.get_py(), fd * m_cam.get_u0() + 0.5 * (fd - 1.0),
                                   fd * m_cam.get_v0() + 0.5 * (fd - 1.0));
  m_Ihigh.resize(f * m_height, f * m_width);
  m_Ihigh = m_background;
  m_simulator.getImage(m_Ihigh, camHigh);
  const unsigned int area = f * f;
  for (unsigned int i = 0; i < m_height; ++i) {
    for (unsigned int j = 0; j < m_width; ++j) {
      unsigned int sum = 0;
      for (unsigned int a = 0; a < f; ++a) {
        const unsigned char *row = m_Ihigh[f * i + a] + f * j;
        for (unsigned int b = 0; b < f; ++b) {
          sum += row[b];
        }
      }
      I[i][j] = static_cast<unsigned char>((sum + area / 2) / area);
    }
  }
}

/*!
  The 4 outer corners of the black border in the tag frame, in m: top-left, top-right, bottom-right, bottom-left of
  the texture, i.e. \f$ (\mp s/2, \mp s/2, 0) \f$ going clockwise as seen by the camera.
*/
std::vector<vpPoint> vpSimulatedTagCamera::getTagCorners() const
{
  const double h = 0.5 * m_tagSize;
  std::vector<vpPoint> corners(4);
  corners[0].setWorldCoordinates(-h, -h, 0.0);
  corners[1].setWorldCoordinates(h, -h, 0.0);
  corners[2].setWorldCoordinates(h, h, 0.0);
  corners[3].setWorldCoordinates(-h, h, 0.0);
  return corners;
}

/*!
  Pixel projection of getTagCorners() seen from \e cMo, ViSP convention (integer coordinates at pixel centres).
*/
std::vector<vpImagePoint> vpSimulatedTagCamera::projectTagCorners(const vpHomogeneousMatrix &cMo) const
{
  checkPose(cMo, "vpSimulatedTagCamera::projectTagCorners");
  std::vector<vpImagePoint> ips;
  for (vpPoint P : getTagCorners()) {
    P.project(cMo);
    vpImagePoint ip;
    vpMeterPixelConversion::convertPoint(m_cam, P.get_x(), P.get_y(), ip);
    ips.push_back(ip);
  }
  return ips;
}

/*!
  True when the tag faces the camera and its 4 black-border corners lie in front of it and at least
  \e borderPixels inside the image.
*/
bool vpSimulatedTagCamera::isTagInView(const vpHomogeneousMatrix &cMo, double borderPixels) const
{
  checkPose(cMo, "vpSimulatedTagCamera::isTagInView");
  // z_o points into the tag: the face is seen when the camera centre is on the -z_o side of the plane.
  const vpHomogeneousMatrix oMc = cMo.inverse();
  if (oMc[2][3] >= 0.0) {
    return false;
  }
  for (vpPoint P : getTagCorners()) {
    P.track(cMo);
    if (P.get_Z() <= minDepth) {
      return false;
    }
    vpImagePoint ip;
    vpMeterPixelConversion::convertPoint(m_cam, P.get_x(), P.get_y(), ip);
    if (ip.get_u() < borderPixels || ip.get_v() < borderPixels || ip.get_u() > m_width - 1.0 - borderPixels ||
        ip.get_v() > m_height - 1.0 - borderPixels) {
      return false;
    }
  }
  return true;
}

/*!
  Gaussian blur applied after rendering, standard deviation \e sigma in px; 0 disables it.
*/
void vpSimulatedTagCamera::setBlur(double sigma)
{
  if (!(std::isfinite(sigma) && sigma >= 0.0 && sigma <= 20.0)) {
    throw vpException(vpException::badValue, "vpSimulatedTagCamera: blur sigma %g px is out of [0, 20]", sigma);
  }
  m_blurSigma = sigma;
}

/*!
  Zero-mean Gaussian grey-level noise added after rendering and blur, standard deviation \e sigma in grey levels;
  0 disables it. The sequence restarts from \e seed, so a run is reproducible.
*/
void vpSimulatedTagCamera::setNoise(double sigma, long seed)
{
  if (!(std::isfinite(sigma) && sigma >= 0.0 && sigma <= 128.0)) {
    throw vpException(vpException::badValue, "vpSimulatedTagCamera: noise sigma %g is out of [0, 128]", sigma);
  }
  m_noiseSigma = sigma;
  m_noise = vpGaussRand(sigma, 0.0, seed);
}

/*!
  Render at \e factor times the resolution and average factor x factor blocks (area sampling); 1 renders directly.
*/
void vpSimulatedTagCamera::setSupersampling(unsigned int factor)
{
  if (factor < 1 || factor > 8) {
    throw vpException(vpException::badValue, "vpSimulatedTagCamera: supersampling %u is out of [1, 8]", factor);
  }
  m_supersampling = factor;
}
