// SPDX-License-Identifier: GPL-3.0-or-later
// Writes, in the layouts the fuzz targets read, their seed corpus into <corpus dir>/<target>/ (ordinary inputs the
// fuzzer starts from and mutates: the paper's tasks, rendered tags, study command lines) and the hand-made
// regression inputs into <regressions dir>/<target>/ (each case of issue 9 and each kind of defect fuzzing found).
// Usage: makeSeedCorpus <corpus dir> <regressions dir>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <visp3/core/vpIoTools.h>
#include <visp3/core/vpMath.h>
#include <visp3/robot_mujoco/vpArmDescription.h>
#include <visp3/tag_pose/vpTagPoseEstimator.h>
#include <visp3/vision_sim/vpSimulatedTagCamera.h>

#include "fuzzInput.h"
#ifdef SOVS_HAVE_MERGE
#include <visp3/study/manifest.h>
#include <visp3/study/merge.h>
#include <visp3/study/output.h>
#include <visp3/study/sweep.h>
#endif

namespace
{
void save(const std::string &dir, const std::string &name, const std::string &bytes)
{
  vpIoTools::makeDirectory(dir);
  std::ofstream f(dir + "/" + name, std::ios::binary);
  f << bytes;
  if (!f.flush())
    throw vpException(vpException::ioError, "cannot write %s/%s", dir.c_str(), name.c_str());
}

// fuzzServoSecondOrder: feature kinds 0 quaternion cdRc, 1 cRcd, 2 translation cdMc, 3 cMcd, 4 cMo, 5 point.
void pose(FuzzOutput &out, const vpHomogeneousMatrix &M)
{
  const vpThetaUVector tu(M.getRotationMatrix());
  out.byte(1); // built from a pose
  for (unsigned int i = 0; i < 3; ++i)
    out.number(M[i][3]);
  for (unsigned int i = 0; i < 3; ++i)
    out.number(tu[i]);
}

void point(FuzzOutput &out, double x, double y, double Z)
{
  out.byte(0).number(x).number(y).number(Z);
}

// settings: bit 0 gains, 1 interaction matrix type, 2 error derivative, 3 s*-dot, 4 s*-ddot, 5-6 steps - 1.
void settings(FuzzOutput &out, uint8_t bits, int type, int edot, double dt)
{
  out.byte(bits).number(11.56).number(6.8);
  if (bits & 2)
    out.byte(static_cast<uint8_t>(type));
  if (bits & 4)
    out.byte(static_cast<uint8_t>(edot)).number(dt);
}

void twist(FuzzOutput &out, double vx, double wz)
{
  out.byte(0).number(vx).number(0.).number(0.).number(0.).number(0.).number(wz);
}

// The start of an L_s^1 input: the translation c*t_c and the quaternion of c*Rc, both built from cdMc, s* = 0.
void pbvsL1Features(FuzzOutput &out, const vpHomogeneousMatrix &cdMc)
{
  out.byte(1).byte(2);
  pose(out, cdMc);
  out.byte(0).byte(0xff).byte(0);
  pose(out, cdMc);
  out.byte(0).byte(0xff);
}

void servoSeeds(const std::string &dir)
{
  // Table I: the camera start and goal in the base frame (the paper's poses, rounded).
  const vpHomogeneousMatrix cdMc(0.3, -0.2, 0.3, vpMath::rad(15.), vpMath::rad(-10.), vpMath::rad(60.));
  const vpHomogeneousMatrix cMo(0.05, -0.02, 0.8, 0.1, 0.2, -0.3), cdMo(0., 0., 0.5, 0., 0., 0.);
  {
    // L_s^1, s* = 0, e-dot = L v, three steps.
    FuzzOutput out;
    pbvsL1Features(out, cdMc);
    settings(out, 1 | (2 << 5), 0, 0, 0.);
    twist(out, 0., 0.);
    out.byte(1);
    pose(out, cdMc * vpHomogeneousMatrix(0.001, 0., 0., 0., 0., 0.01));
    out.byte(1);
    pose(out, cdMc * vpHomogeneousMatrix(0.002, 0., 0., 0., 0., 0.02));
    twist(out, 0.05, 0.1);
    out.byte(0).byte(0);
    twist(out, 0.1, 0.2);
    save(dir, "pbvs-L1", out.bytes());
  }
  {
    // L_s^1, e-dot by the observer at 50 Hz, four steps.
    FuzzOutput out;
    pbvsL1Features(out, cdMc);
    settings(out, 1 | 4 | (3 << 5), 0, 4, 0.02);
    for (int k = 0; k < 4; ++k) {
      if (k > 0) {
        out.byte(1);
        pose(out, cdMc * vpHomogeneousMatrix(0.001 * k, 0., 0., 0., 0., 0.01 * k));
      }
      twist(out, 0.05 * k, 0.1 * k);
    }
    save(dir, "pbvs-L1-observer", out.bytes());
  }
  {
    // L_s^2: c t_o against c* t_o, quaternion cdRc, e-dot = L v - s*-dot, a desired rate and acceleration.
    FuzzOutput out;
    out.byte(1).byte(4);
    pose(out, cMo);
    out.byte(1 | (4 << 1)).byte(0xff);
    pose(out, cdMo);
    out.byte(0);
    pose(out, cdMo.inverse() * cMo);
    out.byte(0).byte(0xff);
    settings(out, 1 | 4 | 8 | 16 | (1 << 5), 0, 1, 0.);
    out.byte(0);
    for (int i = 0; i < 6; ++i)
      out.number(0.01 * i);
    out.byte(0);
    for (int i = 0; i < 6; ++i)
      out.number(-0.02 * i);
    twist(out, 0., 0.);
    out.byte(1);
    pose(out, cMo);
    out.byte(0);
    twist(out, 0.02, -0.05);
    save(dir, "pbvs-L2", out.bytes());
  }
  {
    // SO-IBVS with four points and their desired values, MEAN interaction matrix, e-dot by finite difference.
    FuzzOutput out;
    out.byte(3);
    const double xy[4][2] = {{-0.1, -0.1}, {0.12, -0.09}, {0.11, 0.1}, {-0.1, 0.11}};
    for (const auto &p : xy) {
      out.byte(5);
      point(out, p[0], p[1], 0.8);
      out.byte(1 | (5 << 1)).byte(0xff);
      point(out, 0.8 * p[0], 0.8 * p[1], 0.5);
    }
    settings(out, 1 | 2 | 4 | (3 << 5), 2, 2, 0.05);
    for (int k = 0; k < 4; ++k) {
      if (k > 0)
        for (const auto &p : xy) {
          out.byte(1);
          point(out, p[0] * (1. - 0.01 * k), p[1], 0.8 - 0.01 * k);
        }
      twist(out, 0.01 * k, 0.);
    }
    save(dir, "ibvs-points", out.bytes());
  }
  {
    // cRcd and cMcd near a half turn, DESIRED interaction matrix, a translation built from its rotation matrix.
    FuzzOutput out;
    out.byte(1).byte(3).byte(0);
    const vpHomogeneousMatrix cMcd(0.1, 0.2, -0.1, 0., 0., vpMath::rad(170.));
    out.number(cMcd[0][3]).number(cMcd[1][3]).number(cMcd[2][3]);
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = 0; j < 3; ++j)
        out.number(cMcd[i][j]);
    out.byte(0).byte(0xff).byte(1);
    out.byte(0).number(std::cos(vpMath::rad(85.))).number(0.).number(0.).number(std::sin(vpMath::rad(85.)));
    out.byte(0).byte(0xff);
    settings(out, 1 | 2, 1, 0, 0.);
    twist(out, 0., 0.3);
    save(dir, "half-turn", out.bytes());
  }
}

