// SPDX-License-Identifier: GPL-3.0-or-later
// --shard K/N and --merge DIR...: a study split over processes or machines, then put back together.
#ifndef sovs_merge_h
#define sovs_merge_h

#include <fstream>
#include <string>

#include "options.h"
#include "scheduler.h"

namespace study
{
//! The runs i of \e plan with i mod \e count = \e index - 1 (round robin, so that each shard gets its share of
//! every scenario, the slow section IV runs included).
Plan shardOf(const Plan &plan, unsigned int index, unsigned int count);

/*!
  Writes DIR/shard.txt for a shard of \e cl's study whose whole plan has \e total runs: "sovs-experiments shard
  K/N", "runs T", then the study's arguments (CommandLine::study_args), one per line.
  \exception vpException::badValue : an argument holds a line break; vpException::ioError : a failed write.
*/
void writeShardManifest(const CommandLine &cl, size_t total);

/*!
  DIR/shard-metrics.txt, the metrics of a shard's runs at full precision (metrics.csv rounds them), one line per run
  in the order of metrics.csv, so that the merged report.md is the unsharded study's byte for byte.
*/
class ShardMetricsFile
{
public:
  explicit ShardMetricsFile(const std::string &dir);
  //! \exception vpException::ioError : a failed write.
  void append(const RunResult &r);

private:
  std::string path;
  std::ofstream f;
};

/*!
  --merge: reads the shard.txt and metrics.csv of every folder of \e cl.merge_dirs, plans the study again from the
  recorded arguments, and writes into --out metrics.csv (the shards' rows in plan order, as the unsharded study
  writes them), the runs' time series (hard links, or copies across file systems), report.md (from the metrics of
  shard-metrics.txt) and the figures.
  \exception vpException::badValue : a folder that is not a shard, shards of different studies, a shard given
  twice or missing, a run in two shards or in none (the message names them); vpException::ioError : a file that
  cannot be read or written.
  \return The number of runs merged.
*/
size_t mergeShards(const CommandLine &cl, const std::string &default_model);
} // namespace study

#endif
