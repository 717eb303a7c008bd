/// @file make_corpus.cpp
/// Writes the seed files of fuzz_config (the default CPG params),  fuzz_model and fuzz_weights:
/// small real networks made by the library (reservoir size 4, so the fuzzer spends its time on
/// structure, not on numbers), plus truncated and mangled copies. Usage: fuzz_make_corpus
/// <fuzz/corpus folder>.
#include <fmt/format.h>

#include <array>
#include <filesystem>
#include <string>

#include "neurohex/control/controller.hpp"
#include "neurohex/control/weights_file.hpp"
#include "neurohex/core/atomic_file.hpp"
#include "neurohex/core/config.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/cpg/cpg.hpp"
#include "neurohex/reservoir/model_file.hpp"

namespace {
constexpr int kSmallReservoir = 4;  ///< neurons of the seed networks

neurohex::reservoir::Esn small_net(std::uint64_t seed, neurohex::reservoir::ReadoutMode mode,
                                   int inputs, int outputs) {
  neurohex::reservoir::EsnParams p;
  p.reservoir.size = kSmallReservoir;
  p.readout.mode = mode;
  neurohex::reservoir::Esn net(p, inputs, outputs, seed);
  for (int t = 0; t < 20; ++t) {  // a little training so the readout and ρ are not trivial
    net.step(std::vector<double>(static_cast<std::size_t>(inputs), 0.1 * t));
    net.train(t % outputs, 0.5);
  }
  return net;
}

void write(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  neurohex::write_file_atomically(path, text);
  fmt::print("{} ({} bytes)\n", path.string(), text.size());
}
}  // namespace

int main(int argc, char** argv) {
  using namespace neurohex;
  if (argc != 2) {
    fmt::print(stderr, "usage: fuzz_make_corpus <fuzz/corpus folder>\n");
    return kExitBadInput;
  }
  const std::filesystem::path dir(argv[1]);
  const auto gated = small_net(1, reservoir::ReadoutMode::Gated, 1, 3);
  const auto paper = small_net(2, reservoir::ReadoutMode::PaperSum, 2, 2);
  const std::string model = reservoir::model_to_json(gated);
  write(dir / "fuzz_model" / "gated.json", model);
  write(dir / "fuzz_model" / "paper_sum.json", reservoir::model_to_json(paper));
  write(dir / "fuzz_model" / "truncated.json", model.substr(0, model.size() / 2));

  std::array<reservoir::Esn, kLegCount> legs{small_net(11, reservoir::ReadoutMode::Gated, 1, 3),
                                             small_net(12, reservoir::ReadoutMode::Gated, 1, 3),
                                             small_net(13, reservoir::ReadoutMode::Gated, 1, 3),
                                             small_net(14, reservoir::ReadoutMode::Gated, 1, 3),
                                             small_net(15, reservoir::ReadoutMode::Gated, 1, 3),
                                             small_net(16, reservoir::ReadoutMode::Gated, 1, 3)};
  std::array<const reservoir::Esn*, kLegCount> ptrs{};
  for (std::size_t i = 0; i < legs.size(); ++i) ptrs[i] = &legs[i];
  const std::string weights = control::weights_to_json(ptrs, R"({"seed": 1, "steps": 20})");
  write(dir / "fuzz_weights" / "six_legs.json", weights);
  write(dir / "fuzz_weights" / "truncated.json", weights.substr(0, weights.size() * 3 / 4));
  write(dir / "fuzz_weights" / "single_model.json", model);

  const YAML::Node defaults = params_to_yaml(cpg::CpgParams{});
  write(dir / "fuzz_config" / "cpg_defaults.yaml", YAML::Dump(defaults) + "\n");
  YAML::Emitter flow;
  flow << YAML::Flow << defaults;
  write(dir / "fuzz_config" / "cpg_defaults_flow.yaml", std::string(flow.c_str()) + "\n");
  return kExitOk;
}
