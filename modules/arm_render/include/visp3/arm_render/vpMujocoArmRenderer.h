// SPDX-License-Identifier: GPL-3.0-or-later
/*!
  \file vpMujocoArmRenderer.h
  \brief Headless picture of an arm read from an MJCF file, rendered by MuJoCo through EGL.
*/
#ifndef vpMujocoArmRenderer_h
#define vpMujocoArmRenderer_h

#include <memory>
#include <string>
#include <vector>

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpColor.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpImage.h>
#include <visp3/core/vpImagePoint.h>
#include <visp3/core/vpRGBa.h>
#include <visp3/core/vpTranslationVector.h>

/*!
  \class vpMujocoArmRenderer
  \ingroup group_arm_render

  \brief Renders an arm at given joint positions, seen from a fixed viewpoint, with decorations (coordinate frames,
  lines, squares) drawn in the base frame: the picture of a run, without a display.

  The arm is the MJCF file's own geometry, lights and materials; the base frame \f$\mathcal{F}_b\f$ is the file's
  world frame. The picture is rendered by MuJoCo's OpenGL renderer into an offscreen buffer of an OpenGL
  context that the class creates itself with EGL, on Mesa's surfaceless platform when it exists (software
  rendering by llvmpipe when the machine has no GPU), so no X server or window is needed. MuJoCo 2.2 loads its
  OpenGL entry points with the first of \c eglGetProcAddress, \c OSMesaGetProcAddress and \c glXGetProcAddressARB
  that the process exports; this library links EGL, so it is EGL's, which match the context made here. Software
  rendering fills pixels on the CPU: multisampling and shadows, which would each cost more than the rest of the
  picture, are off, and the sky is a gradient painted where nothing was drawn rather than MuJoCo's skybox.

  The viewpoint is MuJoCo's free camera: a point looked at, \f${^b}{\bf p}_{look}\f$, a distance, an azimuth
  \f$\alpha\f$ about \f$z_b\f$ and an elevation \f$\epsilon\f$ above the \f$(x_b, y_b)\f$ plane. The camera looks
  along \f${\bf f} = (\cos\epsilon\cos\alpha, \cos\epsilon\sin\alpha, \sin\epsilon)\f$ from
  \f${^b}{\bf p}_{look} - d\,{\bf f}\f$, with the vertical field of view of the file's \c visual/global/fovy.
  fitViewpoint() chooses the point and the distance that keep a whole motion in the picture.

  Decorations (frames, lines, squares, a floor) stay until clearDecorations(). A frame is drawn as three arrows,
  \f$x\f$ red, \f$y\f$ green, \f$z\f$ blue. project() gives the pixel where a point of the base frame appears, to label
  it in the image.

  One OpenGL context per object; the methods that render must be called from the thread that built the object.

  \code
  #include <visp3/io/vpImageIo.h>
  #include <visp3/arm_render/vpMujocoArmRenderer.h>

  int main()
  {
    vpMujocoArmRenderer renderer(vpArmDescription::gen3().model_file, 640, 540);
    vpColVector q(7, 0.);
    q[1] = 0.26, q[3] = -2.27, q[5] = 0.96; // rad
    renderer.setJointPositions(q);
    renderer.fitViewpoint({q}, {}, vpMath::rad(135), vpMath::rad(-20));
    renderer.addFrame(vpHomogeneousMatrix(0.1, 0.0, 1.0, 0., 0., 0.), 0.1); // a frame 1 m above the base
    vpImage<vpRGBa> I;
    renderer.render(I);
    vpImageIo::write(I, "arm.png");
  }
  \endcode
*/
class VISP_EXPORT vpMujocoArmRenderer
{
public:
  /*!
    Loads the arm and creates the OpenGL context and the offscreen buffer.
    \param mjcf_file [in] : Path to the MJCF file.
    \param width, height [in] : Size of the pictures, in pixels, each at least 16.
    \exception vpException::ioError : The file cannot be read or compiled.
    \exception vpException::badValue : A size is below 16 pixels.
    \exception vpException::fatalError : No EGL display, configuration or OpenGL context could be made, or the
    context lacks what MuJoCo needs (OpenGL 1.5 and framebuffer objects); the message says which.
  */
  vpMujocoArmRenderer(const std::string &mjcf_file, unsigned int width, unsigned int height);
  ~vpMujocoArmRenderer();
  vpMujocoArmRenderer(const vpMujocoArmRenderer &) = delete;
  vpMujocoArmRenderer &operator=(const vpMujocoArmRenderer &) = delete;

