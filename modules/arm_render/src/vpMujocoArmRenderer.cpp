// SPDX-License-Identifier: GPL-3.0-or-later
#include <visp3/arm_render/vpMujocoArmRenderer.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <mujoco/mujoco.h>

#include <visp3/core/vpException.h>
#include <visp3/core/vpMath.h>

#include "vpMujocoErrorHandler.h"

namespace
{
// EGL displays are shared by every context of the process: the last renderer to go terminates the display.
std::mutex display_mutex;
unsigned int display_users = 0;

const char *eglErrorName(EGLint e)
{
  switch (e) {
  case EGL_NOT_INITIALIZED:
    return "EGL_NOT_INITIALIZED";
  case EGL_BAD_ALLOC:
    return "EGL_BAD_ALLOC";
  case EGL_BAD_CONFIG:
    return "EGL_BAD_CONFIG";
  case EGL_BAD_CONTEXT:
    return "EGL_BAD_CONTEXT";
  case EGL_BAD_DISPLAY:
    return "EGL_BAD_DISPLAY";
  case EGL_BAD_MATCH:
    return "EGL_BAD_MATCH";
  case EGL_BAD_ATTRIBUTE:
    return "EGL_BAD_ATTRIBUTE";
  default:
    return "EGL error";
  }
}

void checkFinite(double x, const char *where, const char *what)
{
  if (!std::isfinite(x))
    throw vpException(vpException::badValue, "vpMujocoArmRenderer::%s: %s = %g is not finite", where, what, x);
}

void checkPose(const vpHomogeneousMatrix &M, const char *where)
{
  for (unsigned int r = 0; r < 3; ++r)
    for (unsigned int c = 0; c < 4; ++c)
      if (!std::isfinite(M[r][c]))
        throw vpException(vpException::badValue, "vpMujocoArmRenderer::%s: pose element [%u][%u] = %g is not finite",
                          where, r, c, M[r][c]);
}

void checkPositive(double x, const char *where, const char *what)
{
  if (!std::isfinite(x) || x <= 0.)
    throw vpException(vpException::badValue, "vpMujocoArmRenderer::%s: %s = %g must be finite and > 0", where, what, x);
}

void toRgba(const vpColor &c, float rgba[4])
{
  rgba[0] = c.R / 255.f;
  rgba[1] = c.G / 255.f;
  rgba[2] = c.B / 255.f;
  rgba[3] = 1.f;
}

// A decoration: MuJoCo's defaults (category mjCAT_DECOR, which casts no shadow), less specular than the arm.
mjvGeom decorationGeom(int type, const vpColor &color, const mjtNum *size = nullptr, const mjtNum *pos = nullptr,
                       const mjtNum *mat = nullptr)
{
  mjvGeom g;
  float rgba[4];
  toRgba(color, rgba);
  mjv_initGeom(&g, type, size, pos, mat, rgba);
  g.specular = 0.3f;
  return g;
}
} // namespace

