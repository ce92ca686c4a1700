// SPDX-License-Identifier: GPL-3.0-or-later
/*!
  \file vpArmDescription.cpp
  \brief The arm's description read from its MJCF file, the arms of the data folder, and sovs' data folder.
*/
#include <visp3/robot_mujoco/vpArmDescription.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <utility>

#include <sys/stat.h>
#include <unistd.h>

#include <visp3/core/vpException.h>

#include "vpArmChain.h"
#include "vpMujocoErrorHandler.h"

#ifndef SOVS_DATA_DIR
#error "SOVS_DATA_DIR must name the data folder at build time"
#endif

namespace
{
// The sovs-specific elements of a model file (the class documentation lists them).
const char *const text_camera_site = "sovs_camera_site";
const char *const text_display_name = "sovs_display_name";
const char *const text_home_keyframe = "sovs_home_keyframe";
const char *const numeric_nominal = "sovs_velocity_limit";
const char *const numeric_hard = "sovs_velocity_limit_hard";
const char *const numeric_scene_placement = "sovs_scene_placement";
const char *const numeric_scene_placement_iii = "sovs_scene_placement_section_iii";
const char *const numeric_posture_margin = "sovs_posture_range_margin";
const char *const numeric_acceleration = "sovs_acceleration_limit";
const char *const numeric_jerk = "sovs_jerk_limit";
const char *const numeric_torque_rate = "sovs_torque_rate_limit";
const char *const key_home = "home";

struct NamedArm {
  const char *name, *file;
};
const NamedArm named_arms[] = {
    {"gen3", "kinova_gen3.xml"}, {"ur5e", "universal_robots_ur5e.xml"}, {"panda", "franka_emika_panda.xml"}};

std::string joinNames(const std::vector<std::string> &names)
{
  std::string out;
  for (const std::string &n : names)
    out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}

bool customText(const mjModel *m, const char *name, std::string &value)
{
  const int id = mj_name2id(m, mjOBJ_TEXT, name);
  if (id < 0)
    return false;
  value.assign(m->text_data + m->text_adr[id], static_cast<size_t>(std::max(m->text_size[id] - 1, 0)));
  // MuJoCo stores the text with its terminating zero; a shorter string ends at the first one.
  value = value.c_str();
  return true;
}

// The values of a limit numeric, one per arm joint, or an empty vector when the file has none.
vpColVector limitNumeric(const mjModel *m, const char *name, unsigned int n, const std::string &file)
{
  const int id = mj_name2id(m, mjOBJ_NUMERIC, name);
  if (id < 0)
    return vpColVector();
  if (m->numeric_size[id] != static_cast<int>(n)) {
    const int size = m->numeric_size[id];
    throw vpException(vpException::dimensionError,
                      "vpArmDescription::fromFile: custom numeric %s of \"%s\" has %d values, the arm has %u joints: "
                      "give one value per joint, in the order root to camera",
                      name, file.c_str(), size, n);
  }
  vpColVector x(n);
  for (unsigned int i = 0; i < n; ++i)
    x[i] = m->numeric_data[m->numeric_adr[id] + static_cast<int>(i)];
  return x;
}

// A scene placement numeric: x y z (m), or x y z (m) rx ry rz (deg); returned as six values, no rotation for three.
vpColVector placementNumeric(const mjModel *m, int id, const char *name, const std::string &file)
{
  const int size = m->numeric_size[id];
  if (size != 3 && size != 6)
    throw vpException(vpException::dimensionError,
                      "vpArmDescription::fromFile: custom numeric %s of \"%s\" has %d values: give the translation "
                      "x y z (m) of the scenes in the arm's base frame, or x y z (m) rx ry rz (deg), the rotation "
                      "R = Rz(rz) Ry(ry) Rx(rx) after it",
                      name, file.c_str(), size);
  vpColVector p(6, 0.);
  for (int i = 0; i < size; ++i) {
    p[static_cast<unsigned int>(i)] = m->numeric_data[m->numeric_adr[id] + i];
    if (!std::isfinite(p[static_cast<unsigned int>(i)]))
      throw vpException(vpException::badValue,
                        "vpArmDescription::fromFile: custom numeric %s of \"%s\" holds %g (value %d)", name,
                        file.c_str(), p[static_cast<unsigned int>(i)], i + 1);
  }
  return p;
}

std::vector<std::string> siteNames(const mjModel *m)
{
  std::vector<std::string> names;
  for (int s = 0; s < m->nsite; ++s) {
    const char *name = mj_id2name(m, mjOBJ_SITE, s);
    if (name)
      names.push_back(name);
  }
  return names;
}

int findCameraSite(const mjModel *m, const std::string &file, const std::string &requested, vpArmDescription &arm)
{
  const char *where = "vpArmDescription::fromFile";
  std::string name;
  if (!requested.empty()) {
    const int id = mj_name2id(m, mjOBJ_SITE, requested.c_str());
    if (id < 0) {
      throw vpException(vpException::badValue,
                        "%s: no site \"%s\" in \"%s\": pass the name of the site of the camera optical frame (the "
                        "file's sites: %s)",
                        where, requested.c_str(), file.c_str(), joinNames(siteNames(m)).c_str());
    }
    arm.camera_site = requested;
    return id;
  }
  if (customText(m, text_camera_site, name)) {
    const int id = mj_name2id(m, mjOBJ_SITE, name.c_str());
    if (id < 0) {
      throw vpException(vpException::badValue,
                        "%s: the custom text %s of \"%s\" names the site \"%s\", which the file does not have: "
                        "correct the text or pass the camera site's name (--camera-site NAME); the file's sites: %s",
                        where, text_camera_site, file.c_str(), name.c_str(), joinNames(siteNames(m)).c_str());
    }
    arm.camera_site = name;
    return id;
  }
  std::vector<std::string> cameras;
  for (const std::string &s : siteNames(m))
    if (s.find("camera") != std::string::npos)
      cameras.push_back(s);
  if (cameras.size() != 1) {
    throw vpException(vpException::badValue,
                      "%s: \"%s\" does not say which site is the camera: it has no custom text %s and %u sites "
                      "whose name contains \"camera\" (%s); pass the camera site's name (--camera-site NAME) or add "
                      "<custom><text name=\"%s\" data=\"NAME\"/></custom> to the file",
                      where, file.c_str(), text_camera_site, static_cast<unsigned int>(cameras.size()),
                      joinNames(cameras).c_str(), text_camera_site);
  }
  arm.camera_site = cameras.front();
  arm.defaults_taken.push_back("camera site \"" + arm.camera_site +
                               "\", the only site whose name contains "
                               "\"camera\" (no custom text " +
                               text_camera_site + ")");
  return mj_name2id(m, mjOBJ_SITE, arm.camera_site.c_str());
}

int findHomeKeyframe(const mjModel *m, const std::string &file, vpArmDescription &arm)
{
  std::string name;
  if (customText(m, text_home_keyframe, name)) {
    const int k = mj_name2id(m, mjOBJ_KEY, name.c_str());
    if (k < 0) {
      throw vpException(vpException::badValue,
                        "vpArmDescription::fromFile: the custom text %s of \"%s\" names the keyframe \"%s\", which "
                        "the file does not have: add <keyframe><key name=\"%s\" qpos=\"...\"/></keyframe> or "
                        "correct the text",
                        text_home_keyframe, file.c_str(), name.c_str(), name.c_str());
    }
    arm.home_keyframe = name;
    return k;
  }
  const int k = mj_name2id(m, mjOBJ_KEY, key_home);
  if (k >= 0) {
    arm.home_keyframe = key_home;
    return k;
  }
  arm.defaults_taken.push_back(std::string("home posture: the file's qpos0 (no keyframe \"") + key_home +
                               "\" and no custom text " + text_home_keyframe + ")");
  return -1;
}
} // namespace