// One feature built with buildFrom(), no desired feature, all components; then the settings byte and the gains.
FuzzOutput oneFeature(uint8_t kind, const std::vector<double> &values)
{
  FuzzOutput out;
  out.byte(0).byte(kind).byte(kind == 2 || kind == 0 ? 1 : 0);
  for (double x : values)
    out.number(x);
  out.byte(0).byte(0xff);
  return out;
}

void servoRegressions(const std::string &dir)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> cdMc = {0.1, 0., 0.5, 0.1, 0.2, 0.3};
  {
    // setErrorDerivative() with 5, one past the last type.
    FuzzOutput out = oneFeature(0, cdMc);
    settings(out, 1 | 4, 0, 5, 0.05);
    twist(out, 0., 0.);
    save(dir, "edot-type-outside-list", out.bytes());
  }
  {
    // No setGains(): the task commands nothing while the error is 0.1 m.
    FuzzOutput out = oneFeature(0, cdMc);
    out.byte(0);
    twist(out, 0., 0.);
    save(dir, "gains-not-set", out.bytes());
  }
  {
    // c t_o against the quaternion of a pose, of the same dimension.
    FuzzOutput out;
    out.byte(0).byte(4).byte(2).number(0.1).number(0.).number(0.8);
    out.byte(1 | (0 << 1)).byte(0xff);
    pose(out, vpHomogeneousMatrix(0., 0., 0.5, 0., 0., 0.1));
    settings(out, 1, 0, 0, 0.);
    twist(out, 0., 0.);
    save(dir, "desired-of-another-type", out.bytes());
  }
  {
    // c t_o against a desired c t_o never built.
    FuzzOutput out;
    out.byte(0).byte(4).byte(2).number(0.1).number(0.).number(0.8);
    out.byte(1 | (4 << 1)).byte(0xff).byte(3);
    settings(out, 1, 0, 0, 0.);
    twist(out, 0., 0.);
    save(dir, "desired-never-built", out.bytes());
  }
  {
    // Finite inputs, non-finite outputs: an image point at x = 1e300 (interaction() holds -(1 + x^2)), a point at
    // Z = 1e-300 (its L-dot holds 1/Z^2), c t_o of 1e300 m turning at 1e10 rad/s (L-dot holds t x w).
    FuzzOutput out = oneFeature(5, {1e300, 0., 1.});
    settings(out, 1, 0, 0, 0.);
    twist(out, 0.1, 0.1);
    save(dir, "point-x-1e300", out.bytes());
  }
  {
    FuzzOutput out = oneFeature(5, {0.1, 0.1, 1e-300});
    settings(out, 1, 0, 0, 0.);
    twist(out, 0.1, 0.1);
    save(dir, "point-Z-1e-300", out.bytes());
  }
  {
    FuzzOutput out;
    out.byte(0).byte(4).byte(2).number(1e300).number(1e300).number(1.).byte(0).byte(0xff);
    settings(out, 1, 0, 0, 0.);
    twist(out, 0., 1e10);
    save(dir, "translation-t-1e300", out.bytes());
  }
  {
    // A NaN twist, refused by the task; the features' L-dot must refuse it too or stay finite.
    FuzzOutput out = oneFeature(0, cdMc);
    settings(out, 1, 0, 0, 0.);
    twist(out, nan, 0.);
    save(dir, "twist-nan", out.bytes());
  }
}