struct vpMujocoArmRenderer::Impl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  mjModel *m = nullptr;
  mjData *d = nullptr;
  mjvScene scene;
  mjvOption option;
  mjvCamera camera;
  mjrContext gl;
  bool display_counted = false, gl_made = false, scene_made = false;
  std::vector<mjvGeom> decorations;
  std::vector<unsigned char> rgb;
  std::vector<float> depth;

  void makeCurrent() const
  {
    if (eglGetCurrentContext() != context && !eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context))
      throw vpException(vpException::fatalError, "vpMujocoArmRenderer: cannot make the OpenGL context current (%s)",
                        eglErrorName(eglGetError()));
  }

  void openContext()
  {
    std::lock_guard<std::mutex> lock(display_mutex);
    // Mesa's surfaceless platform needs neither a window system nor a GPU; other EGL drivers get their default.
    const char *client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    auto getPlatformDisplay =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (client && std::strstr(client, "EGL_MESA_platform_surfaceless") && getPlatformDisplay)
      display = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display == EGL_NO_DISPLAY)
      display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    EGLint major = 0, minor = 0;
    if (display == EGL_NO_DISPLAY || !eglInitialize(display, &major, &minor))
      throw vpException(vpException::fatalError,
                        "vpMujocoArmRenderer: no EGL display (%s); a headless machine needs Mesa's EGL and its "
                        "software renderer (Debian: libegl-mesa0 and libgl1-mesa-dri)",
                        eglErrorName(eglGetError()));
    ++display_users;
    display_counted = true;

    // clang-format off
    const EGLint attributes[] = {EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_DEPTH_SIZE, 24,
                                 EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    // clang-format on
    EGLConfig config;
    EGLint n_configs = 0;
    if (!eglChooseConfig(display, attributes, &config, 1, &n_configs) || n_configs < 1)
      throw vpException(vpException::fatalError, "vpMujocoArmRenderer: EGL has no RGB8/depth-24 OpenGL configuration");
    // MuJoCo's renderer uses the fixed-function pipeline: the default (compatibility) profile of desktop OpenGL.
    if (!eglBindAPI(EGL_OPENGL_API) ||
        (context = eglCreateContext(display, config, EGL_NO_CONTEXT, nullptr)) == EGL_NO_CONTEXT)
      throw vpException(vpException::fatalError, "vpMujocoArmRenderer: EGL cannot create a desktop OpenGL context (%s)",
                        eglErrorName(eglGetError()));
    makeCurrent();
    checkOpenGL();
  }

  // mjr_makeContext ends the process when OpenGL lacks what MuJoCo needs: check first, and throw.
  static void checkOpenGL()
  {
    typedef const unsigned char *(*GetString)(unsigned int);
    const GetString getString = reinterpret_cast<GetString>(eglGetProcAddress("glGetString"));
    const unsigned int GL_VERSION_ = 0x1F02, GL_EXTENSIONS_ = 0x1F03;
    const char *version = getString ? reinterpret_cast<const char *>(getString(GL_VERSION_)) : nullptr;
    int major = 0, minor = 0;
    if (!version || std::sscanf(version, "%d.%d", &major, &minor) != 2)
      throw vpException(vpException::fatalError, "vpMujocoArmRenderer: the OpenGL context does not answer");
    const char *extensions = reinterpret_cast<const char *>(getString(GL_EXTENSIONS_));
    const bool fbo = major >= 3 || (extensions && std::strstr(extensions, "GL_ARB_framebuffer_object"));
    if (major * 10 + minor < 15 || !fbo)
      throw vpException(vpException::fatalError,
                        "vpMujocoArmRenderer: OpenGL %s lacks what MuJoCo needs (1.5 and framebuffer objects)",
                        version);
  }

  void makeScene(int capacity)
  {
    if (scene_made)
      mjv_freeScene(&scene);
    mjv_defaultScene(&scene);
    mjv_makeScene(m, &scene, m->ngeom + capacity);
    scene_made = true;
  }

  ~Impl()
  {
    if (context != EGL_NO_CONTEXT && eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context) && gl_made)
      mjr_freeContext(&gl);
    if (scene_made)
      mjv_freeScene(&scene);
    if (d)
      mj_deleteData(d);
    if (m)
      mj_deleteModel(m);
    std::lock_guard<std::mutex> lock(display_mutex);
    if (context != EGL_NO_CONTEXT) {
      eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      eglDestroyContext(display, context);
    }
    if (display_counted && --display_users == 0)
      eglTerminate(display);
  }
};

vpMujocoArmRenderer::vpMujocoArmRenderer(const std::string &mjcf_file, unsigned int width, unsigned int height)
    : m_impl(new Impl), m_width(width), m_height(height)
{
  if (width < 16 || height < 16)
    throw vpException(vpException::badValue, "vpMujocoArmRenderer: picture size %ux%u, each side must be >= 16 px",
                      width, height);
  Impl &r = *m_impl;
  char error[1000] = "";
  r.m = sovs_mujoco::loadXML(mjcf_file, error, sizeof(error));
  if (!r.m)
    throw vpException(vpException::ioError, "vpMujocoArmRenderer: cannot load MJCF file \"%s\": %s", mjcf_file.c_str(),
                      error);
  r.m->vis.global.offwidth = static_cast<int>(width);
  r.m->vis.global.offheight = static_cast<int>(height);
  r.m->vis.quality.offsamples = 0;
  r.d = mj_makeData(r.m);
  mj_kinematics(r.m, r.d);
  mj_camlight(r.m, r.d);

  r.openContext();
  mjr_defaultContext(&r.gl);
  mjr_makeContext(r.m, &r.gl, mjFONTSCALE_150);
  r.gl_made = true;
  mjr_setBuffer(mjFB_OFFSCREEN, &r.gl);
  if (r.gl.currentBuffer != mjFB_OFFSCREEN)
    throw vpException(vpException::fatalError, "vpMujocoArmRenderer: MuJoCo could not make its offscreen buffer");

  r.makeScene(64);
  mjv_defaultOption(&r.option);
  for (int i = 0; i < mjNGROUP; ++i)
    r.option.sitegroup[i] = 0; // sites are frames of reference, not parts of the arm
  mjv_defaultCamera(&r.camera);
  r.camera.type = mjCAMERA_FREE;
  mjv_updateCamera(r.m, r.d, &r.camera, &r.scene);
  r.rgb.resize(3 * static_cast<size_t>(width) * height);
  r.depth.resize(static_cast<size_t>(width) * height);
}

