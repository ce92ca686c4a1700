// SPDX-License-Identifier: GPL-3.0-or-later
// The byte layout shared by the fuzz targets and makeSeedCorpus: values are read from the front of the input in
// their in-memory representation, so that a mutated double can become any double (NaN, infinities, denormals).
#ifndef sovs_fuzzInput_h
#define sovs_fuzzInput_h

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpMatrix.h>

class FuzzInput
{
public:
  FuzzInput(const uint8_t *data, size_t size) : m_data(data), m_size(size) {}

  //! The next sizeof(T) bytes as a T; bytes past the end of the input read as zero.
  template <typename T> T take()
  {
    unsigned char bytes[sizeof(T)] = {};
    const size_t n = m_size < sizeof(T) ? m_size : sizeof(T);
    std::memcpy(bytes, m_data, n);
    m_data += n;
    m_size -= n;
    T x;
    std::memcpy(&x, bytes, sizeof(T));
    return x;
  }
  double number() { return take<double>(); }
  uint8_t byte() { return take<uint8_t>(); }
  size_t remaining() const { return m_size; }
  const uint8_t *data() const { return m_data; }

private:
  const uint8_t *m_data;
  size_t m_size;
};

//! The writer of the same layout, for the seed corpus.
class FuzzOutput
{
public:
  template <typename T> FuzzOutput &put(T x)
  {
    m_bytes.append(reinterpret_cast<const char *>(&x), sizeof(T));
    return *this;
  }
  FuzzOutput &number(double x) { return put(x); }
  FuzzOutput &byte(uint8_t x) { return put(x); }
  const std::string &bytes() const { return m_bytes; }

private:
  std::string m_bytes;
};

//! A pose from six numbers: translation (m) and theta-u (rad), as vpHomogeneousMatrix takes them.
inline vpHomogeneousMatrix takePose(FuzzInput &in)
{
  const double tx = in.number(), ty = in.number(), tz = in.number();
  const double ux = in.number(), uy = in.number(), uz = in.number();
  return vpHomogeneousMatrix(tx, ty, tz, ux, uy, uz);
}

//! A defect, not an accepted outcome: libFuzzer records the input as a crash.
[[noreturn]] inline void fuzzDefect(const std::string &what)
{
  std::fprintf(stderr, "sovs fuzz defect: %s\n", what.c_str());
  std::abort();
}

inline void requireFinite(const vpColVector &x, const char *what)
{
  for (unsigned int i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i]))
      fuzzDefect(std::string(what) + "[" + std::to_string(i) + "] = " + std::to_string(x[i]) + " returned");
}

inline void requireFinite(const vpMatrix &M, const char *what)
{
  for (unsigned int i = 0; i < M.getRows(); ++i)
    for (unsigned int j = 0; j < M.getCols(); ++j)
      if (!std::isfinite(M[i][j]))
        fuzzDefect(std::string(what) + "(" + std::to_string(i) + ", " + std::to_string(j) +
                   ") = " + std::to_string(M[i][j]) + " returned");
}

#endif
