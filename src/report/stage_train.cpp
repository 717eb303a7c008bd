// The training stage of `neurohex reproduce`: train the forward models, or read what an earlier
// training saved next to the given weights.
#include <fmt/format.h>

#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>

#include "neurohex/control/controller.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/core/series_io.hpp"
#include "neurohex/experiment/training.hpp"
#include "neurohex/report/format.hpp"
#include "neurohex/report/stages.hpp"

namespace neurohex::report {

namespace fs = std::filesystem;

namespace {

/// The "nrmse" table of a training log (gait → leg → value or null).
std::vector<std::array<double, kLegCount>> nrmse_of_log(const nlohmann::json& log) {
  std::vector<std::array<double, kLegCount>> table;
  if (!log.contains("nrmse")) return table;
  const auto& nrmse = log["nrmse"];
  for (const auto gait : control::kTrainedGaits) {
    const std::string g(cpg::gait_name(gait));
    if (!nrmse.contains(g)) continue;
    std::array<double, kLegCount> legs{};
    for (const Leg leg : kAllLegs) {
      const std::string l(leg_name(leg));
      const bool number = nrmse[g].contains(l) && nrmse[g][l].is_number();
      legs[static_cast<std::size_t>(leg_index(leg))] =
          number ? nrmse[g][l].get<double>() : std::numeric_limits<double>::quiet_NaN();
    }
    table.push_back(legs);
  }
  return table;
}

experiment::TrainConfig train_config(const ReproduceSettings& s) {
  experiment::TrainConfig t;
  t.steps_per_gait = s.train_steps_per_gait;
  t.eval_steps = s.train_eval_steps;
  t.transition_steps = s.train_transition_steps;
  return t;
}

}  // namespace

std::string train_weights(const StageContext& ctx, TrainSummary& train) {
  const experiment::TrainConfig t = train_config(ctx.settings);
  progress_line(ctx.progress, "training the forward models (gated protocol)");
  auto result = experiment::train_forward_models(t, false);
  const std::string weights = (ctx.out / "weights.json").string();
  experiment::write_training_outputs(weights, t, result);
  train.nrmse = result.nrmse;
  train.weight_log = std::move(result.weight_log);
  return weights;
}

TrainSummary fig4_training(const StageContext& ctx) {
  experiment::TrainConfig t = train_config(ctx.settings);
  t.controller.forward_model.esn.rls = ctx.settings.figures.fig4_rls;
  const auto& rls = t.controller.forward_model.esn.rls;
  progress_line(ctx.progress, fmt::format("Fig. 4: training with RLS forgetting {:g}, beta {:g}",
                                          rls.forgetting, rls.beta));
  auto result = experiment::train_forward_models(t, false);
  TrainSummary s;
  s.nrmse = result.nrmse;
  s.weight_log = std::move(result.weight_log);
  return s;
}

TrainSummary read_training_files(const std::string& weights) {
  TrainSummary train;
  const fs::path log = weights + ".log.json";
  if (fs::exists(log)) {
    try {
      train.nrmse = nrmse_of_log(nlohmann::json::parse(read_text_file(log)));
    } catch (const nlohmann::json::exception& e) {
      throw InputError(
          fmt::format("{}: not valid JSON (the training log of the weights; remake both "
                      "with 'neurohex train'): {}",
                      log.string(), untagged(e.what())));
    }
  }
  const fs::path csv = weights + ".weights.csv";
  if (fs::exists(csv))
    train.weight_log = experiment::parse_weight_log(read_text_file(csv), csv.string());
  return train;
}

}  // namespace neurohex::report