vpMujocoArmRenderer::~vpMujocoArmRenderer() = default;

unsigned int vpMujocoArmRenderer::nq() const
{
  return static_cast<unsigned int>(m_impl->m->nq);
}

void vpMujocoArmRenderer::setJointPositions(const vpColVector &q)
{
  Impl &r = *m_impl;
  if (q.size() != nq())
    throw vpException(vpException::dimensionError,
                      "vpMujocoArmRenderer::setJointPositions: %u joint positions, expected %u", q.size(), nq());
  for (unsigned int i = 0; i < q.size(); ++i) {
    if (!std::isfinite(q[i]))
      throw vpException(vpException::badValue, "vpMujocoArmRenderer::setJointPositions: q[%u] = %g is not finite", i,
                        q[i]);
    r.d->qpos[i] = q[i];
  }
  mj_kinematics(r.m, r.d);
  mj_camlight(r.m, r.d);
}

void vpMujocoArmRenderer::setViewpoint(const vpTranslationVector &b_lookat, double distance, double azimuth,
                                       double elevation)
{
  for (unsigned int i = 0; i < 3; ++i)
    checkFinite(b_lookat[i], "setViewpoint", "lookat");
  checkPositive(distance, "setViewpoint", "distance");
  checkFinite(azimuth, "setViewpoint", "azimuth");
  checkFinite(elevation, "setViewpoint", "elevation");
  Impl &r = *m_impl;
  for (int i = 0; i < 3; ++i)
    r.camera.lookat[i] = b_lookat[static_cast<unsigned int>(i)];
  r.camera.distance = distance;
  r.camera.azimuth = vpMath::deg(azimuth);
  r.camera.elevation = vpMath::deg(elevation);
  mjv_updateCamera(r.m, r.d, &r.camera, &r.scene);
}