std::string sovs::dataPath()
{
  const char *env = std::getenv("SOVS_DATA_PATH");
  if (env == nullptr || env[0] == '\0') {
    return SOVS_DATA_DIR;
  }
  struct stat info;
  if (stat(env, &info) != 0 || !S_ISDIR(info.st_mode) || access(env, R_OK | X_OK) != 0) {
    throw vpException(vpException::ioError,
                      "sovs::dataPath: SOVS_DATA_PATH = \"%s\" is not a readable folder (unset it to use \"%s\")", env,
                      SOVS_DATA_DIR);
  }
  return env;
}

const char *vpArmDescription::gen3ModelName()
{
  return named_arms[0].file;
}

const char *vpArmDescription::gen3CameraSite()
{
  return "camera_color_optical";
}

vpArmDescription vpArmDescription::gen3()
{
  vpArmDescription gen3;
  gen3.model_file = sovs::dataPath() + "/" + gen3ModelName();
  gen3.camera_site = gen3CameraSite();
  gen3.hard_velocity_limits = numeric_hard;
  gen3.home_keyframe = key_home;
  return gen3;
}

vpArmDescription vpArmDescription::fromFile(const std::string &path, const std::string &camera_site)
{
  const char *where = "vpArmDescription::fromFile";
  sovs_mujoco::installHandlers();
  const vpMujocoModelPtr model = sovs_mujoco::loadModel(where, path);
  const mjModel *m = model.get();
  vpArmDescription arm;
  arm.model_file = path;

  const int site_id = findCameraSite(m, path, camera_site, arm);
  const std::vector<int> ids = sovs_mujoco::armJoints(where, m, site_id, path);
  sovs_mujoco::checkActuators(where, m, ids, path);
  int root = m->site_bodyid[site_id];
  while (m->body_parentid[root] != 0)
    root = m->body_parentid[root];
  const char *root_name = mj_id2name(m, mjOBJ_BODY, root);
  arm.base_body = root_name ? root_name : std::to_string(root);
  for (int j : ids)
    arm.joints.push_back(sovs_mujoco::jointName(m, j));
  const unsigned int n = arm.nq();

  arm.nominal_speed_limits = limitNumeric(m, numeric_nominal, n, path);
  arm.hard_speed_limits = limitNumeric(m, numeric_hard, n, path);
  if (arm.hard_speed_limits.size() > 0)
    arm.hard_velocity_limits = numeric_hard;
  if (arm.nominal_speed_limits.size() > 0 && arm.hard_speed_limits.size() == 0)
    arm.defaults_taken.push_back(std::string("hard speed limits: the nominal set ") + numeric_nominal +
                                 " (no custom numeric " + numeric_hard + ")");
  if (arm.nominal_speed_limits.size() == 0 && arm.hard_speed_limits.size() == 0)
    arm.defaults_taken.push_back(std::string("speed limits: none (no custom numeric ") + numeric_nominal + " or " +
                                 numeric_hard + ")");

  const int key = findHomeKeyframe(m, path, arm);
  arm.home.resize(n);
  for (unsigned int i = 0; i < n; ++i) {
    const int adr = m->jnt_qposadr[ids[i]];
    arm.home[i] = key >= 0 ? m->key_qpos[key * m->nq + adr] : m->qpos0[adr];
  }

  const Eigen::VectorXd tau_max = sovs_mujoco::torqueLimits(m, ids);
  arm.torque_limits.resize(n);
  std::vector<std::string> unlimited;
  for (unsigned int i = 0; i < n; ++i) {
    arm.torque_limits[i] = tau_max(static_cast<Eigen::Index>(i));
    if (!std::isfinite(arm.torque_limits[i]))
      unlimited.push_back(arm.joints[i]);
  }
  if (!unlimited.empty())
    arm.defaults_taken.push_back("torque limits: none on " + joinNames(unlimited) +
                                 " (no motor actuator with a ctrlrange or forcerange)");

  arm.acceleration_limits = limitNumeric(m, numeric_acceleration, n, path);
  arm.jerk_limits = limitNumeric(m, numeric_jerk, n, path);
  arm.torque_rate_limits = limitNumeric(m, numeric_torque_rate, n, path);
  const std::pair<const char *, const vpColVector *> higher[] = {{numeric_acceleration, &arm.acceleration_limits},
                                                                 {numeric_jerk, &arm.jerk_limits},
                                                                 {numeric_torque_rate, &arm.torque_rate_limits}};
  for (const auto &h : higher)
    if (h.second->size() == 0)
      arm.defaults_taken.push_back(std::string(h.first) + ": none (no custom numeric " + h.first + ")");

  if (!customText(m, text_display_name, arm.display_name) || arm.display_name.empty()) {
    const size_t slash = path.find_last_of('/');
    arm.display_name = path.substr(slash == std::string::npos ? 0 : slash + 1);
    arm.defaults_taken.push_back("display name: the file's name (no custom text " + std::string(text_display_name) +
                                 ")");
  }
  const int placement = mj_name2id(m, mjOBJ_NUMERIC, numeric_scene_placement);
  arm.scene_placement = vpColVector(6, 0.);
  if (placement < 0)
    arm.defaults_taken.push_back(std::string("scene placement: none, the scenes where the paper puts them (no custom "
                                             "numeric ") +
                                 numeric_scene_placement + ")");
  else
    arm.scene_placement = placementNumeric(m, placement, numeric_scene_placement, path);
  const int placement_iii = mj_name2id(m, mjOBJ_NUMERIC, numeric_scene_placement_iii);
  arm.scene_placement_section_iii =
      placement_iii < 0 ? arm.scene_placement : placementNumeric(m, placement_iii, numeric_scene_placement_iii, path);

  const int posture = mj_name2id(m, mjOBJ_NUMERIC, numeric_posture_margin);
  arm.posture_range_margin = 0.;
  if (posture < 0) {
    arm.defaults_taken.push_back(std::string("posture range margin: 0, the best conditioned initial posture wherever "
                                             "its joints are (no custom numeric ") +
                                 numeric_posture_margin + ")");
  } else {
    const double margin = m->numeric_size[posture] == 1 ? m->numeric_data[m->numeric_adr[posture]] : std::nan("");
    if (m->numeric_size[posture] != 1 || !(margin >= 0. && margin < 0.5))
      throw vpException(vpException::badValue,
                        "vpArmDescription::fromFile: custom numeric %s of \"%s\" must be one fraction of the joint "
                        "ranges in [0, 0.5), got %d values (%g)",
                        numeric_posture_margin, path.c_str(), m->numeric_size[posture], margin);
    arm.posture_range_margin = margin;
  }

  arm.viscous_friction.resize(n);
  arm.coulomb_friction.resize(n);
  bool any_friction = false;
  for (unsigned int i = 0; i < n; ++i) {
    const int dof = m->jnt_dofadr[ids[i]];
    arm.viscous_friction[i] = m->dof_damping[dof];
    arm.coulomb_friction[i] = m->dof_frictionloss[dof];
    any_friction = any_friction || arm.viscous_friction[i] != 0.0 || arm.coulomb_friction[i] != 0.0;
  }
  if (!any_friction)
    arm.defaults_taken.push_back("friction: none (no joint damping or frictionloss)");
  return arm;
}

