// SPDX-License-Identifier: GPL-3.0-or-later
// DIR/shard.txt, the manifest of a --shard run: what --merge needs to plan the study again and to verify each file.
#ifndef sovs_manifest_h
#define sovs_manifest_h

#include <cstdint>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include <visp3/study/study.h>

namespace sovs::study
{
struct CommandLine;

//! The name of a shard's manifest in its folder.
extern const char *const manifest_name;

//! The 64-bit FNV-1a hash of \e n bytes, continuing from \e h (the offset basis for a new hash).
uint64_t fnv1a64(const char *bytes, size_t n, uint64_t h = 14695981039346656037ull);

//! A file's size in bytes and the FNV-1a hash of its bytes.
struct FileDigest {
  uint64_t size = 0;                       //!< in [byte]
  uint64_t hash = 14695981039346656037ull; //!< fnv1a64() of the bytes (by default the offset basis: no byte)
  /*! \brief Same size and same hash. */
  bool operator==(const FileDigest &o) const { return size == o.size && hash == o.hash; }
};

//! One run of a shard: its time series (file name and digest) and its metrics at full precision.
struct ShardRun {
  std::string file;  //!< file name of the time series in the shard's folder (RunSpec::id() + ".csv", no folder)
  FileDigest digest; //!< digest of that file
  Metrics metrics;   //!< the run's metrics
};

/*!
  The manifest of shard K of N, one record a line, the fields of a record separated by tabs:

      sovs-experiments shard manifest
      version    1
      shard      K/N
      runs       T                          (the runs of the whole study)
      arg        ARGUMENT                   (each argument that defines the study, in order; none or more)
      setting    NAME  VALUE                (every option the runs depend on, as parsed; one or more)
      file       metrics.csv  SIZE  HASH
      file       constraints.csv  SIZE  HASH  (a study with --limits-mode or --limits-aware; none without)
      run        FILE  SIZE  HASH  M... C...  (each run made, in plan order; M: its metrics, see manifest.cpp;
                                             C: with constraints.csv, its six columns after the mode)
      checksum   HASH                       (of every byte before this line)

  SIZE is in bytes, HASH the 16 hexadecimal digits of the FNV-1a hash of the file. Every record is required in
  this order, none other is allowed, and each value is bounded (parseManifest()).
*/
struct ShardManifest {
  /*! \var sovs::study::ShardManifest::index
    \brief K of shard K/N, from 1.
  */
  unsigned int index = 0, count = 0;                         //!< N of shard K/N
  size_t total = 0;                                          //!< runs of the whole study
  std::vector<std::string> args;                             //!< CommandLine::study_args
  std::vector<std::pair<std::string, std::string>> settings; //!< studySettings()
  FileDigest metrics_csv;                                    //!< of the shard's metrics.csv
  bool has_constraints = false;                              //!< the shard wrote constraints.csv
  FileDigest constraints_csv;                                //!< of it, with has_constraints
  std::vector<ShardRun> runs;                                //!< the runs the shard made, in plan order
};

//! Largest manifest parseManifest() reads, in bytes.
const uint64_t max_manifest_bytes = 64ull << 20;
//! Largest number of runs a study may plan for --merge.
const size_t max_study_runs = 1000000;

/*!
  Every option the runs of \e cl depend on, by name, with its value as parsed (numbers at full precision): the
  selection, the duration, each field of Options but the output folder, --no-plots and --quiet, and the sweep. A
  model file that is \e default_model is written "(default)", so that a study sharded on one installation merges
  on another.
*/
std::vector<std::pair<std::string, std::string>> studySettings(const CommandLine &cl, const std::string &default_model);

//! The manifest as parseManifest() reads it, its checksum line included.
//! \exception vpException::badValue : an argument, setting or note holds a tab, a line break or another control
//! character, which the format cannot hold.
std::string manifestText(const ShardManifest &m);

/*!
  Reads a manifest written by manifestText(). \e path names the file in the messages.
  \exception vpException::badValue : a record missing, out of order or unknown, a value that is not a number or out
  of its bounds (K/N with 1 <= K <= N <= 10000, at most max_study_runs runs, no more run records than runs), a
  file name with a folder in it, or a checksum that does not match (the message names the file, the line and the
  value).
*/
ShardManifest parseManifest(const std::string &text, const std::string &path);

/*!
  The bytes of \e path, a regular file (not a symbolic link, a device or a folder) of at most \e max_bytes.
  \exception vpException::ioError : a file that cannot be opened or read; vpException::badValue : a link, a file
  that is not regular, or one larger than \e max_bytes (the message names the file).
*/
std::string readRegularFile(const std::string &path, uint64_t max_bytes);

/*!
  The digest of \e path, a regular file (not a symbolic link, a device or a folder) of at most \e max_bytes; with
  \e copy, its bytes are also written there as they are read (the caller checks the digest before keeping the copy).
  With \e series, the file must also read as a time series: printable ASCII lines, the first starting "time,".
  \exception as readRegularFile(); vpException::badValue : not a time series; vpException::ioError : a failed write
  to \e copy (\e copy_path names it).
*/
FileDigest digestFile(const std::string &path, uint64_t max_bytes, bool series, std::ostream *copy = nullptr,
                      const std::string &copy_path = "");

//! The 16 lower-case hexadecimal digits of \e h.
std::string hexHash(uint64_t h);
} // namespace sovs::study

#endif