  //! Number of joint positions of the model (the size setJointPositions() expects).
  unsigned int nq() const;
  //! Width of the pictures (px).
  unsigned int getWidth() const { return m_width; }
  //! Height of the pictures (px).
  unsigned int getHeight() const { return m_height; }

  /*!
    Places the arm.
    \param q [in] : Joint positions (rad or m), size nq().
    \exception vpException::dimensionError : Wrong size.
    \exception vpException::badValue : A value is not finite.
  */
  void setJointPositions(const vpColVector &q);

  /*!
    Sets the viewpoint.
    \param b_lookat [in] : Point looked at, base frame (m).
    \param distance [in] : From the camera to that point (m), > 0.
    \param azimuth, elevation [in] : Direction of view (rad), see the class description.
    \exception vpException::badValue : Non-finite value or distance <= 0.
  */
  void setViewpoint(const vpTranslationVector &b_lookat, double distance, double azimuth, double elevation);

  /*!
    Sets the viewpoint that sees, from the given direction, every body origin of the arm at each of the joint
    positions \e q_samples, and every point of \e b_points, with a margin for the links' thickness. The point looked
    at is the centre of their extent across the picture; the distance is the smallest that keeps them all inside
    90 % of the field of view.
    \param q_samples [in] : Joint positions (rad or m) the arm takes, each of size nq().
    \param b_points [in] : Other points to keep in view, base frame (m).
    \param azimuth, elevation [in] : Direction of view (rad).
    \exception vpException::badValue : Nothing to fit, or a non-finite value.
    \exception vpException::dimensionError : A joint vector of the wrong size.
  */
  void fitViewpoint(const std::vector<vpColVector> &q_samples, const std::vector<vpTranslationVector> &b_points,
                    double azimuth, double elevation);

  //! Removes every decoration.
  void clearDecorations();
  /*!
    Adds a coordinate frame: three arrows from the origin of \e bMf along its axes.
    \param bMf [in] : The frame in the base frame.
    \param axis_length [in] : Length of each arrow (m), > 0.
    \exception vpException::badValue : Non-finite pose or bad length.
  */
  void addFrame(const vpHomogeneousMatrix &bMf, double axis_length);
  /*!
    Adds a line from \e b_p1 to \e b_p2 (base frame, m), unlit: it keeps its colour whatever the light.
    \param b_p1 [in] : First end, in the base frame (m).
    \param b_p2 [in] : Second end, in the base frame (m).
    \param color [in] : Its colour.
    \param width [in] : Its width on the picture (pixels), > 0.
    \exception vpException::badValue : Non-finite point or bad width.
  */
  void addLine(const vpTranslationVector &b_p1, const vpTranslationVector &b_p2, const vpColor &color, double width);
  /*!
    Adds a thin square plate in the \f$(x, y)\f$ plane of \e bMo, centred on its origin.
    \param bMo [in] : Pose of the plate in the base frame.
    \param side [in] : Side of the square (m), > 0.
    \param color [in] : Its colour.
    \exception vpException::badValue : Non-finite pose or bad side.
  */
  void addSquare(const vpHomogeneousMatrix &bMo, double side, const vpColor &color);
  /*!
    Adds a floor: a horizontal plane at height \e z (m, base frame) under the whole picture.
    \exception vpException::badValue : \e z is not finite.
  */
  void addFloor(double z, const vpColor &color);

  /*!
    Pixel where a point appears in the pictures of render(), for the current viewpoint.
    \param b_p [in] : The point, base frame (m).
    \param ip [out] : Its pixel (may lie outside the picture).
    \return false when the point is behind the camera (then \e ip is not set).
  */
  bool project(const vpTranslationVector &b_p, vpImagePoint &ip) const;

  /*!
    Renders the arm and the decorations. \e I is resized to getWidth() x getHeight().
    \exception vpException::fatalError : The OpenGL context cannot be made current.
  */
  void render(vpImage<vpRGBa> &I);

private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
  unsigned int m_width, m_height;
};

#endif
