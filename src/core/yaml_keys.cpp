/// Duplicate mapping keys in YAML text. yaml-cpp keeps both entries of `a: 1⏎a: 2` and
/// `node["a"]` then returns the first, so a repeated key (or a whole repeated section) would be
/// dropped silently. The check walks yaml-cpp's parse events (aliases stay single events, so
/// an alias bomb costs nothing) and refuses the second occurrence with its line.
#include <fmt/format.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "neurohex/core/yaml_keys.hpp"

#include "neurohex/core/error.hpp"

namespace neurohex {

namespace {

class UniqueKeys : public YAML::EventHandler {
 public:
  explicit UniqueKeys(std::string_view source) : source_(source) {}

  void OnDocumentStart(const YAML::Mark&) override { stack_.clear(); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { node_done(mark, nullptr); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { node_done(mark, nullptr); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string& value) override {
    node_done(mark, &value);
  }
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    stack_.push_back(Frame{false, true, {}});
  }
  void OnSequenceEnd() override { collection_done(); }
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    stack_.push_back(Frame{true, true, {}});
  }
  void OnMapEnd() override { collection_done(); }

 private:
  struct Frame {
    bool is_map;
    bool expect_key;                  // in a map: the next node is a key
    std::map<std::string, int> keys;  // key text → its line (1-based)
  };

  void collection_done() {
    stack_.pop_back();
    node_done(YAML::Mark(), nullptr);
  }

  /// A complete node; in a map it is alternately a key and a value.
  void node_done(const YAML::Mark& mark, const std::string* scalar) {
    if (stack_.empty() || !stack_.back().is_map) return;
    Frame& map = stack_.back();
    if (map.expect_key && scalar != nullptr) {
      const auto [it, fresh] = map.keys.emplace(*scalar, mark.line + 1);
      if (!fresh) {
        throw InputError(
            fmt::format("{}:{}:{}: duplicate key '{}' (first at line {}); each key may appear once",
                        source_, mark.line + 1, mark.column + 1, printable(*scalar), it->second));
      }
    }
    map.expect_key = !map.expect_key;
  }

  std::string source_;
  std::vector<Frame> stack_;
};

}  // namespace

void require_unique_keys(std::string_view text, std::string_view source) {
  std::istringstream in{std::string(text)};
  YAML::Parser parser(in);
  UniqueKeys handler(source);
  parser.HandleNextDocument(handler);
}

}  // namespace neurohex
