// SPDX-License-Identifier: GPL-3.0-or-later
#include <visp3/study/study.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <new>
#include <sstream>

#include <visp3/core/vpException.h>
#include <visp3/core/vpIoTools.h>
#include <visp3/robot_mujoco/vpArmDescription.h>

namespace sovs::study
{
std::string defaultModelFile(const char *argv0)
{
  const std::string exe_dir = vpIoTools::getParent(vpIoTools::getAbsolutePathname(argv0));
  for (const std::string &candidate :
       {exe_dir + "/../share/sovs/" + vpArmDescription::gen3ModelName(), vpArmDescription::gen3().model_file})
    if (vpIoTools::checkFilename(candidate))
      return candidate;
  return vpArmDescription::gen3().model_file;
}

const char *name(Controller c)
{
  return c == Controller::FO ? "FO" : (c == Controller::FOFF ? "FOFF" : "SO");
}

const char *name(Feature f)
{
  // In the order of the enum.
  static const char *const names[] = {"L1", "L2", "G1", "G2", "G3", "T1", "T2"};
  const size_t i = static_cast<size_t>(f);
  return i < sizeof(names) / sizeof(names[0]) ? names[i] : "G3";
}

bool isPbvs(Feature f)
{
  return f == Feature::L1 || f == Feature::L2 || isThetaU(f);
}

bool isThetaU(Feature f)
{
  return f == Feature::T1 || f == Feature::T2;
}

const char *name(EDot e)
{
  // In the order of the enum.
  static const char *const names[] = {"-", "Lv", "Lv-sd", "fd", "motion", "observer"};
  const size_t i = static_cast<size_t>(e);
  return i < sizeof(names) / sizeof(names[0]) ? names[i] : "-";
}

void checkWritten(const std::ostream &f, const std::string &path)
{
  if (f.good())
    return;
  // The failed write is the last system call, so errno says why (ENOSPC on a full disk).
  const int err = errno;
  throw vpException(vpException::ioError, "cannot write '%s'%s%s%s", path.c_str(), err ? " (" : "",
                    err ? std::strerror(err) : "", err ? ")" : "");
}

std::string RunSpec::id() const
{
  std::ostringstream s;
  s << scenario << "_" << name(controller) << "_" << name(feature);
  if (edot != EDot::None)
    s << "_" << name(edot);
  s << "_noise" << (noise ? 1 : 0) << "_seed" << seed;
  if (!sweep_name.empty())
    s << "_" << sweep_name << sweep_value;
  return s.str();
}

int runProgram(const char *program, const std::function<int()> &body)
{
  try {
    return body();
  } catch (const vpException &e) {
    std::cerr << program << ": " << e.getMessage() << std::endl;
  } catch (const std::bad_alloc &) {
    std::cerr << program << ": out of memory" << std::endl;
  } catch (const std::exception &e) {
    std::cerr << program << ": " << e.what() << std::endl;
  } catch (...) {
    std::cerr << program << ": unexpected error" << std::endl;
  }
  return EXIT_FAILURE;
}
} // namespace sovs::study