// fuzzTagPoseEstimator: width, height, quad decimate, pose method, flags, tag size, px, py, u0, v0, pixels.
// What a tag input holds in place of the rendering's tag size and intrinsics, when set.
struct Written {
  std::optional<double> tag, px, py, u0, v0;
};

// A rendered tag, the input holding the rendering's tag size and intrinsics unless \e written says otherwise.
void tagSeed(const std::string &dir, const std::string &name, unsigned int width, unsigned int height, float decimate,
             uint8_t method, const vpHomogeneousMatrix &cMo, double noise, const Written &written = Written())
{
  const double f = 1.2 * width, tag = 0.06;
  const vpCameraParameters cam(f, f, 0.5 * (width - 1), 0.5 * (height - 1));
  vpSimulatedTagCamera camera(cam, width, height, tag, 0);
  if (noise > 0.)
    camera.setNoise(noise, 1);
  vpImage<unsigned char> I;
  camera.acquire(I, cMo);
  vpTagPoseEstimator estimator(tag, 0, cam);
  estimator.setQuadDecimate(decimate);
  std::string outcome;
  try {
    outcome = estimator.track(I) == vpTagPoseEstimator::TAG_DETECTED ? "detected" : "not detected";
  } catch (const vpException &e) {
    outcome = std::string("refused: ") + e.getMessage();
  }
  std::cout << "tag input " << name << ": " << outcome << std::endl;
  FuzzOutput out;
  out.byte(static_cast<uint8_t>(width)).byte(static_cast<uint8_t>(height)).put(decimate).byte(method).byte(3);
  out.number(written.tag.value_or(tag)).number(written.px.value_or(f)).number(written.py.value_or(f));
  out.number(written.u0.value_or(cam.get_u0())).number(written.v0.value_or(cam.get_v0()));
  for (unsigned int k = 0; k < width * height; ++k)
    out.byte(I.bitmap[k]);
  save(dir, name, out.bytes());
}

