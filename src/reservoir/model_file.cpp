#include "neurohex/reservoir/model_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <type_traits>

#include "neurohex/core/atomic_file.hpp"
#include "neurohex/core/config.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/core/escape.hpp"
#include "neurohex/core/series_io.hpp"

namespace neurohex::reservoir {

namespace {
using nlohmann::json;

// ---- params <-> JSON, through visit_fields ----------------------------------------------

template <class E>
std::string enum_to_text(E value) {
  for (const auto& [v, text] : enum_names(value)) {
    if (v == value) return std::string(text);
  }
  return "?";
}

class JsonWriter {
 public:
  explicit JsonWriter(json& out) : out_(out) {}
  template <class T>
  void operator()(std::string_view key, T& field) {
    if constexpr (config_detail::NamedEnum<T>) {
      out_[std::string(key)] = enum_to_text(field);
    } else if constexpr (config_detail::HasFields<T>) {
      json sub = json::object();
      JsonWriter w(sub);
      field.visit_fields(w);
      out_[std::string(key)] = sub;
    } else {
      out_[std::string(key)] = field;
    }
  }

 private:
  json& out_;
};

[[noreturn]] void fail(std::string_view source, std::string_view where, std::string_view what) {
  throw InputError(fmt::format("{}: {}: {}", source, where, what));
}

const json& member(const json& node, std::string_view source, const std::string& where,
                   std::string_view key) {
  if (!node.is_object()) fail(source, where, "must be an object");
  const auto it = node.find(std::string(key));
  if (it == node.end()) fail(source, where, fmt::format("missing key '{}'", key));
  return *it;
}

double finite_number(const json& v, std::string_view source, const std::string& where) {
  if (!v.is_number()) fail(source, where, "must be a finite number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) fail(source, where, "must be a finite number");
  return d;
}

// Magnitude limits of a loaded model. A finite but absurd number still overflows to Inf and
// then NaN within a step (1e308 + 1e308, Inf − Inf), so every stored number is bounded:
/// the state is the output of leaky tanh neurons, a convex mix of values in [−1, 1];
constexpr double kMaxStateMagnitude = 1.0;
/// weights, gains, biases and readouts: trained values are O(1)–O(10) (`neurohex fm eval
/// --save` on the recordings: |w| < 10); 10⁶ keeps a prediction of N ≤ 5000 states finite
/// and flags a hand-edited or corrupt file;
constexpr double kMaxWeightMagnitude = 1e6;
/// RLS covariances start at I/δ and shrink as the readout learns; 10¹⁰⁰ keeps P·x and xᵀPx
/// finite for N ≤ 5000 (N² · 10¹⁰⁰ ≪ 10³⁰⁸).
constexpr double kMaxCovarianceMagnitude = 1e100;

double bounded_number(const json& v, double bound, std::string_view source,
                      const std::string& where) {
  const double d = finite_number(v, source, where);
  if (std::abs(d) > bound) {
    fail(source, where,
         fmt::format("{:g} is out of range: a stored value must lie in [{:g}, {:g}]", d, -bound,
                     bound));
  }
  return d;
}

/// Refuses keys of `node` (an object) that are not in `known`.
void require_known_keys(const json& node, std::initializer_list<std::string_view> known,
                        std::string_view source, const std::string& where) {
  if (!node.is_object()) fail(source, where, "must be an object");
  for (const auto& [key, value] : node.items()) {
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      std::string valid;
      for (const auto k : known) valid += (valid.empty() ? "" : ", ") + std::string(k);
      fail(source, where, fmt::format("unknown key '{}'; valid keys: {}", printable(key), valid));
    }
  }
}

class JsonReader {
 public:
  JsonReader(const json& node, std::string_view source, std::string where)
      : node_(node), source_(source), where_(std::move(where)) {}

  template <class T>
  void operator()(std::string_view key, T& field) {
    known_.emplace_back(key);
    const json& v = member(node_, source_, where_, key);
    const std::string at = where_ + "." + std::string(key);
    if constexpr (config_detail::NamedEnum<T>) {
      if (!v.is_string()) fail(source_, at, "must be a name");
      const auto name = v.get<std::string>();
      for (const auto& [value, text] : enum_names(field)) {
        if (text == name) {
          field = value;
          return;
        }
      }
      fail(source_, at, fmt::format("unknown value '{}'", name));
    } else if constexpr (config_detail::HasFields<T>) {
      JsonReader sub(v, source_, at);
      field.visit_fields(sub);
      sub.finish();
    } else if constexpr (std::is_same_v<T, bool>) {
      if (!v.is_boolean()) fail(source_, at, "must be true or false");
      field = v.get<bool>();
    } else if constexpr (std::is_integral_v<T>) {
      if (!v.is_number_integer()) fail(source_, at, "must be an integer");
      field = v.get<T>();
    } else {
      field = finite_number(v, source_, at);
    }
  }

