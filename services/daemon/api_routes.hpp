#pragma once
// The API's routes, registered by area (one file each). The routes and their bodies are documented in
// docs/openapi.json, served at /api/v1/openapi.json.
#include "services/daemon/router.hpp"
#include "services/daemon/service_context.hpp"
#include "storage/fleet_repository.hpp"

namespace dragfleet::service {

void register_system_routes(Router& router, ServiceContext& ctx);     // healthz, metrics, openapi
void register_fleet_routes(Router& router, ServiceContext& ctx);      // fleets, satellites, slot plans
void register_ephemeris_routes(Router& router, ServiceContext& ctx);  // OD ingest, stored states
void register_element_set_routes(Router& router, ServiceContext& ctx);  // TLE / OMM ingest (SGP4 states)
void register_plan_routes(Router& router, ServiceContext& ctx);       // cycles, plans, commands, acks, predictions
void register_maneuver_routes(Router& router, ServiceContext& ctx);   // 3D maneuvers
void register_job_routes(Router& router, ServiceContext& ctx);        // job status, cancel
void register_dashboard_routes(Router& router, ServiceContext& ctx);  // the web dashboard and its read-only views
void register_close_approach_routes(Router& router, ServiceContext& ctx);  // plans' close-approach screening
void register_contact_routes(Router& router, ServiceContext& ctx);  // ground-station contacts

/// An integer query parameter in [1, max] (`fallback` when absent); 422 naming the parameter otherwise.
std::int64_t integer_query(const RequestContext& rc, const char* name, std::int64_t fallback, std::int64_t max);
/// Fleet by name or 404.
storage::FleetRecord fleet_or_404(storage::Database& db, const std::string& name);
/// Satellite of the fleet by name or 404.
storage::SatelliteRecord satellite_or_404(storage::Database& db, const storage::FleetRecord& fleet,
                                          const std::string& name);

}  // namespace dragfleet::service