void tagSeeds(const std::string &dir)
{
  const uint8_t vvs = vpDetectorAprilTag::HOMOGRAPHY_VIRTUAL_VS;
  tagSeed(dir, "front-64", 64, 64, 1.f, vvs, vpHomogeneousMatrix(0., 0., 0.1, 0., 0., 0.), 0.);
  tagSeed(dir, "tilted-96", 96, 96, 2.f, vvs, vpHomogeneousMatrix(0.005, -0.003, 0.11, vpMath::rad(25.), 0.1, 0.3), 0.);
  tagSeed(dir, "noisy-128x96", 128, 96, 2.f, vpDetectorAprilTag::HOMOGRAPHY_ORTHOGONAL_ITERATION,
          vpHomogeneousMatrix(0., 0.01, 0.14, 0.2, vpMath::rad(-20.), 1.), 4.);
  tagSeed(dir, "far-48", 48, 48, 1.f, vpDetectorAprilTag::HOMOGRAPHY, vpHomogeneousMatrix(0., 0., 0.14, 0., 0., 0.),
          0.);
  tagSeed(dir, "out-of-view-32", 32, 32, 2.f, vvs, vpHomogeneousMatrix(1., 0., 0.3, 0., 0., 0.), 0.);
}

// The cases of issue 9: images too small for apriltag (a SEGV), a NaN focal length (an abort), a negative one (a
// mirrored pose); then what fuzzing found.
void tagRegressions(const std::string &dir)
{
  const uint8_t vvs = vpDetectorAprilTag::HOMOGRAPHY_VIRTUAL_VS;
  const vpHomogeneousMatrix front(0., 0., 0.1, 0., 0., 0.);
  tagSeed(dir, "image-1x1", 1, 1, 2.f, vvs, front, 0.);
  tagSeed(dir, "image-3x3", 3, 3, 2.f, vvs, front, 0.);
  tagSeed(dir, "px-nan", 64, 64, 1.f, vvs, front, 0., {{}, std::numeric_limits<double>::quiet_NaN()});
  tagSeed(dir, "px-negative", 64, 64, 1.f, vvs, front, 0., {{}, -76.8});
  // Found by fuzzing: a 1e-300 m tag (GSL's SVD aborts), a focal length below one pixel or pixels 1e5 times higher
  // than wide (the tag behind the camera), apriltag's orthogonal iteration aborting on a focal length of 1e6 px or
  // on a principal point 5e5 or 1.3e305 px away.
  const uint8_t oi = vpDetectorAprilTag::HOMOGRAPHY_ORTHOGONAL_ITERATION;
  tagSeed(dir, "tag-size-1e-300", 64, 64, 1.f, vvs, front, 0., {1e-300});
  tagSeed(dir, "px-below-one-pixel", 64, 64, 1.f, vvs, front, 0., {{}, 0.5});
  tagSeed(dir, "pixels-1e5-higher-than-wide", 64, 64, 1.f, vvs, front, 0., {{}, 1., 1e5});
  tagSeed(dir, "orthogonal-iteration-px-1e6", 64, 64, 1.f, oi, front, 0., {{}, 1e6, 1e6});
  tagSeed(dir, "orthogonal-iteration-u0-5e5", 64, 64, 1.f, oi, front, 0., {{}, {}, {}, 5e5});
  tagSeed(dir, "orthogonal-iteration-v0-1e305", 128, 96, 2.f, oi,
          vpHomogeneousMatrix(0., 0.01, 0.14, 0.2, vpMath::rad(-20.), 1.), 4., {{}, {}, {}, {}, -1.3e305});
}