  /// Refuses a key that no field read.
  void finish() const {
    for (const auto& [key, value] : node_.items()) {
      if (std::find(known_.begin(), known_.end(), key) == known_.end()) {
        fail(source_, where_, fmt::format("unknown key '{}'", printable(key)));
      }
    }
  }

 private:
  const json& node_;
  std::string_view source_;
  std::string where_;
  std::vector<std::string> known_;
};

// ---- matrices <-> JSON -------------------------------------------------------------------

json matrix_to_json(const Eigen::MatrixXd& m) {
  json rows = json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    json row = json::array();
    for (Eigen::Index c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    rows.push_back(std::move(row));
  }
  return rows;
}

json covariances_to_json(const RlsReadout& readout) {
  json out = json::array();
  for (int i = 0; i < readout.covariance_count(); ++i) {
    out.push_back(matrix_to_json(readout.covariance(i)));
  }
  return out;
}

json vector_to_json(const Eigen::VectorXd& v) {
  json out = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(v[i]);
  return out;
}

Eigen::VectorXd vector_from_json(const json& v, Eigen::Index size, double bound,
                                 std::string_view source, const std::string& where) {
  if (!v.is_array()) fail(source, where, "must be a list of numbers");
  if (static_cast<Eigen::Index>(v.size()) != size) {
    fail(source, where, fmt::format("has {} values, expected {}", v.size(), size));
  }
  Eigen::VectorXd out(size);
  for (Eigen::Index i = 0; i < size; ++i) {
    out[i] = bounded_number(v[static_cast<std::size_t>(i)], bound, source,
                            fmt::format("{}[{}]", where, i));
  }
  return out;
}

Eigen::MatrixXd matrix_from_json(const json& v, Eigen::Index rows, Eigen::Index cols, double bound,
                                 std::string_view source, const std::string& where) {
  if (!v.is_array()) fail(source, where, "must be a list of rows");
  if (static_cast<Eigen::Index>(v.size()) != rows) {
    fail(source, where, fmt::format("has {} rows, expected {}", v.size(), rows));
  }
  Eigen::MatrixXd out(rows, cols);
  for (Eigen::Index r = 0; r < rows; ++r) {
    const std::string row_where = fmt::format("{}: row {}", where, r);
    out.row(r) = vector_from_json(v[static_cast<std::size_t>(r)], cols, bound, source, row_where);
  }
  return out;
}

int positive_int(const json& node, std::string_view source, std::string_view key) {
  const json& v = member(node, source, "model", key);
  if (!v.is_number_integer() || v.get<long long>() < 1 || v.get<long long>() > kMaxReservoirSize) {
    fail(source, key, fmt::format("must be an integer in [1, {}]", kMaxReservoirSize));
  }
  return v.get<int>();
}

void check_header(const json& doc, std::string_view source) {
  if (!doc.is_object()) fail(source, "model", "must be a JSON object");
  const json& format = member(doc, source, "model", "format");
  if (!format.is_string() || format.get<std::string>() != kModelFormat) {
    fail(source, "format", fmt::format("is not '{}' (not a neurohex ESN model)", kModelFormat));
  }
  const json& version = member(doc, source, "model", "version");
  if (!version.is_number_integer() || version.get<long long>() != kModelVersion) {
    fail(source, "version",
         fmt::format("{} is not supported; this program reads version {}", version.dump(),
                     kModelVersion));
  }
}

void check_symmetric(const Eigen::MatrixXd& m, std::string_view source, const std::string& where) {
  const double tol = 1e-9 * std::max(1.0, m.cwiseAbs().maxCoeff());
  if ((m - m.transpose()).cwiseAbs().maxCoeff() > tol) fail(source, where, "is not symmetric");
}

Esn esn_from_document(const json& doc, std::string_view source) {
  check_header(doc, source);
  require_known_keys(
      doc, {"format", "version", "seed", "inputs", "outputs", "params", "weights", "state"}, source,
      "model");
  const int inputs = positive_int(doc, source, "inputs");
  const int outputs = positive_int(doc, source, "outputs");
  const json& seed = member(doc, source, "model", "seed");
  if (!seed.is_number_unsigned()) fail(source, "seed", "must be a non-negative integer");

  EsnParams params;
  JsonReader reader(member(doc, source, "model", "params"), source, "params");
  params.visit_fields(reader);
  reader.finish();
  params.validate(std::string(source) + ": params");

  const Eigen::Index n = params.reservoir.size;
  const json& w = member(doc, source, "model", "weights");
  require_known_keys(w, {"input_weights", "weights", "gain", "bias", "readout", "covariance"},
                     source, "weights");
  constexpr double kW = kMaxWeightMagnitude;
  Reservoir reservoir(params.reservoir,
                      matrix_from_json(member(w, source, "weights", "input_weights"), n, inputs, kW,
                                       source, "weights.input_weights"),
                      matrix_from_json(member(w, source, "weights", "weights"), n, n, kW, source,
                                       "weights.weights"));
  reservoir.gain() =
      vector_from_json(member(w, source, "weights", "gain"), n, kW, source, "weights.gain");
  reservoir.bias() =
      vector_from_json(member(w, source, "weights", "bias"), n, kW, source, "weights.bias");
  const bool shared = params.readout.mode == ReadoutMode::PaperSum;
  RlsReadout readout(params.rls, static_cast<int>(n), outputs, shared);
  const json& covs = member(w, source, "weights", "covariance");
  const std::size_t expected = shared ? 1 : static_cast<std::size_t>(outputs);
  if (!covs.is_array() || covs.size() != expected) {
    fail(source, "weights.covariance",
         fmt::format("must be a list of {} matrices (one per {})", expected,
                     shared ? "model" : "output"));
  }
  std::vector<Eigen::MatrixXd> cov;
  for (std::size_t i = 0; i < expected; ++i) {
    const std::string where = fmt::format("weights.covariance[{}]", i);
    cov.push_back(matrix_from_json(covs[i], n, n, kMaxCovarianceMagnitude, source, where));
    check_symmetric(cov.back(), source, where);
  }
  readout.set(matrix_from_json(member(w, source, "weights", "readout"), outputs, n, kW, source,
                               "weights.readout"),
              cov);

  const json& state = member(doc, source, "model", "state");
  require_known_keys(state, {"x", "learning", "learning_steps"}, source, "state");
  reservoir.set_state(vector_from_json(member(state, source, "state", "x"), n, kMaxStateMagnitude,
                                       source, "state.x (a tanh state)"));
  Esn esn(params, std::move(reservoir), std::move(readout), seed.get<std::uint64_t>());
  const json& learning = member(state, source, "state", "learning");
  if (!learning.is_boolean()) fail(source, "state.learning", "must be true or false");
  esn.set_learning(learning.get<bool>());
  const json& steps = member(state, source, "state", "learning_steps");
  if (!steps.is_number_integer() || steps.get<long long>() < 0) {
    fail(source, "state.learning_steps", "must be a non-negative integer");
  }
  esn.set_learning_steps(steps.get<long long>());
  return esn;
}
}  // namespace

std::string model_to_json(const Esn& model) {
  json doc;
  doc["format"] = kModelFormat;
  doc["version"] = kModelVersion;
  doc["seed"] = model.seed();
  doc["inputs"] = model.inputs();
  doc["outputs"] = model.outputs();
  json params = json::object();
  JsonWriter writer(params);
  EsnParams copy = model.params();
  copy.visit_fields(writer);
  doc["params"] = params;
  const Reservoir& r = model.reservoir();
  doc["weights"] = {{"input_weights", matrix_to_json(r.input_weights())},
                    {"weights", matrix_to_json(r.weights())},
                    {"gain", vector_to_json(r.gain())},
                    {"bias", vector_to_json(r.bias())},
                    {"readout", matrix_to_json(model.readout().weights())},
                    {"covariance", covariances_to_json(model.readout())}};
  doc["state"] = {{"x", vector_to_json(r.state())},
                  {"learning", model.learning()},
                  {"learning_steps", model.learning_steps()}};
  return doc.dump(1) + "\n";
}

Esn model_from_json(std::string_view text, std::string_view source) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {  // parse_error, and out_of_range for number overflow
    throw InputError(fmt::format("{}: not a valid JSON model (truncated or corrupted): {}", source,
                                 escaped(untagged(e.what()))));
  }
  try {
    return esn_from_document(doc, source);
  } catch (const json::exception& e) {
    throw InputError(fmt::format("{}: malformed model: {}", source, escaped(untagged(e.what()))));
  }
}

void save_model(const std::filesystem::path& path, const Esn& model) {
  write_file_atomically(path, model_to_json(model));
}

Esn load_model(const std::filesystem::path& path) {
  return model_from_json(read_text_file(path), path.string());
}

}  // namespace neurohex::reservoir
