#include "command_gen/station_keeping.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "astro/core/errors.hpp"
#include "command_gen/coupled_reachability.hpp"

namespace dragfleet::command_gen {

void validate(const StationKeepingOptions& o) {
  if (!std::isfinite(o.box_half_width_rad) || o.box_half_width_rad <= 0.0) {
    throw InvalidArgument("station_keeping.box_half_width_rad = " + std::to_string(o.box_half_width_rad) +
                          " must be finite and > 0");
  }
  if (!std::isfinite(o.box_rate_rad_s) || o.box_rate_rad_s <= 0.0) {
    throw InvalidArgument("station_keeping.box_rate_rad_s = " + std::to_string(o.box_rate_rad_s) +
                          " must be finite and > 0");
  }
  if (!(o.duty_cycle > 0.0 && o.duty_cycle <= 1.0)) {
    throw InvalidArgument("station_keeping.duty_cycle = " + std::to_string(o.duty_cycle) + " must be in (0, 1]");
  }
  if (o.segment_steps == 0) {
    throw InvalidArgument("station_keeping.segment_steps = 0 must be >= 1");
  }
  if (!(o.aim_fraction > 0.0 && o.aim_fraction <= 1.0)) {
    throw InvalidArgument("station_keeping.aim_fraction = " + std::to_string(o.aim_fraction) + " must be in (0, 1]");
  }
}

StationKeepingResult station_keeping_commands(const CoupledDynamics& dyn, std::size_t from_step,
                                              const std::vector<PairState>& states,
                                              const std::vector<double>& targets,
                                              const StationKeepingOptions& o, std::mt19937_64& rng) {
  validate(o);
  const std::size_t n = dyn.satellite_count();
  if (states.size() != n || targets.size() != n) {
    throw InvalidArgument("station keeping: " + std::to_string(states.size()) + " states and " +
                          std::to_string(targets.size()) + " targets for " + std::to_string(n) + " pairs");
  }
  const std::size_t horizon = dyn.steps();
  StationKeepingResult out;
  const std::size_t len = horizon > from_step ? horizon - from_step : 0;
  out.reference.assign(len, 0.0);
  out.satellites.assign(n, std::vector<double>(len, 0.0));
  out.final_states = states;
  const double d = o.duty_cycle;
  const double tol_theta = o.aim_fraction * o.box_half_width_rad;
  const double tol_rate = o.aim_fraction * o.box_rate_rad_s;
  for (std::size_t start = from_step; start < horizon && n > 0; start += o.segment_steps) {
    const std::size_t seg = std::min(o.segment_steps, horizon - start);
    // The segment's dynamics in the partial mode: authorities scaled by the duty.
    std::vector<std::vector<double>> sat(n, std::vector<double>(seg));
    std::vector<double> ref(seg);
    for (std::size_t k = 0; k < seg; ++k) {
      ref[k] = d * dyn.reference_authority(start + k);
      for (std::size_t i = 0; i < n; ++i) {
        sat[i][k] = d * dyn.satellite_authority(i, start + k);
      }
    }
    // The drift is not a command: it is not scaled by the duty.
    const CoupledDynamics partial(dyn.step_s(), seg, sat, ref, dyn.discretisation(), dyn.drift_window(start, seg));
    CommandSchedule duty{std::vector<double>(seg), std::vector<std::vector<double>>(n, std::vector<double>(seg))};
    if (o.fractional_duty) {
      const auto u = coupled_duty_schedule(partial, seg, out.final_states, targets, tol_theta, tol_rate, 0.0);
      duty.reference = u[0];
      for (std::size_t i = 0; i < n; ++i) duty.satellites[i] = u[1 + i];
    } else {
      CommandAnnealer sa(partial, seg, out.final_states, targets, tol_theta, tol_rate, o.annealing);
      sa.load(coupled_window_schedule(partial, seg, out.final_states, targets, tol_theta, tol_rate, 0.0));
      sa.run(rng);
      const auto& u = sa.commands();
      for (std::size_t k = 0; k < seg; ++k) {
        duty.reference[k] = u[0][k];
        for (std::size_t i = 0; i < n; ++i) duty.satellites[i][k] = u[1 + i][k];
      }
    }
    for (std::size_t k = 0; k < seg; ++k) {
      out.reference[start - from_step + k] = d * duty.reference[k];
      for (std::size_t i = 0; i < n; ++i) out.satellites[i][start - from_step + k] = d * duty.satellites[i][k];
    }
    const FleetTrajectory traj = partial.propagate(out.final_states, duty);
    bool on_target = true;
    for (std::size_t i = 0; i < n; ++i) {
      out.final_states[i] = traj.pairs[i][seg];
      on_target = on_target && std::abs(out.final_states[i].theta_rad - targets[i]) <= tol_theta * (1.0 + 1e-9) &&
                  std::abs(out.final_states[i].theta_dot_rad_s) <= tol_rate * (1.0 + 1e-9);
    }
    ++out.segments;
    out.segments_on_target += on_target ? 1 : 0;
  }
  return out;
}

}  // namespace dragfleet::command_gen
