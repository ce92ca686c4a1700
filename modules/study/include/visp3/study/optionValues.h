// SPDX-License-Identifier: GPL-3.0-or-later
// Reading one option's value for the programs of sovs: a number within its bounds or an integer, refused with a
// vpException::badValue that names the option and the value.
#ifndef sovs_option_values_h
#define sovs_option_values_h

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>

#include <visp3/core/vpException.h>

namespace sovs_apps
{
//! min <= x <= max, or min < x <= max when min_open; text() states it with the option's metavar.
struct Bounds {
  /*! \var sovs_apps::Bounds::min
    \brief Lower bound.
  */
  double min, max; //!< upper bound, always included
  bool min_open;   //!< \e min itself is excluded

  //! The bounds as a sentence, e.g. "0 < K <= 100" for \e metavar "K".
  std::string text(const std::string &metavar) const
  {
    std::ostringstream s;
    s << min << (min_open ? " < " : " <= ") << metavar << " <= " << max;
    return s.str();
  }
  //! True when \e x is within the bounds.
  bool contains(double x) const { return (min_open ? x > min : x >= min) && x <= max; }
};

//! The closed interval [\e min, \e max].
inline Bounds closed(double min, double max)
{
  return Bounds{min, max, false};
}

//! The interval ]0, \e max].
inline Bounds aboveZero(double max)
{
  return Bounds{0., max, true};
}

//! A finite number within \e b, the whole of \e value.
inline double parseNumber(const std::string &option, const std::string &value, const std::string &metavar,
                          const Bounds &b)
{
  char *end = nullptr;
  errno = 0;
  const double x = std::strtod(value.c_str(), &end);
  if (value.empty() || end != value.c_str() + value.size() || errno == ERANGE || !std::isfinite(x))
    throw vpException(vpException::badValue, "%s expects a number, got '%s'", option.c_str(), value.c_str());
  if (!b.contains(x))
    throw vpException(vpException::badValue, "%s %s is out of bounds: %s", option.c_str(), value.c_str(),
                      b.text(metavar).c_str());
  return x;
}

//! A decimal integer in [min, max], digits only (strtoul would take a sign, spaces and a base prefix).
inline unsigned long parseInteger(const std::string &option, const std::string &value, unsigned long min,
                                  unsigned long max)
{
  const bool digits =
      !value.empty() && value.size() <= 20 && value.find_first_not_of("0123456789") == std::string::npos;
  errno = 0;
  const unsigned long n = digits ? std::strtoul(value.c_str(), nullptr, 10) : 0;
  if (!digits || errno == ERANGE)
    throw vpException(vpException::badValue, "%s expects an integer, got '%s'", option.c_str(), value.c_str());
  if (n < min || n > max)
    throw vpException(vpException::badValue, "%s %s is out of bounds: integer %lu to %lu", option.c_str(),
                      value.c_str(), min, max);
  return n;
}
} // namespace sovs_apps

#endif
