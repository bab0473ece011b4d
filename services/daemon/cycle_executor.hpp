#pragma once
// The daily cycle as a job: gathers the inputs from the database (fleet, enabled satellites, latest accepted OD at
// or before the cycle epoch, slot plan, plan in force), applies the safety rules, runs the fleet method's
// CycleRunner on the worker thread, validates what it returned, and stores a new plan version with everything it
// was computed from — or, if the cycle failed or was refused, a cycle-run record saying why while the previous plan
// stays in force.
//
// Safety rules (issue 8): a satellite without OD is left out (no commands: it stays in its safe low-drag mode)
// and flagged; OD older than the fleet's od_max_age_s at the cycle epoch refuses the cycle ("no new commands from
// stale OD"); no runner wired for the method refuses it too.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "services/daemon/cycle_runner.hpp"
#include "services/daemon/job_queue.hpp"
#include "services/daemon/service_context.hpp"
#include "storage/fleet_repository.hpp"
#include "storage/plan_repository.hpp"

namespace dragfleet::service {

struct CycleInputs {
  storage::FleetRecord fleet;
  FleetCycleRequest request;
  std::vector<std::int64_t> od_vector_ids;   //!< state_vectors.id of request.od, same order
  std::map<std::string, std::int64_t> satellite_ids;
  nlohmann::json flags = nlohmann::json::array();  //!< satellites left out, and why
  std::vector<std::string> stale;                   //!< why the OD of a satellite is stale
  std::optional<storage::PlanRecord> previous;
  std::optional<storage::SlotPlanRecord> slot_plan;
};

/// Reads everything a cycle of `fleet` at `cycle_epoch` needs (one read snapshot).
CycleInputs gather_cycle_inputs(storage::Database& db, const storage::FleetRecord& fleet,
                                const astro::Epoch& cycle_epoch);

/// A satellite's configuration as runners receive it (cycles and maneuvers), from its stored record.
SatelliteConfig satellite_config(const storage::SatelliteRecord& satellite);

/// Parses a slot plan document ({"kind": ..., "spacing_deg": ..., "angles_deg": [...]}).
SlotPlanConfig slot_plan_config(const std::string& kind, std::optional<double> spacing_deg,
                                const nlohmann::json& angles_deg);

/// Throws std::runtime_error describing the first thing wrong with a runner's outcome (unknown satellite,
/// window with end <= start, non-finite numbers, a command kind the method does not produce).
void validate_outcome(const CycleOutcome& outcome, const FleetCycleRequest& request);

class CycleExecutor {
 public:
  explicit CycleExecutor(ServiceContext& ctx) : ctx_(ctx) {}

  /// Inserts a cycle job for the fleet in the caller's transaction; the caller commits, then enqueues it.
  /// Throws ApiError 501 if the method has no runner, 409 if a cycle of the fleet is already queued or running.
  std::int64_t submit(storage::Database& db, const storage::FleetRecord& fleet, const astro::Epoch& cycle_epoch,
                      const std::string& trigger);
  /// A what-if run with a proposed slot plan: a job whose result is the outcome, no plan is stored.
  std::int64_t submit_preview(storage::Database& db, const storage::FleetRecord& fleet,
                              const astro::Epoch& cycle_epoch, const nlohmann::json& slots);

  /// Job work of kinds "cycle" and "phasing_preview".
  JobOutcome run(const storage::JobRecord& job, JobControl& control);

 private:
  ServiceContext& ctx_;
};

}  // namespace dragfleet::service
