#pragma once
/// @file state_codec.hpp
/// The complete state of a reservoir, a controller and the Env's built-in agents as bytes, for
/// pickle: everything their next steps depend on (weights, covariances, reservoir and filter
/// states, IP and regularisation counters, CPG phase, integrators, reflex and backbone state,
/// fault monitor, novelty gates, statistics), so an unpickled object steps on bit for bit as
/// the pickled one would have. Work buffers that every step overwrites are rebuilt, not saved.
///
/// Everything goes through the public checkpoint API of those classes (checkpoint(), restore(),
/// from_checkpoint()), which checks shapes and indices before it changes an object.
///
/// The bytes are for the same build: plain structs are stored as their memory image, so a
/// stream starts with a magic word, a format version and a layout signature (the sizes of
/// those structs); other bytes are refused with InputError naming what was expected.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "neurohex/control/controller.hpp"
#include "neurohex/experiment/adaptive_agent.hpp"
#include "neurohex/experiment/contact_agreement.hpp"
#include "neurohex/experiment/cpg_agent.hpp"
#include "neurohex/reservoir/esn.hpp"

namespace neurohex::python {

/// Appends trivially copyable values, texts, Eigen arrays and vectors; Reader takes them back.
class Bytes {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  void put_text(const std::string& s) {
    put(static_cast<std::uint64_t>(s.size()));
    out += s;
  }
  template <class T>
  void put_optional(const std::optional<T>& v) {
    put(v.has_value());
    put(v.value_or(T{}));
  }
  void put_matrix(const Eigen::MatrixXd& m);
  void put_vector(const Eigen::VectorXd& v);
  template <class T>
  void put_items(const std::vector<T>& items) {
    put(static_cast<std::uint64_t>(items.size()));
    for (const T& item : items) put(item);
  }
  /// Magic word, version and layout signature (see the file comment).
  void put_header(const char (&magic)[9], std::uint32_t version);

  std::string out;
};

class Reader {
 public:
  /// `what` starts every error message (e.g. "Env.set_state").
  Reader(const std::string& in, std::string what) : in_(in), what_(std::move(what)) {}
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v;
    need(sizeof(T));
    std::memcpy(static_cast<void*>(&v), in_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return v;
  }
  std::string get_text();
  template <class T>
  std::optional<T> get_optional() {
    const bool has = get<bool>();
    const T v = get<T>();
    return has ? std::optional<T>(v) : std::nullopt;
  }
  Eigen::MatrixXd get_matrix();
  Eigen::VectorXd get_vector();
  template <class T>
  std::vector<T> get_items() {
    const auto n = get_count(sizeof(T));
    std::vector<T> items;
    items.reserve(n);
    for (std::size_t i = 0; i < n; ++i) items.push_back(get<T>());
    return items;
  }
  /// Checks the magic word (`kind` names it in the message), the version and the layout.
  void check_header(const char (&magic)[9], std::uint32_t version, const std::string& kind);
  /// Throws unless every byte was read.
  void finish() const;
  [[noreturn]] void fail(const std::string& problem) const;
  /// A count of items that take at least `item_size` bytes each; refused when the bytes left
  /// cannot hold that many.
  std::size_t get_count(std::size_t item_size);

 private:
  void need(std::size_t n) const;

  const std::string& in_;
  std::string what_;
  std::size_t at_ = 0;
};

void put_esn(Bytes& b, const reservoir::Esn& esn);
reservoir::Esn get_esn(Reader& r);

/// The controller's checkpoint (control::Controller::checkpoint(): parameters, gait, the six
/// forward models, the start states of their reservoirs, the run state, the learning request).
void put_controller(Bytes& b, const control::Controller& c);
/// Replaces `c` by the saved controller (Controller::from_checkpoint: any network shape).
void get_controller(Reader& r, control::Controller& c);

void put_cpg_agent(Bytes& b, const experiment::CpgAgent& a);
void get_cpg_agent(Reader& r, experiment::CpgAgent& a);

/// The adaptive agent's own run state (statistics and event counts), not its controller.
void put_adaptive_run_state(Bytes& b, const experiment::AdaptiveAgent& a);
void get_adaptive_run_state(Reader& r, experiment::AdaptiveAgent& a);

void put_agreement(Bytes& b, const experiment::ContactAgreementMeter& m);
void get_agreement(Reader& r, experiment::ContactAgreementMeter& m);

/// Self-contained streams (header + object) for the pickle of neurohex.Reservoir and
/// neurohex.Controller.
std::string esn_to_bytes(const reservoir::Esn& esn);
reservoir::Esn esn_from_bytes(const std::string& bytes);
std::string controller_to_bytes(const control::Controller& c);
control::Controller controller_from_bytes(const std::string& bytes);

}  // namespace neurohex::python
