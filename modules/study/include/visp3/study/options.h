// SPDX-License-Identifier: GPL-3.0-or-later
// The command line of sovs-experiments: every option, its bounds and its help line in one table (options.cpp).
#ifndef sovs_options_h
#define sovs_options_h

#include <set>
#include <string>
#include <vector>

#include <visp3/study/study.h>
#include <visp3/study/sweep.h>

namespace sovs::study
{
//! What the command line selects (the runs) and sets (the options shared by all runs).
struct CommandLine {
  Options options; //!< the options shared by all runs
  /*! \brief --scenario: the scenarios to run; large-rotation stands for all the scenarios large-rotation-A. */
  std::set<std::string> scenarios = {"fixed-L1",    "fixed-L2", "fixed-ibvs", "tracking-L2",
                                     "tracking-L1", "real-L1",  "real-L2",    "large-rotation"};
  //! --controller: the controllers to run, where the scenario allows them (see planRuns()).
  std::vector<Controller> controllers = {Controller::FO, Controller::FOFF, Controller::SO};
  //! --feature: the features to run, where the scenario allows them (see planRuns()).
  std::vector<Feature> features = {Feature::L1, Feature::L2, Feature::G1, Feature::G2,
                                   Feature::G3, Feature::T1, Feature::T2};
  bool features_given = false;    //!< --feature was given (see planRuns())
  bool controllers_given = false; //!< --controller was given
  /*! \brief --edot: the estimators of e-dot of the SO runs, each where the scenario allows it (see planRuns()). */
  std::vector<EDot> edots = {EDot::Lv, EDot::LvSd, EDot::Fd, EDot::Motion, EDot::Observer};
  std::vector<bool> noises = {false, true}; //!< --noise: noise-free runs (false), noisy runs (true) or both
  /*! \brief Noisy runs are repeated over 5 seeds so that a claim does not rest on one draw of the noise. */
  std::vector<unsigned int> seeds = {1, 2, 3, 4, 5};
  double duration = -1.;                         //!< in [s]; < 0: each scenario's default
  bool list = false;                             //!< print the runs and exit
  bool video = false;                            //!< a video of each run after it is made
  bool help = false;                             //!< print usage() and exit
  unsigned int jobs = 1;                         //!< runs made at once (--jobs; by default the number of cores)
  /*! \var sovs::study::CommandLine::shard_index
    \brief --shard K/N: K, from 1 (0 without --shard).
  */
  unsigned int shard_index = 0, shard_count = 0; //!< --shard K/N: N; the runs i with i mod N = K - 1 (0/0: all)
  std::vector<std::string> merge_dirs;           //!< --merge DIR...: the shards' folders to merge into --out
  Sweep sweep;                                   //!< --sweep NAME=LIST
  /*! \brief The arguments that define the study, every one but --out, --jobs, --shard, --merge, --quiet, --no-plots,
        --video, --list and --help: what a shard records so that --merge plans the same runs. */
  std::vector<std::string> study_args;
};

/*!
  Reads argv[1] to argv[argc - 1], then checks what involves several options (the rates divide one another, the
  occlusion starts within the run). Nothing is created on disk.
  \param default_model [in] : The plant's MJCF file unless --model is given.
  \exception vpException::badValue : Unknown option, missing value, value out of its bounds (the message names the
  option and the value); vpException::ioError : a model file that does not exist.
*/
CommandLine parseCommandLine(int argc, const char *const argv[], const std::string &default_model);

//! The names (without "--") of the numeric options --sweep can vary.
std::vector<std::string> sweepableOptions();

//! The --help text, with each option's default and bounds.
std::string usage();
} // namespace sovs::study

#endif
