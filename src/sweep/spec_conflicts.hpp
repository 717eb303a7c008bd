#pragma once
/// Checks of a parsed sweep spec for points that would not be what results.csv says they are.
#include <string>

#include "neurohex/sweep/spec.hpp"

namespace neurohex::sweep {

/// Throws InputError naming the file and key when
///  - a parameter sets a config key that every run also gets on its command line (the command
///    line wins, so the rows would be labelled with values never used): `scenario`, `seed`,
///    `steps` and `gait` when the spec sets them, and every key an option in `args` sets;
///  - `args` holds an option the sweep itself passes (--scenario, --gait, --steps, --seed,
///    --config, --out);
///  - a seed or a parameter value appears twice (two points would be one run).
void check_conflicts(const SweepSpec& spec, const std::string& source);

}  // namespace neurohex::sweep
