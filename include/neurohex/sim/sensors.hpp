#pragma once
/// @file sensors.hpp
/// The sensor model (model.md §1, §6): what MuJoCo measures and how it becomes a SensorFrame.
///
/// - Foot contact: a `touch` sensor on a site around each foot sums the normal contact force F;
///   the signal is f = min(1, F / F_ref) with F_ref = m·g/6 (model.md §1 [fix]).
/// - Range: two `rangefinder` sensors on the front face of the front segment, pointing forward
///   `range_yaw_deg` outward and `range_pitch_deg` down. MuJoCo returns the distance d along
///   the ray, or −1 when nothing is hit; the signal is max(0, (range − d)/range), 0 when nothing
///   is seen within `range_m`.
/// - Noise (model.md §6): Gaussian σ = `noise_sigma` added to every foot and range signal, from
///   the world's own seeded generator (MuJoCo's built-in noise is not seeded), then clipped to
///   [0, 1] so the signals keep their documented range.
/// - Pitch choice [choose]: with the sensors at the trunk's centre height h ≈ 0.07 m, flat ground
///   is hit at the slant distance h / sin(pitch) = 0.67 m for 6°, beyond the 0.40 m range, while a
///   0.06 m riser is hit from about 0.39 m down to 0.10 m ahead (0.15 m obstacle: 0.39 m to 0).
#include <string_view>

#include "neurohex/core/fields.hpp"

namespace neurohex::sim {

/// Sensor model parameters.
struct SensorParams {
  double noise_sigma = 0.02;      ///< model.md §6: 2 % Gaussian noise on foot and range signals
  double range_m = 0.40;          ///< model.md §1: rangefinder range
  double range_yaw_deg = 14.0;    ///< model.md §1: ~14° outward
  double range_pitch_deg = 6.0;   ///< [choose] downward pitch, see the file comment
  double range_y_m = 0.025;       ///< lateral offset of each sensor on the front face
  double touch_site_scale = 1.5;  ///< touch site radius / foot radius (contains the contact point)
  /// true (default): the foot force is the mean over the control period's physics substeps
  /// (the anti-aliasing a sampled force sensor has); false: the last substep's instantaneous
  /// value, which also catches millisecond contact bounces. [choose] The mean lowers the
  /// forward models' flat-ground NRMSE, caterpillar's worst leg 0.27 → 0.23 (seed 1, training
  /// from rest; docs/results.md "Forward models").
  bool foot_force_mean = true;

  /// Throws InputError naming the key and range.
  void validate(std::string_view where) const;

  NEUROHEX_FIELDS(noise_sigma, range_m, range_yaw_deg, range_pitch_deg, range_y_m, touch_site_scale,
                  foot_force_mean)
};

/// f = min(1, F / F_ref) for a normal force F ≥ 0 (N) and F_ref > 0.
double foot_contact_signal(double force_n, double reference_force_n);

/// max(0, (range − d)/range); a negative d (MuJoCo: nothing hit) or d ≥ range gives 0.
double range_signal(double distance_m, double range_m);

}  // namespace neurohex::sim