void vpMujocoArmRenderer::fitViewpoint(const std::vector<vpColVector> &q_samples,
                                       const std::vector<vpTranslationVector> &b_points, double azimuth,
                                       double elevation)
{
  checkFinite(azimuth, "fitViewpoint", "azimuth");
  checkFinite(elevation, "fitViewpoint", "elevation");
  Impl &r = *m_impl;
  std::vector<vpTranslationVector> points = b_points;
  const std::vector<mjtNum> qpos(r.d->qpos, r.d->qpos + r.m->nq);
  for (const vpColVector &q : q_samples) {
    setJointPositions(q);
    for (int b = 1; b < r.m->nbody; ++b)
      points.emplace_back(r.d->xpos[3 * b], r.d->xpos[3 * b + 1], r.d->xpos[3 * b + 2]);
  }
  std::copy(qpos.begin(), qpos.end(), r.d->qpos);
  mj_kinematics(r.m, r.d);
  mj_camlight(r.m, r.d);
  if (points.empty())
    throw vpException(vpException::badValue, "vpMujocoArmRenderer::fitViewpoint: no joint positions and no points");

  // The free camera's axes (mjv_updateCamera): forward f, up u, right = f x u.
  const double ca = std::cos(azimuth), sa = std::sin(azimuth), ce = std::cos(elevation), se = std::sin(elevation);
  const vpColVector f({ce * ca, ce * sa, se}), u({-se * ca, -se * sa, ce});
  const vpColVector right = vpColVector::crossProd(f, u);
  double x_min = 1e300, x_max = -1e300, y_min = 1e300, y_max = -1e300, z_min = 1e300, z_max = -1e300;
  for (const vpTranslationVector &p : points) {
    for (unsigned int i = 0; i < 3; ++i)
      checkFinite(p[i], "fitViewpoint", "point");
    const vpColVector pc(p);
    x_min = std::min(x_min, vpColVector::dotProd(pc, right));
    x_max = std::max(x_max, vpColVector::dotProd(pc, right));
    y_min = std::min(y_min, vpColVector::dotProd(pc, u));
    y_max = std::max(y_max, vpColVector::dotProd(pc, u));
    z_min = std::min(z_min, vpColVector::dotProd(pc, f));
    z_max = std::max(z_max, vpColVector::dotProd(pc, f));
  }
  const double xc = 0.5 * (x_min + x_max), yc = 0.5 * (y_min + y_max), zc = 0.5 * (z_min + z_max);
  // Body origins lie on the links' axes: a margin of the links' radius and a little more.
  const double margin = 0.08;
  const double ty = 0.9 * std::tan(0.5 * vpMath::rad(r.m->vis.global.fovy));
  const double tx = ty * m_width / m_height;
  double distance = 0.;
  for (const vpTranslationVector &p : points) {
    const vpColVector pc(p);
    const double dz = vpColVector::dotProd(pc, f) - zc;
    distance = std::max(distance, (std::fabs(vpColVector::dotProd(pc, right) - xc) + margin) / tx - dz);
    distance = std::max(distance, (std::fabs(vpColVector::dotProd(pc, u) - yc) + margin) / ty - dz);
  }
  const vpColVector lookat = xc * right + yc * u + zc * f;
  setViewpoint(vpTranslationVector(lookat[0], lookat[1], lookat[2]), std::max(distance, 2. * margin), azimuth,
               elevation);
}

void vpMujocoArmRenderer::clearDecorations()
{
  m_impl->decorations.clear();
}

void vpMujocoArmRenderer::addFrame(const vpHomogeneousMatrix &bMf, double axis_length)
{
  checkPose(bMf, "addFrame");
  checkPositive(axis_length, "addFrame", "axis length");
  const vpColor colors[3] = {vpColor::red, vpColor::green, vpColor::blue};
  for (unsigned int a = 0; a < 3; ++a) {
    mjvGeom g = decorationGeom(mjGEOM_ARROW, colors[a]);
    mjv_makeConnector(&g, mjGEOM_ARROW, 0.04 * axis_length, bMf[0][3], bMf[1][3], bMf[2][3],
                      bMf[0][3] + axis_length * bMf[0][a], bMf[1][3] + axis_length * bMf[1][a],
                      bMf[2][3] + axis_length * bMf[2][a]);
    m_impl->decorations.push_back(g);
  }
}

void vpMujocoArmRenderer::addLine(const vpTranslationVector &b_p1, const vpTranslationVector &b_p2,
                                  const vpColor &color, double width)
{
  for (unsigned int i = 0; i < 3; ++i) {
    checkFinite(b_p1[i], "addLine", "p1");
    checkFinite(b_p2[i], "addLine", "p2");
  }
  checkPositive(width, "addLine", "width");
  mjvGeom g = decorationGeom(mjGEOM_LINE, color);
  mjv_makeConnector(&g, mjGEOM_LINE, width, b_p1[0], b_p1[1], b_p1[2], b_p2[0], b_p2[1], b_p2[2]);
  m_impl->decorations.push_back(g);
}

void vpMujocoArmRenderer::addSquare(const vpHomogeneousMatrix &bMo, double side, const vpColor &color)
{
  checkPose(bMo, "addSquare");
  checkPositive(side, "addSquare", "side");
  const mjtNum size[3] = {0.5 * side, 0.5 * side, 0.001};
  mjtNum pos[3], mat[9];
  for (unsigned int i = 0; i < 3; ++i) {
    pos[i] = bMo[i][3];
    for (unsigned int j = 0; j < 3; ++j)
      mat[3 * i + j] = bMo[i][j]; // row-major, as MuJoCo stores rotations
  }
  m_impl->decorations.push_back(decorationGeom(mjGEOM_BOX, color, size, pos, mat));
}