void saveCommandLines(const std::string &dir, const std::string &prefix,
                      const std::vector<std::vector<std::string>> &lines)
{
  for (size_t k = 0; k < lines.size(); ++k) {
    std::string bytes;
    for (const std::string &a : lines[k])
      bytes += a + '\0';
    save(dir, prefix + std::to_string(k), bytes);
  }
}

// The command lines of issue 9, each refused now.
void optionRegressions(const std::string &dir)
{
  saveCommandLines(dir, "issue-9-",
                   {{"--sigma-t", "-1"},
                    {"--occlusion", "-1"},
                    {"--duration", "1e308"},
                    {"--seeds", "1000000000", "--list"},
                    {"--torque-rate", "1e6"},
                    {"--torque-rate", "2000"},
                    {"--real-so-kd", "-3"}});
}

// fuzzExperimentOptions: the arguments after the program name, each ended by a NUL byte.
void optionSeeds(const std::string &dir)
{
  const std::vector<std::vector<std::string>> lines = {
      {"--list"},
      {"--scenario", "fixed-L2,tracking-L2", "--noise", "0,1", "--seed", "3", "--duration", "2", "--no-plots",
       "--list"},
      {"--controller", "SO", "--edot", "Lv,fd", "--seeds", "3", "--servo-rate", "50", "--torque-rate", "1000",
       "--physics-rate", "2000", "--log-rate", "50", "--list"},
      {"--sigma-t", "0.01", "--sigma-r", "1", "--sigma-px", "0.5", "--so-kp", "4", "--so-kd", "4", "--fo-kp", "1",
       "--fo-mu", "0", "--fo-gamma", "4", "--fd-dt", "0.02", "--list"},
      {"--scenario", "real-L1", "--real-so-kp", "5", "--real-so-kd", "0.5", "--real-fo-kp", "0.3", "--occlusion", "4",
       "--occlusion-duration", "0.5", "--free-camera", "--velocity-limits", "nominal", "--list"},
      {"--mass-scale", "1.2", "--friction-scale", "0", "--exact-mapping", "--out", "/tmp/x", "--quiet", "--list"},
      {"--help"},
  };
  saveCommandLines(dir, "command-line-", lines);
}
#ifdef SOVS_HAVE_MERGE
// fuzzMergeShards: shard 1/1 of the study of \e args as the study writes it, with made-up time series and metrics:
// shard.txt (its sizes, hashes and checksum as the target's placeholders, after \e edit), NUL, metrics.csv, then
// for each run NUL, its file name, a line break and its time series.
std::string shardFolder(std::vector<std::string> args, const std::function<std::string(std::string)> &edit = nullptr)
{
  args.insert(args.begin(), "sovs-experiments");
  args.insert(args.end(), {"--shard", "1/1"});
  std::vector<const char *> argv;
  for (const std::string &a : args)
    argv.push_back(a.c_str());
  const std::string model = vpArmDescription::gen3().model_file;
  const sovs::study::CommandLine cl = sovs::study::parseCommandLine(static_cast<int>(argv.size()), argv.data(), model);
  const sovs::study::Plan plan = sovs::study::makePlan(cl);
  sovs::study::ShardManifest m;
  m.index = m.count = 1;
  m.total = plan.runs.size();
  m.args = cl.study_args;
  m.settings = sovs::study::studySettings(cl, model);
  std::string metrics = sovs::study::metricsHeader(cl.sweep.name) + "\n", series;
  for (size_t i = 0; i < plan.runs.size(); ++i) {
    sovs::study::RunResult r;
    r.spec = plan.runs[i];
    r.csv = r.spec.id() + ".csv";
    r.metrics.t_conv = 0.15;
    r.metrics.err_t_final = 0.002 * static_cast<double>(i + 1);
    r.metrics.err_r_final = 0.3;
    r.metrics.rms_err_t = 0.05;
    r.metrics.rms_err_r = 4.;
    r.metrics.path_ratio = 1.02;
    r.metrics.tau_tv = 2.;
    r.metrics.tau_max = 9.;
    r.metrics.sigma_min_J = 0.1;
    metrics += (r.spec.sweep_name.empty() ? "" : r.spec.sweep_value + ",") + sovs::study::metricsRow(r) + "\n";
    const std::string bytes =
        "time,err_t,err_r\n0,0.1,10\n0.1,0.05,5\n0.2," + std::to_string(0.002 * static_cast<double>(i + 1)) + ",0.3\n";
    sovs::study::ShardRun run;
    run.file = r.csv;
    run.digest.size = bytes.size();
    run.digest.hash = sovs::study::fnv1a64(bytes.data(), bytes.size());
    run.metrics = r.metrics;
    m.runs.push_back(run);
    series += std::string(1, '\0') + r.csv + "\n" + bytes;
  }
  m.metrics_csv.size = metrics.size();
  m.metrics_csv.hash = sovs::study::fnv1a64(metrics.data(), metrics.size());
  std::string text = sovs::study::manifestText(m);
  auto placeholders = [&](const std::string &file, const sovs::study::FileDigest &d) {
    const std::string from = "\t" + std::to_string(d.size) + "\t" + sovs::study::hexHash(d.hash) + "\t";
    const size_t at = text.find(from.substr(0, from.size() - 1));
    if (at != std::string::npos)
      text.replace(at, from.size() - 1, "\t@SIZE:" + file + "@\t@HASH:" + file + "@");
  };
  placeholders("metrics.csv", m.metrics_csv);
  for (const sovs::study::ShardRun &run : m.runs)
    placeholders(run.file, run.digest);
  text = text.substr(0, text.rfind("checksum\t"));
  if (edit)
    text = edit(text);
  return text + "checksum\t@CHECKSUM@\n" + std::string(1, '\0') + metrics + series;
}

