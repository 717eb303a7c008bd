/// MuJoCo's fatal errors and warnings go through the project's handlers: a fatal error is an
/// exception (never stdout, MUJOCO_LOG.TXT, a prompt for Enter or exit), a warning is kept for
/// World to report.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "neurohex/core/error.hpp"
#include "neurohex/sim/model_loader.hpp"

namespace neurohex::sim {
namespace {

namespace fs = std::filesystem;

TEST(MujocoHandlers, FatalErrorThrowsAndWritesNoLog) {
  const auto dir = fs::temp_directory_path() / "neurohex_mujoco_handlers";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto cwd = fs::current_path();
  fs::current_path(dir);  // MuJoCo's default handler appends to ./MUJOCO_LOG.TXT
  install_mujoco_handlers();
  try {
    mju_error("Could not allocate memory");
    ADD_FAILURE() << "mju_error returned";
  } catch (const NumericalError& e) {
    EXPECT_STREQ(e.what(), "MuJoCo: Could not allocate memory");
  }
  EXPECT_THROW(mju_error_i("stack overflow by %d bytes", 7), NumericalError);
  fs::current_path(cwd);
  EXPECT_FALSE(fs::exists(dir / "MUJOCO_LOG.TXT"));
}

TEST(MujocoHandlers, WarningIsKeptNotPrinted) {
  install_mujoco_handlers();
  take_last_warning();
  mju_warning("Nan, Inf or huge value in QACC at DOF 0");
  EXPECT_EQ(take_last_warning(), "Nan, Inf or huge value in QACC at DOF 0");
  EXPECT_EQ(take_last_warning(), "");
}

}  // namespace
}  // namespace neurohex::sim