vpColVector vpArmDescription::velocityLimits(const std::string &set) const
{
  const char *where = "vpArmDescription::velocityLimits";
  if (set == "none")
    return vpColVector(nq(), std::numeric_limits<double>::infinity());
  if (set != "nominal" && set != "hard")
    throw vpException(vpException::badValue, "%s: unknown speed-limit set \"%s\" (nominal, hard or none)", where,
                      set.c_str());
  const bool hard = set == "hard";
  const vpColVector &limits = hard ? hard_speed_limits : nominal_speed_limits;
  if (limits.size() == 0) {
    std::vector<std::string> sets;
    if (nominal_speed_limits.size() > 0)
      sets.push_back("nominal");
    if (hard_speed_limits.size() > 0)
      sets.push_back("hard");
    sets.push_back("none");
    const char *numeric = hard ? numeric_hard : numeric_nominal;
    throw vpException(vpException::badValue,
                      "%s: \"%s\" has no speed-limit set \"%s\": add <custom><numeric name=\"%s\" data=\"...\"/>"
                      "</custom>, one value per joint in rad/s, or choose a set it has (%s; --velocity-limits in the "
                      "programs)",
                      where, model_file.c_str(), set.c_str(), numeric, joinNames(sets).c_str());
  }
  return limits;
}

std::vector<std::string> vpArmDescription::names()
{
  std::vector<std::string> out;
  for (const NamedArm &a : named_arms)
    out.push_back(a.name);
  return out;
}

vpArmDescription vpArmDescription::named(const std::string &name)
{
  for (const NamedArm &a : named_arms)
    if (name == a.name)
      return fromFile(sovs::dataPath() + "/" + a.file);
  throw vpException(vpException::badValue, "vpArmDescription::named: unknown arm \"%s\" (the arms: %s)", name.c_str(),
                    joinNames(names()).c_str());
}

vpArmDescription vpArmDescription::fromRobotOption(const std::string &robot, const std::string &camera_site)
{
  for (const NamedArm &a : named_arms)
    if (robot == a.name)
      return fromFile(sovs::dataPath() + "/" + a.file, camera_site);
  struct stat info;
  if (stat(robot.c_str(), &info) != 0 || !S_ISREG(info.st_mode)) {
    throw vpException(vpException::badValue,
                      "vpArmDescription::fromRobotOption: \"%s\" is neither an arm name (%s) nor an MJCF file",
                      robot.c_str(), joinNames(names()).c_str());
  }
  return fromFile(robot, camera_site);
}
