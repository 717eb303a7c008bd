#include "entry_points.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

#include "neurohex/control/controller.hpp"
#include "neurohex/control/weights_file.hpp"
#include "neurohex/core/config.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/core/series_io.hpp"
#include "neurohex/cpg/cpg.hpp"
#include "neurohex/reservoir/model_file.hpp"
#include "neurohex/sweep/spec.hpp"

namespace neurohex::fuzz {

namespace {
constexpr std::string_view kSource = "fuzz";
constexpr int kModelSteps = 5;  ///< steps a loaded network is driven to show it is usable
constexpr int kCpgSteps = 20;   ///< steps a valid CPG config is driven

void require(bool ok, std::string_view what) {
  if (!ok) throw FuzzBug(std::string(what));
}

/// NEUROHEX_FUZZ_PARSE_ONLY=1 skips driving the loaded objects (only the parsers are checked).
bool parse_only() {
  static const bool on = [] {
    const char* v = std::getenv("NEUROHEX_FUZZ_PARSE_ONLY");
    return v != nullptr && std::string_view(v) == "1";
  }();
  return on;
}

bool all_finite(const Eigen::VectorXd& v) {
  return v.allFinite();
}

/// Drives a loaded network a few steps, first frozen and then learning, and checks that the
/// state and every output stay finite.
void drive(reservoir::Esn& net) {
  std::vector<double> u(static_cast<std::size_t>(net.inputs()));
  for (const bool learning : {false, true}) {
    net.set_learning(learning);
    for (int t = 0; t < kModelSteps; ++t) {
      for (std::size_t i = 0; i < u.size(); ++i) u[i] = std::sin(0.7 * t + static_cast<double>(i));
      net.step(u);
      require(all_finite(net.reservoir().state()), "model: non-finite reservoir state");
      for (int j = 0; j < net.outputs(); ++j) {
        require(std::isfinite(net.output(j)), "model: non-finite output");
        require(std::isfinite(net.predict(j)), "model: non-finite prediction");
      }
      net.train(t % net.outputs(), 0.5);
    }
  }
}
}  // namespace

void fuzz_series(std::string_view text) {
  const std::vector<double> values = parse_series(text, kSource);
  require(!values.empty(), "series: empty result without an error");
  const auto lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
  require(values.size() <= lines, "series: more values than lines");
  for (const double v : values) require(std::isfinite(v), "series: non-finite value accepted");
}

void fuzz_config(std::string_view text) {
  const YAML::Node root = parse_yaml(text, kSource);
  cpg::CpgParams params;
  load_params(root, std::string(kSource), params);
  params.validate(kSource);

  // Round trip: what is written back must read back to the same params.
  const std::string saved = YAML::Dump(params_to_yaml(params));
  cpg::CpgParams again;
  load_params(parse_yaml(saved, "fuzz-roundtrip"), "fuzz-roundtrip", again);
  require(YAML::Dump(params_to_yaml(again)) == saved, "config: round trip changed the params");
  if (parse_only()) return;

  cpg::Cpg cpg(params);
  cpg::CpgInput input;
  for (int t = 0; t < kCpgSteps; ++t) {
    const cpg::CpgOutput& out = cpg.step(input);
    for (const double q : out.command.target_rad) {
      require(std::isfinite(q), "config: valid CPG params gave a non-finite joint target");
    }
  }
}

void fuzz_model(std::string_view text) {
  reservoir::Esn net = reservoir::model_from_json(text, kSource);
  const std::string saved = reservoir::model_to_json(net);
  require(reservoir::model_to_json(reservoir::model_from_json(saved, "fuzz-roundtrip")) == saved,
          "model: save → load → save changed the text");
  if (parse_only()) return;
  drive(net);
}

void fuzz_weights(std::string_view text) {
  control::LegNetworks nets = control::weights_from_json(text, kSource);
  for (const auto& net : nets) {
    require(net.inputs() == 1 && net.outputs() == static_cast<int>(control::kTrainedGaits.size()),
            "weights: a network of the wrong shape was accepted");
  }
  if (parse_only()) return;
  for (auto& net : nets) drive(net);
}

void fuzz_sweep_spec(std::string_view text) {
  const sweep::SweepSpec spec = sweep::parse_spec(std::string(text), std::string(kSource), "/tmp");
  require(!spec.seeds.empty(), "sweep: no seeds without an error");
  double size = static_cast<double>(spec.seeds.size());
  for (const auto& p : spec.parameters) {
    require(!p.values.empty(), "sweep: a parameter without values was accepted");
    size *= static_cast<double>(p.values.size());
  }
  require(size <= static_cast<double>(sweep::kMaxGridSize), "sweep: grid over the limit accepted");
  if (size > kSmallGrid) return;

  const std::vector<sweep::RunPoint> points = sweep::expand_grid(spec);
  require(static_cast<double>(points.size()) == size, "sweep: grid size is not the product");
  std::set<std::string> ids;
  for (std::size_t i = 0; i < points.size(); ++i) {
    require(points[i].index == i, "sweep: point index out of order");
    require(points[i].values.size() == spec.parameters.size(), "sweep: point misses values");
    ids.insert(points[i].id);
  }
  // Equal specs can repeat a value (e.g. [1, 1]); distinct points must have distinct ids.
  std::set<std::pair<std::vector<std::string>, std::uint64_t>> distinct;
  for (const auto& p : points) distinct.insert({p.values, p.seed});
  require(ids.size() == distinct.size(), "sweep: two different points share an id");
  if (spec.config.empty() && !points.empty()) sweep::point_config(spec, points.front());
}

}  // namespace neurohex::fuzz
