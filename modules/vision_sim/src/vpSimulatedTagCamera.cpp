// SPDX-License-Identifier: GPL-3.0-or-later
#include <visp3/vision_sim/vpSimulatedTagCamera.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <visp3/core/vpException.h>
#include <visp3/core/vpImageFilter.h>
#include <visp3/core/vpMeterPixelConversion.h>
#include <visp3/core/vpPixelMeterConversion.h>
#include <visp3/core/vpRect.h>
#include <visp3/core/vpTriangle.h>

namespace
{
const double defaultTagSize = 0.06;     // m, black-border side; see the class documentation
const unsigned int maxImageSide = 8192; // px, guards against a width/height read from garbage
// A tag closer than this to the camera plane is not imaged: the pinhole model and the simulator's clipping
// degenerate there, and no real lens focuses that close.
const double minDepth = 0.01; // m
const unsigned int defaultSupersampling = 1;

// vpImage<unsigned char>::getValue(i, j) of ViSP 3.5 (bilinear, in 16-bit fixed point), inline, without its range
// checks and from the fixed-point coordinates y = i 2^16, x = j 2^16, for 0 <= i <= rows - 1 and 0 <= j <= cols - 1.
inline unsigned char interpolate(const vpImage<unsigned char> &I, int64_t y, int64_t x)
{
  const int64_t precision = 1 << 16;
  const int64_t rratio = y & 0xFFFF, cratio = x & 0xFFFF;
  const int64_t rfrac = precision - rratio, cfrac = precision - cratio;
  const int64_t x_ = x >> 16, y_ = y >> 16;
  const int64_t width = I.getWidth(), height = I.getHeight();
  const unsigned char *p = I.bitmap + y_ * width + x_;
  if (y_ + 1 < height && x_ + 1 < width) {
    return static_cast<unsigned char>(
        ((p[0] * rfrac + p[width] * rratio) * cfrac + (p[1] * rfrac + p[width + 1] * rratio) * cratio) >> 32);
  } else if (y_ + 1 < height) {
    return static_cast<unsigned char>((p[0] * rfrac + p[width] * rratio) >> 16);
  } else if (x_ + 1 < width) {
    return static_cast<unsigned char>((p[0] * cfrac + p[1] * cratio) >> 16);
  }
  return p[0];
}

// The columns [lo, hi] of one image row, narrowed to those where a + b u >= threshold.
void narrow(double a, double b, double threshold, double &lo, double &hi)
{
  if (b > 0.0) {
    lo = std::max(lo, (threshold - a) / b);
  } else if (b < 0.0) {
    hi = std::min(hi, (threshold - a) / b);
  } else if (a < threshold) {
    hi = lo - 1.0;
  }
}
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
      m_texelCorners(4), m_simulator(vpImageSimulator::GRAY_SCALED), m_background(128), m_blurSigma(0.0), m_noiseSigma(0.0), m_noise(),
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
  m_texelCorners[0].setWorldCoordinates(-a, -a, 0.0);
  m_texelCorners[1].setWorldCoordinates(a, -a, 0.0);
  m_texelCorners[2].setWorldCoordinates(a, a, 0.0);
  m_texelCorners[3].setWorldCoordinates(-a, a, 0.0);
  m_simulator.setInterpolationType(vpImageSimulator::BILINEAR_INTERPOLATION);
  m_simulator.init(m_texture.getImage(), m_texelCorners);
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
  std::fill(I.bitmap, I.bitmap + I.getSize(), m_background);

