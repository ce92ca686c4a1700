// SPDX-License-Identifier: GPL-3.0-or-later
// --shard K/N and --merge DIR...: a study split over processes or machines, then put back together.
#ifndef sovs_merge_h
#define sovs_merge_h

#include <functional>
#include <string>
#include <vector>

#include <visp3/study/options.h>
#include <visp3/study/scheduler.h>

namespace sovs::study
{
//! The runs i of \e plan with i mod \e count = \e index - 1 (round robin, so that each shard gets its share of
//! every scenario, the slow section IV runs included).
Plan shardOf(const Plan &plan, unsigned int index, unsigned int count);

/*!
  Throws, before a shard makes its runs, what writeShardManifest() would throw for \e cl's arguments and settings.
  \exception vpException::badValue : an argument holds a tab, a line break or another control character.
*/
void checkShardManifest(const CommandLine &cl, const std::string &default_model);

/*!
  Writes DIR/shard.txt (manifest.h) for the shard of \e cl's study whose whole plan has \e total runs, once its runs
  \e done are written: the study's arguments and settings, and the size, hash and metrics (at full precision, which
  metrics.csv rounds) of each run, so that --merge can verify every file and write the unsharded report.md byte for
  byte. It is written as shard.txt.part and renamed.
  \exception vpException::badValue : an argument holds a tab, a line break or another control character;
  vpException::ioError : a file that cannot be read back or a failed write.
*/
void writeShardManifest(const CommandLine &cl, const std::string &default_model, size_t total,
                        const std::vector<RunResult> &done);

/*!
  --merge: verifies the folders of \e cl.merge_dirs, then writes into --out metrics.csv (the shards' rows in plan
  order, as the unsharded study writes them) and a copy of each run's time series, and hands the runs, in plan
  order, to \e write_outputs with the study's options (--out, --no-plots and --quiet those of \e cl), which writes
  what the program makes of them (sovs-experiments: report.md and the figures). Nothing is written into --out
  unless every check passes:
  - each folder holds a shard.txt that parseManifest() reads, and no folder is given twice;
  - the shards are those of one study (the same N, number of runs, arguments and settings), each once, none missing;
  - the recorded arguments parse to the recorded settings, plan the recorded number of runs, and hold nothing but
    the study's options;
  - metrics.csv and each time series are regular files (not links) whose size and hash are those of shard.txt, the
    time series printable text starting "time,";
  - each row of metrics.csv is the row of the run's recorded metrics, in the shard's share of the plan, and each
    metric is possible (no negative error or count, no more lost frames or scaled steps than the run had
    samples, a convergence time within the run, a non-finite value only in a run that is not ok).
  \exception vpException::badValue : a check that fails (the message names the file and the value);
  vpException::ioError : a file that cannot be read or written.
  \return The number of runs merged.
*/
size_t mergeShards(const CommandLine &cl, const std::string &default_model,
                   const std::function<void(const std::vector<RunResult> &, const Options &)> &write_outputs);
} // namespace sovs::study

#endif
