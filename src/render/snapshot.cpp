#include "neurohex/render/snapshot.hpp"

#include <fmt/format.h>

#include <charconv>

#include "neurohex/core/atomic_file.hpp"
#include "neurohex/core/error.hpp"

namespace neurohex::render {

SnapshotRequest parse_snapshot_request(std::string_view text, std::string_view option) {
  const auto bad = [&](std::string_view why) {
    return InputError(fmt::format("{} {}: {}; expected STEP:FILE.png with STEP ≥ 0, e.g. 120:a.png",
                                  option, text, why));
  };
  const auto colon = text.find(':');
  if (colon == std::string_view::npos) throw bad("no ':'");
  const std::string_view step_text = text.substr(0, colon);
  const std::string_view file_text = text.substr(colon + 1);
  SnapshotRequest request;
  const auto [end, err] =
      std::from_chars(step_text.data(), step_text.data() + step_text.size(), request.step);
  if (step_text.empty() || err != std::errc() || end != step_text.data() + step_text.size() ||
      request.step < 0) {
    throw bad("STEP must be a non-negative integer");
  }
  request.file = std::filesystem::path(file_text);
  if (file_text.empty() || request.file.extension() != ".png") {
    throw bad("FILE must end in .png");
  }
  require_writable(request.file);
  return request;
}

}  // namespace neurohex::render
