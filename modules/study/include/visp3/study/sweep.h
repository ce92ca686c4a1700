// SPDX-License-Identifier: GPL-3.0-or-later
// --sweep NAME=LIST: the selected runs repeated for each value of one numeric option.
#ifndef sovs_sweep_h
#define sovs_sweep_h

#include <ostream>
#include <string>
#include <vector>

#include <visp3/study/study.h>

namespace sovs::study
{
struct CommandLine;
struct Plan;

//! One numeric option of the option table and its values; empty name: no sweep.
struct Sweep {
  std::string name;                //!< the option without its dashes, e.g. "so-kp"
  std::vector<std::string> values; //!< each value as it appears in the run ids and the metrics column
  std::vector<Options> options;    //!< options[k]: the command line's options with the k-th value, checked
};

//! The runs of the command line's selection, repeated for each value of its sweep (value by value), each with its
//! options.
Plan makePlan(const CommandLine &cl);
} // namespace sovs::study

#endif
