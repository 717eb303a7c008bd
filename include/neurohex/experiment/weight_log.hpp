#pragma once
/// @file weight_log.hpp
/// The readout weights of one leg's forward model sampled during training (Fig. 4 of the
/// paper): one sample per logged step and output row. Training fills it in memory; the CSV
/// `<weights>.weights.csv` (step, gait, output, w0 … w(N−1)) is its text form.
#include <string>
#include <string_view>
#include <vector>

#include "neurohex/cpg/gait.hpp"

namespace neurohex::experiment {

/// One output row of the readout at one step.
struct WeightSample {
  long step = 0;
  cpg::Gait gait = cpg::Gait::Wave;  ///< the gait being trained
  int output = 0;                    ///< readout row (one per trained gait)
  std::vector<double> w;             ///< the row's weights
};

struct WeightLog {
  int size = 0;  ///< weights per row (the reservoir size)
  std::vector<WeightSample> samples;
};

/// The CSV text (header + one line per sample, weights with 6 significant digits).
std::string weight_log_csv(const WeightLog& log);
/// Parses the CSV text of a file written by training; InputError naming `where`, the line and
/// the cell otherwise.
WeightLog parse_weight_log(const std::string& csv, std::string_view where);

}  // namespace neurohex::experiment