const std::vector<std::string> one_run = {"--scenario", "fixed-L1", "--controller", "SO", "--edot", "Lv",
                                          "--noise",    "0",        "--duration",   "0.2"};

void mergeSeeds(const std::string &dir)
{
  save(dir, "one-run", shardFolder(one_run));
  save(dir, "sweep",
       shardFolder({"--scenario", "fixed-L2", "--controller", "FO,SO", "--edot", "Lv", "--noise", "0", "--duration",
                    "0.5", "--sweep", "so-kp=4,8"}));
  save(dir, "real", shardFolder({"--scenario", "real-L1", "--controller", "SO", "--edot", "fd", "--duration", "1"}));
}

// The damaged and mixed shards that once crashed or fooled the merge, as shard folders.
void mergeRegressions(const std::string &dir)
{
  auto replace = [](const std::string &from, const std::string &to) {
    return [=](std::string t) {
      const size_t at = t.find(from);
      return at == std::string::npos ? t : t.replace(at, from.size(), to);
    };
  };
  save(dir, "issue-17-shards-4000000000", shardFolder(one_run, replace("shard\t1/1", "shard\t1/4000000000")));
  // --help among the recorded arguments of a sweep left its option sets empty, and makePlan read past them.
  save(dir, "issue-17-help-in-a-sweep",
       shardFolder(
           {"--scenario", "fixed-L1", "--controller", "SO", "--edot", "Lv", "--noise", "0", "--sweep", "so-kp=4,8"},
           replace("setting\t", "arg\t--help\nsetting\t")));
  save(dir, "issue-17-gain-no-run-used", shardFolder(one_run, replace("setting\t", "arg\t--so-kp\narg\t5\nsetting\t")));
  // lost_frames and scaled_steps are the 22nd and 23rd fields of a run record.
  auto field = [](size_t k, const std::string &value) {
    return [=](std::string t) {
      size_t at = t.find("\nrun\t") + 1;
      for (size_t i = 0; i < k; ++i)
        at = t.find('\t', at) + 1;
      return t.replace(at, t.find('\t', at) - at, value);
    };
  };
  save(dir, "issue-17-lost-frames-1e300", shardFolder(one_run, field(22, "1e300")));
  save(dir, "issue-17-scaled-steps-minus-5", shardFolder(one_run, field(23, "-5")));
  std::string random = shardFolder(one_run);
  for (size_t k = random.rfind('\n', random.size() - 2) + 1; k < random.size(); ++k)
    random[k] = static_cast<char>(1 + (k * 2654435761u >> 11) % 255);
  save(dir, "issue-17-series-of-random-bytes", random);
}
#endif
// fuzzRunLog: the text of a run's CSV time series, as sovs-experiments writes it (here with a few of its columns).
std::string runCsv(const std::vector<std::string> &times, const std::string &err_t = "0.01")
{
  std::string csv = "time,q0,q1,x,y,z,err_t,err_r,px_u0,px_v0,tau_norm\n";
  for (size_t i = 0; i < times.size(); ++i)
    csv += times[i] + ",0.1,-0.2,0.3,0.4,0.5," + (i == 1 ? err_t : std::string("0.01")) + ",2.5,640.5,360.25,3\n";
  return csv;
}

