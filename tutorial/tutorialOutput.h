// SPDX-License-Identifier: GPL-3.0-or-later
//! \file tutorialOutput.h
//! Where a tutorial writes its files: the folder given by --out, else a fresh temporary folder, never the working
//! directory.
#ifndef SOVS_TUTORIAL_OUTPUT_H
#define SOVS_TUTORIAL_OUTPUT_H

#include <cstdlib>
#include <string>

#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <visp3/core/vpException.h>

//! The folder a tutorial writes into, from its command line `[--out DIR]`: DIR, which must be an existing writable
//! folder, else a new folder `$TMPDIR/NAME-XXXXXX` (`/tmp` without `TMPDIR`).
//! \param argc, argv [in] : the tutorial's command line.
//! \param name [in] : the tutorial's name, the prefix of the temporary folder.
//! \exception vpException::badValue : an unknown argument, `--out` without a folder or naming one that does not
//! exist or cannot be written, or a temporary folder that cannot be made.
inline std::string tutorialOutputFolder(int argc, const char *const argv[], const std::string &name)
{
  std::string out;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--out" && i + 1 < argc && out.empty())
      out = argv[++i];
    else
      throw vpException(vpException::badValue, "%s: unexpected argument '%s' (usage: %s [--out DIR])", name.c_str(),
                        arg.c_str(), argv[0]);
  }
  if (out.empty()) {
    const char *tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp") + "/" + name + "-XXXXXX";
    if (mkdtemp(&pattern[0]) == nullptr)
      throw vpException(vpException::badValue, "%s: cannot make a temporary folder %s", name.c_str(), pattern.c_str());
    return pattern;
  }
  struct stat st;
  if (stat(out.c_str(), &st) != 0 || !S_ISDIR(st.st_mode) || access(out.c_str(), W_OK | X_OK) != 0)
    throw vpException(vpException::badValue, "%s: --out '%s' is not a writable folder", name.c_str(), out.c_str());
  return out;
}

#endif