void vpMujocoArmRenderer::addFloor(double z, const vpColor &color)
{
  checkFinite(z, "addFloor", "z");
  // A finite plane (MuJoCo draws user planes of zero size as nothing), wide enough to reach the horizon.
  const mjtNum size[3] = {20., 20., 1.}, pos[3] = {0., 0., z};
  m_impl->decorations.push_back(decorationGeom(mjGEOM_PLANE, color, size, pos));
}

bool vpMujocoArmRenderer::project(const vpTranslationVector &b_p, vpImagePoint &ip) const
{
  const mjvGLCamera cam = mjv_averageCamera(m_impl->scene.camera, m_impl->scene.camera + 1);
  double fwd[3], up[3], d[3];
  for (int i = 0; i < 3; ++i) {
    fwd[i] = cam.forward[i];
    up[i] = cam.up[i];
    d[i] = b_p[static_cast<unsigned int>(i)] - cam.pos[i];
  }
  const double right[3] = {fwd[1] * up[2] - fwd[2] * up[1], fwd[2] * up[0] - fwd[0] * up[2],
                           fwd[0] * up[1] - fwd[1] * up[0]};
  const double zc = d[0] * fwd[0] + d[1] * fwd[1] + d[2] * fwd[2];
  if (zc <= cam.frustum_near)
    return false;
  const double xc = d[0] * right[0] + d[1] * right[1] + d[2] * right[2];
  const double yc = d[0] * up[0] + d[1] * up[1] + d[2] * up[2];
  // MuJoCo's frustum (mjr_render): vertical extent [bottom, top] at the near plane, the width from the aspect.
  const double half_height = 0.5 * (cam.frustum_top - cam.frustum_bottom);
  const double half_width = half_height * m_width / m_height;
  const double x_ndc = (cam.frustum_near * xc / zc - cam.frustum_center) / half_width;
  const double y_ndc = (cam.frustum_near * yc / zc - 0.5 * (cam.frustum_top + cam.frustum_bottom)) / half_height;
  ip.set_uv(0.5 * (x_ndc + 1.) * m_width - 0.5, 0.5 * (1. - y_ndc) * m_height - 0.5);
  return true;
}

void vpMujocoArmRenderer::render(vpImage<vpRGBa> &I)
{
  Impl &r = *m_impl;
  r.makeCurrent();
  mjv_updateScene(r.m, r.d, &r.option, nullptr, &r.camera, mjCAT_ALL, &r.scene);
  if (r.scene.ngeom + static_cast<int>(r.decorations.size()) > r.scene.maxgeom) {
    r.makeScene(2 * static_cast<int>(r.decorations.size()));
    mjv_updateScene(r.m, r.d, &r.option, nullptr, &r.camera, mjCAT_ALL, &r.scene);
  }
  r.scene.flags[mjRND_SHADOW] = 0;
  for (const mjvGeom &g : r.decorations)
    r.scene.geoms[r.scene.ngeom++] = g;

  const mjrRect viewport = {0, 0, static_cast<int>(m_width), static_cast<int>(m_height)};
  mjr_render(viewport, &r.scene, &r.gl);
  mjr_readPixels(r.rgb.data(), r.depth.data(), viewport, &r.gl);
  const int gl_error = mjr_getError();
  if (gl_error)
    throw vpException(vpException::fatalError, "vpMujocoArmRenderer::render: OpenGL error 0x%x", gl_error);

  // OpenGL rows run bottom-up, ViSP's top-down. Where nothing was drawn (depth still at the far plane, 1), a
  // vertical gradient stands for the sky: MuJoCo's skybox would cost more than the rest of the picture with a
  // software renderer.
  I.resize(m_height, m_width);
  for (unsigned int v = 0; v < m_height; ++v) {
    const size_t row = static_cast<size_t>(m_height - 1 - v) * m_width;
    const unsigned char *src = r.rgb.data() + 3 * row;
    const float *z = r.depth.data() + row;
    const double s = static_cast<double>(v) / m_height;
    const vpRGBa sky(static_cast<unsigned char>(110 - 85 * s), static_cast<unsigned char>(128 - 100 * s),
                     static_cast<unsigned char>(150 - 115 * s), 255);
    vpRGBa *dst = I[v];
    for (unsigned int u = 0; u < m_width; ++u, src += 3)
      dst[u] = z[u] < 1.f ? vpRGBa(src[0], src[1], src[2], 255) : sky;
  }
}
