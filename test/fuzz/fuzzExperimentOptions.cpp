// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz target: the option parser of sovs-experiments on an arbitrary command line (the input's NUL-separated
// strings are the arguments after the program name). A vpException is an accepted outcome. A crash, a sanitizer
// report, another exception, or a command line accepted with a value the runs cannot use (a non-finite number, a
// rate that does not divide the next one, no seed), is a defect.
#include <cmath>
#include <string>
#include <vector>

#include <visp3/core/vpException.h>
#include <visp3/robot_mujoco/vpArmDescription.h>

#include <visp3/study/options.h>
#include "fuzzInput.h"

namespace
{
const size_t maxArguments = 64;

void requireMultiple(double slow, double fast, const char *what)
{
  const double n = fast / slow;
  if (!(n >= 1. && std::fabs(n - std::round(n)) <= 1e-9 * n))
    fuzzDefect(std::string("accepted rates that do not divide: ") + what);
}

void requireUsable(const sovs::study::CommandLine &c)
{
  const sovs::study::Options &o = c.options;
  for (double x :
       {o.servo_rate,  o.torque_rate,    o.physics_rate, o.log_rate,   o.fd_dt,           o.sigma_t,
        o.sigma_r_deg, o.sigma_px,       o.so_kp,        o.so_kd,      o.fo_kp,           o.fo_mu,
        o.fo_gamma,    o.real_fo_kp,     o.real_so_kp,   o.real_so_kd, o.occlusion_start, o.occlusion_duration,
        o.mass_scale,  o.friction_scale, c.duration})
    if (!std::isfinite(x))
      fuzzDefect("accepted a non-finite value");
  requireMultiple(o.servo_rate, o.torque_rate, "servo and torque");
  requireMultiple(o.torque_rate, o.physics_rate, "torque and physics");
  requireMultiple(o.log_rate, o.torque_rate, "log and torque");
  if (!(o.fd_dt > 0.) || o.out_dir.empty() || c.seeds.empty() || c.seeds.size() > 1000)
    fuzzDefect("accepted an unusable finite-difference step, output folder or seed list");
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  std::vector<std::string> args(1, "sovs-experiments");
  std::string current;
  for (size_t k = 0; k < size && args.size() <= maxArguments; ++k) {
    if (data[k] == 0) {
      args.push_back(current);
      current.clear();
    } else {
      current += static_cast<char>(data[k]);
    }
  }
  if (!current.empty() && args.size() <= maxArguments)
    args.push_back(current);
  std::vector<const char *> argv;
  for (const std::string &a : args)
    argv.push_back(a.c_str());

  try {
    const sovs::study::CommandLine c = sovs::study::parseCommandLine(static_cast<int>(argv.size()), argv.data(),
                                                                     vpArmDescription::gen3().model_file);
    if (c.help)
      return 0;
    requireUsable(c);
  } catch (const vpException &) {
  }
  return 0;
}
