// SPDX-License-Identifier: GPL-3.0-or-later
#include <visp3/study/study.h>

#include <cerrno>
#include <cstring>
#include <sstream>

#include <visp3/core/vpException.h>
#include <visp3/core/vpIoTools.h>

namespace sovs::study
{
std::string defaultModelFile(const char *argv0)
{
  const std::string exe_dir = vpIoTools::getParent(vpIoTools::getAbsolutePathname(argv0));
  for (const std::string &candidate :
       {exe_dir + "/../share/sovs/kinova_gen3.xml", std::string(SOVS_DATA_DIR) + "/kinova_gen3.xml"})
    if (vpIoTools::checkFilename(candidate))
      return candidate;
  return std::string(SOVS_DATA_DIR) + "/kinova_gen3.xml";
}

const char *name(Controller c)
{
  return c == Controller::FO ? "FO" : (c == Controller::FOFF ? "FOFF" : "SO");
}

const char *name(Feature f)
{
  switch (f) {
  case Feature::L1:
    return "L1";
  case Feature::L2:
    return "L2";
  case Feature::G1:
    return "G1";
  case Feature::G2:
    return "G2";
  case Feature::T1:
    return "T1";
  case Feature::T2:
    return "T2";
  default:
    return "G3";
  }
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
  switch (e) {
  case EDot::Lv:
    return "Lv";
  case EDot::LvSd:
    return "Lv-sd";
  case EDot::Fd:
    return "fd";
  case EDot::Motion:
    return "motion";
  case EDot::Observer:
    return "observer";
  default:
    return "-";
  }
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
} // namespace sovs::study