void runLogSeeds(const std::string &dir)
{
  save(dir, "run-five-rows", runCsv({"0", "0.001", "0.002", "0.003", "0.004"}));
  save(dir, "run-cut-short", runCsv({"0", "0.02", "0.04"}) + "0.06,0.1,-0.2");
  save(dir, "run-one-row", runCsv({"1.5"}));
}

// Each case that once crashed or fooled the CSV reader: a time span of billions of frames, a value that is not
// finite, a time that goes back, repeated and nameless columns.
void runLogRegressions(const std::string &dir)
{
  save(dir, "issue-17-times-0-1e8", runCsv({"0", "1e8"}));
  save(dir, "issue-17-times-0-1e300", runCsv({"0", "1e300"}));
  save(dir, "issue-17-times-huge-span", runCsv({"-1.7e308", "1.7e308"}));
  save(dir, "issue-17-err_t-nan", runCsv({"0", "0.04", "0.08"}, "nan"));
  save(dir, "issue-17-err_t-inf", runCsv({"0", "0.04", "0.08"}, "-inf"));
  save(dir, "issue-17-time-back", runCsv({"0", "0.04", "0.02"}));
  save(dir, "issue-17-time-nan", runCsv({"0", "nan"}));
  save(dir, "issue-17-repeated-column", "time,x,x\n0,1,2\n");
  save(dir, "issue-17-nameless-column", "time,,x\n0,1,2\n");
}
} // namespace

int main(int argc, char **argv)
{
  if (argc != 3) {
    std::cerr << "usage: " << argv[0] << " <corpus dir> <regressions dir>" << std::endl;
    return EXIT_FAILURE;
  }
  try {
    const std::string corpus = argv[1], regressions = argv[2];
    servoSeeds(corpus + "/fuzzServoSecondOrder");
    tagSeeds(corpus + "/fuzzTagPoseEstimator");
    optionSeeds(corpus + "/fuzzExperimentOptions");
    servoRegressions(regressions + "/fuzzServoSecondOrder");
    tagRegressions(regressions + "/fuzzTagPoseEstimator");
    optionRegressions(regressions + "/fuzzExperimentOptions");
#ifdef SOVS_HAVE_MERGE
    mergeSeeds(corpus + "/fuzzMergeShards");
    mergeRegressions(regressions + "/fuzzMergeShards");
#endif
    runLogSeeds(corpus + "/fuzzRunLog");
    runLogRegressions(regressions + "/fuzzRunLog");
  } catch (const vpException &e) {
    std::cerr << "makeSeedCorpus: " << e.getMessage() << std::endl;
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