  bool inFront = true;
  for (const vpPoint &P : getTagCorners()) {
    vpPoint Pc = P;
    Pc.track(cMo);
    inFront = inFront && Pc.get_Z() > minDepth;
  }
  if (inFront) {
    if (m_supersampling == 1) {
      render(I, m_cam, cMo);
    } else {
      renderSupersampled(I, cMo);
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

// Draws the texture over I as vpImageSimulator does; through vpImageSimulator itself when the texture's plane is
// clipped by the camera's (a texture corner behind the camera), which mapTexture() leaves to it.
void vpSimulatedTagCamera::render(vpImage<unsigned char> &I, const vpCameraParameters &cam,
                                  const vpHomogeneousMatrix &cMo)
{
  if (!mapTexture(I, cam, cMo)) {
    m_simulator.setCameraPosition(cMo);
    m_simulator.getImage(I, cam);
  }
}

// vpImageSimulator::getImage() (ViSP 3.5, bilinear, grey levels) over the pixels that the texture can cover.
// vpImageSimulator tests every pixel of the texture's bounding box against the two triangles of its projection, then
// intersects the pixel's ray with the plane and interpolates the texel; its cost grows with that box. Here the same
// setup and the same texture mapping, with one division per pixel instead of three, give the same image
// (testSimulatedTagCamera compares them), but the pixels farther than a margin outside the projected quadrilateral
// are skipped, and those farther than it inside skip the triangle test, which they pass. The margin (1 px, more for a huge projection) dominates the 1e-5 tolerance of
// vpTriangle::inTriangle() in barycentric coordinates. Returns false, drawing nothing, when a texture corner is
// behind the camera.
bool vpSimulatedTagCamera::mapTexture(vpImage<unsigned char> &I, const vpCameraParameters &cam,
                                      const vpHomogeneousMatrix &cMo)
{
  if (cam.get_projModel() != vpCameraParameters::perspectiveProjWithoutDistortion) {
    return false;
  }
  // The texture's plane in its frame, as vpImageSimulator::init() computes it.
  vpColVector X[4];
  for (unsigned int k = 0; k < 4; ++k) {
    X[k].resize(3);
    X[k][0] = m_texelCorners[k].get_oX();
    X[k][1] = m_texelCorners[k].get_oY();
    X[k][2] = m_texelCorners[k].get_oZ();
  }
  vpColVector normal = vpColVector::crossProd(X[1] - X[0], X[3] - X[0]);
  normal = normal / normal.frobeniusNorm();
  const double norm_u = (X[1] - X[0]).frobeniusNorm(), norm_v = (X[3] - X[0]).frobeniusNorm();

  // The camera's view of it, as vpImageSimulator::setCameraPosition().
  vpRotationMatrix cRo;
  cMo.extract(cRo);
  const vpColVector normal_c = cRo * normal;
  std::vector<vpPoint> pt = m_texelCorners;
  for (vpPoint &P : pt) {
    P.track(cMo);
  }
  vpColVector e1(3), e2(3);
  e1[0] = pt[1].get_X() - pt[0].get_X();
  e1[1] = pt[1].get_Y() - pt[0].get_Y();
  e1[2] = pt[1].get_Z() - pt[0].get_Z();
  e2[0] = pt[2].get_X() - pt[1].get_X();
  e2[1] = pt[2].get_Y() - pt[1].get_Y();
  e2[2] = pt[2].get_Z() - pt[1].get_Z();
  const vpColVector face_normal = vpColVector::crossProd(e1, e2);
  if (!(pt[0].get_X() * face_normal[0] + pt[0].get_Y() * face_normal[1] + pt[0].get_Z() * face_normal[2] > 0)) {
    return true; // seen from behind
  }
  vpColVector cX[4];
  for (unsigned int k = 0; k < 4; ++k) {
    if (pt[k].get_Z() < 0) {
      return false;
    }
    vpColVector XH(4);
    XH[0] = X[k][0];
    XH[1] = X[k][1];
    XH[2] = X[k][2];
    XH[3] = 1.;
    const vpColVector cXH = cMo * XH;
    cX[k].resize(3);
    for (unsigned int c = 0; c < 3; ++c) {
      cX[k][c] = cXH[c] / cXH[3];
    }
  }
  const vpColVector base_u = cX[1] - cX[0], base_v = cX[3] - cX[0];
  const double distance = vpColVector::dotProd(normal_c, cX[1]);
  if (distance < 0) {
    return true;
  }
  vpImagePoint ip[4];
  for (unsigned int k = 0; k < 4; ++k) {
    ip[k].set_j(pt[k].get_x());
    ip[k].set_i(pt[k].get_y());
  }
  vpTriangle triangles[2] = {vpTriangle(ip[0], ip[1], ip[2]), vpTriangle(ip[0], ip[2], ip[3])};

  // The region of interest of vpImageSimulator::getRoi(), through a vpRect as there.
  const unsigned int width = I.getWidth(), height = I.getHeight();
  double top = height + 1, bottom = -1, right = -1, left = width + 1;
  double u[4], v[4];
  for (unsigned int k = 0; k < 4; ++k) {
    vpMeterPixelConversion::convertPoint(cam, pt[k].get_x(), pt[k].get_y(), u[k], v[k]);
    top = std::min(top, v[k]);
    bottom = std::max(bottom, v[k]);
    left = std::min(left, u[k]);
    right = std::max(right, u[k]);
  }
  top = top < 0 ? 0 : (top >= height ? height - 1 : top);
  bottom = bottom < 0 ? 0 : (bottom >= height ? height - 1 : bottom);
  left = left < 0 ? 0 : (left >= width ? width - 1 : left);
  right = right < 0 ? 0 : (right >= width ? width - 1 : right);
  vpRect roi;
  roi.setTop(top);
  roi.setBottom(bottom);
  roi.setLeft(left);
  roi.setRight(right);
  const unsigned int i_begin = static_cast<unsigned int>(roi.getTop()), i_end = static_cast<unsigned int>(roi.getBottom());
  const unsigned int j_begin = static_cast<unsigned int>(roi.getLeft()), j_end = static_cast<unsigned int>(roi.getRight());

  // Signed distance in px of a pixel (u, v) to the quadrilateral's edge k, positive inside: a_k + b_k u + c_k v.
  double a[4], b[4], c[4];
  double turn = 0.0, diameter = 0.0;
  for (unsigned int k = 0; k < 4; ++k) {
    const unsigned int l = (k + 1) % 4;
    turn += u[k] * v[l] - u[l] * v[k];
    for (unsigned int m = 0; m < 4; ++m) {
      diameter = std::max(diameter, std::hypot(u[m] - u[k], v[m] - v[k]));
    }
  }
  bool classify = std::isfinite(turn) && std::isfinite(diameter) && turn != 0.0;
  for (unsigned int k = 0; k < 4 && classify; ++k) {
    const unsigned int l = (k + 1) % 4;
    const double du = u[l] - u[k], dv = v[l] - v[k], length = std::hypot(du, dv);
    classify = length > 0.0;
    const double s = (turn > 0.0 ? 1.0 : -1.0) / length;
    a[k] = s * (dv * u[k] - du * v[k]);
    b[k] = -s * dv;
    c[k] = s * du;
  }
  const double margin = 1.0 + 1e-4 * diameter;

  // vpImageSimulator::getPixel(), rearranged: the ray through (x, y) meets the plane at depth
  // z = distance / (n . (x, y, 1)), and the texture coordinates there, in 16-bit fixed point as ViSP's bilinear
  // getValue() takes them, are linear in (x z, y z, z): per pixel one division, against three in getPixel().
  const vpImage<unsigned char> &texture = m_texture.getImage();
  const double fixed = 65536.0;
  const double ku = fixed * (texture.getWidth() - 1) / (norm_u * norm_u);
  const double kv = fixed * (texture.getHeight() - 1) / (norm_v * norm_v);
  const double n0 = normal_c[0], n1 = normal_c[1], n2 = normal_c[2];
  const double offset_u = ku * vpColVector::dotProd(cX[0], base_u), offset_v = kv * vpColVector::dotProd(cX[0], base_v);
  const double u_max = fixed * (texture.getWidth() - 1), v_max = fixed * (texture.getHeight() - 1);
  const double u0 = cam.get_u0(), v0 = cam.get_v0(), inv_px = cam.get_px_inverse(), inv_py = cam.get_py_inverse();
  const double au = ku * base_u[0], av = kv * base_v[0];
  double row_den = 0.0, row_u = 0.0, row_v = 0.0; // the terms in y of the current row
  auto texel = [&](double x, unsigned char *pixel) {
    const double z = distance / (n0 * x + row_den);
    const double tu = z * (au * x + row_u) - offset_u, tv = z * (av * x + row_v) - offset_v;
    if (tu > 0.0 && tv > 0.0 && tu < u_max && tv < v_max) {
      *pixel = interpolate(texture, static_cast<int64_t>(tv), static_cast<int64_t>(tu));
    }
  };
  for (unsigned int i = i_begin; i < i_end; ++i) {
    // Columns not surely outside: [near_lo, near_hi]; surely inside: [in_lo, in_hi].
    double near_lo = j_begin, near_hi = j_end - 1.0, in_lo = j_begin, in_hi = j_end - 1.0;
    if (classify) {
      for (unsigned int k = 0; k < 4; ++k) {
        narrow(a[k] + c[k] * i, b[k], -margin, near_lo, near_hi);
        narrow(a[k] + c[k] * i, b[k], margin, in_lo, in_hi);
      }
    } else {
      in_hi = in_lo - 1.0;
    }
    if (near_hi < near_lo) {
      continue;
    }
    const unsigned int j0 = static_cast<unsigned int>(std::ceil(near_lo)), j3 = static_cast<unsigned int>(near_hi) + 1;
    unsigned int j1 = j0, j2 = j0;
    if (in_lo <= in_hi) {
      j1 = std::max(j0, static_cast<unsigned int>(std::ceil(in_lo)));
      j2 = std::max(j1, std::min(j3, static_cast<unsigned int>(in_hi) + 1));
    }
    const double y = (i - v0) * inv_py;
    row_den = n1 * y + n2;
    row_u = ku * (base_u[1] * y + base_u[2]);
    row_v = kv * (base_v[1] * y + base_v[2]);
    unsigned char *row = I[i];
    auto tested = [&](unsigned int j) {
      const double x = (j - u0) * inv_px;
      vpImagePoint xy;
      xy.set_ij(y, x);
      if (triangles[0].inTriangle(xy) || triangles[1].inTriangle(xy)) {
        texel(x, row + j);
      }
    };
    for (unsigned int j = j0; j < j1; ++j) {
      tested(j);
    }
    // The inner span in two passes: the texture coordinates of the whole span (a loop the compiler vectorises),
    // then the texels.
    const unsigned int span = j2 - j1;
    if (m_spanU.size() < span) {
      m_spanU.resize(span);
      m_spanV.resize(span);
    }
    double *span_u = m_spanU.data(), *span_v = m_spanV.data();
    for (unsigned int k = 0; k < span; ++k) {
      const double x = (static_cast<double>(j1 + k) - u0) * inv_px;
      const double z = distance / (n0 * x + row_den);
      span_u[k] = z * (au * x + row_u) - offset_u;
      span_v[k] = z * (av * x + row_v) - offset_v;
    }
    for (unsigned int k = 0; k < span; ++k) {
      const double tu = span_u[k], tv = span_v[k];
      if (tu > 0.0 && tv > 0.0 && tu < u_max && tv < v_max) {
        row[j1 + k] = interpolate(texture, static_cast<int64_t>(tv), static_cast<int64_t>(tu));
      }
    }
    for (unsigned int j = j2; j < j3; ++j) {
      tested(j);
    }
  }
  return true;
}

// Renders at m_supersampling times the resolution and averages each block: the grey level of an edge pixel then
// follows the fraction of it the tag covers, as on a real sensor, instead of jumping at the pixel centre.
void vpSimulatedTagCamera::renderSupersampled(vpImage<unsigned char> &I, const vpHomogeneousMatrix &cMo)
{
  const unsigned int f = m_supersampling;
  const double fd = static_cast<double>(f);
  // Sub-pixel centres of output pixel u sit at f u + k, k in [0, f): their mean is f u + (f - 1) / 2.
  const vpCameraParameters camHigh(fd * m_cam.get_px(), fd * m_cam.get_py(), fd * m_cam.get_u0() + 0.5 * (fd - 1.0),
                                   fd * m_cam.get_v0() + 0.5 * (fd - 1.0));
  m_Ihigh.resize(f * m_height, f * m_width);
  std::fill(m_Ihigh.bitmap, m_Ihigh.bitmap + m_Ihigh.getSize(), m_background);
  render(m_Ihigh, camHigh, cMo);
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
