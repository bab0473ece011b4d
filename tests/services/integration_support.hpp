#pragma once
// Helpers of the integration tests: JSON requests through the real HTTP client, job polling, a checksum of the
// whole database (every row of every table), and OEM texts of LEO satellites around "now".
#include <sqlite3.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>

#include <fstream>
#include <memory>

#include "astro/frames/frames.hpp"
#include "astro/time/epoch.hpp"
#include "services/client/http_client.hpp"

namespace dragfleet::testing {

using nlohmann::json;

inline json body_json(const client::HttpResult& r) {
  try {
    return json::parse(r.body);
  } catch (const std::exception&) {
    return json{{"unparsed", r.body}};
  }
}

/// The Earth orientation dragfleetd runs with by default (the bundled IERS finals file), for generating states in
/// Earth-fixed frames the way an operator's ground system would.
inline const astro::EarthOrientation& daemon_earth_orientation() {
  static const std::shared_ptr<const astro::EarthOrientation> model = [] {
    std::ifstream in(std::string(DRAGFLEET_DATA_DIR) + "/iers/finals.all.iau2000.txt", std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return std::make_shared<const astro::EarthOrientation>(std::make_shared<const astro::EopTable>(
        astro::EopTable::parse_iers_finals(ss.str(), "finals.all.iau2000.txt")));
  }();
  return *model;
}

/// Polls GET /api/v1/jobs/{id} until the job has finished (or `timeout_s` passed).
inline json wait_for_job(client::HttpClient& c, std::int64_t id, int timeout_s = 60) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(timeout_s);
  json job;
  while (std::chrono::steady_clock::now() < deadline) {
    job = body_json(c.get("/api/v1/jobs/" + std::to_string(id)));
    const std::string status = job.value("status", "");
    if (status == "succeeded" || status == "failed" || status == "cancelled") return job;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return job;
}

/// FNV-1a over every row of every table (in rowid order) plus the row counts: equal checksums before and after a
/// refused request mean it changed nothing.
inline std::string database_checksum(const std::string& path) {
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    sqlite3_close(db);
    return "cannot open";
  }
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < n; ++k) {
      h ^= p[k];
      h *= 1099511628211ull;
    }
  };
  std::ostringstream counts;
  sqlite3_stmt* tables = nullptr;
  sqlite3_prepare_v2(db, "SELECT name FROM sqlite_master WHERE type='table' AND name NOT LIKE 'sqlite_%' ORDER BY name",
                     -1, &tables, nullptr);
  while (sqlite3_step(tables) == SQLITE_ROW) {
    const std::string table = reinterpret_cast<const char*>(sqlite3_column_text(tables, 0));
    sqlite3_stmt* rows = nullptr;
    sqlite3_prepare_v2(db, ("SELECT * FROM " + table + " ORDER BY rowid").c_str(), -1, &rows, nullptr);
    std::size_t n = 0;
    while (sqlite3_step(rows) == SQLITE_ROW) {
      ++n;
      for (int c = 0; c < sqlite3_column_count(rows); ++c) {
        const unsigned char* text = sqlite3_column_text(rows, c);
        const int bytes = sqlite3_column_bytes(rows, c);
        if (text != nullptr) mix(text, static_cast<std::size_t>(bytes));
        mix("|", 1);
      }
    }
    sqlite3_finalize(rows);
    counts << table << '=' << n << ' ';
  }
  sqlite3_finalize(tables);
  sqlite3_close(db);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return counts.str() + buf;
}

/// Circular orbit of radius 6878.137 km, inclination 97.4 deg, phase u0 at epoch t0 (ECI, km and km/s).
struct CircularOrbit {
  double u0_rad = 0.0;
  astro::Epoch t0;
  static constexpr double kRadiusKm = 6878.137;
  static constexpr double kMuKm3S2 = 398600.4415;
  void state_at(const astro::Epoch& t, astro::Vec3& r_km, astro::Vec3& v_km_s) const {
    const double n = std::sqrt(kMuKm3S2 / (kRadiusKm * kRadiusKm * kRadiusKm));
    const double u = u0_rad + n * (t - t0);
    const double inc = 97.4 * 3.14159265358979323846 / 180.0;
    const double v = std::sqrt(kMuKm3S2 / kRadiusKm);
    r_km = kRadiusKm * astro::Vec3(std::cos(u), std::sin(u) * std::cos(inc), std::sin(u) * std::sin(inc));
    v_km_s = v * astro::Vec3(-std::sin(u), std::cos(u) * std::cos(inc), std::cos(u) * std::sin(inc));
  }
};

inline std::string fmt(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9f", x);
  return buf;
}

/// An OEM 2.0 message with comments everywhere, two segments (SAT-A in EME2000 with a covariance block, SAT-B in
/// ITRF), `n` states each every 10 minutes from t0.
inline std::string leo_oem(const astro::Epoch& t0, int n) {
  std::ostringstream o;
  const astro::Epoch t_end = t0 + (n - 1) * 600.0;
  o << "CCSDS_OEM_VERS = 2.0\nCOMMENT dragfleet integration test ephemeris\nCREATION_DATE = "
    << t0.to_iso8601_utc(3).substr(0, 23) << "\nORIGINATOR = DRAGFLEET-TEST\n\n";
  const struct {
    const char* name;
    const char* id;
    const char* frame;
    double u0;
  } objects[] = {{"SAT-A", "2024-001A", "EME2000", 0.0}, {"SAT-B", "2024-001B", "ITRF", 0.01}};
  for (const auto& obj : objects) {
    o << "META_START\nCOMMENT segment of " << obj.name << "\nOBJECT_NAME = " << obj.name << "\nOBJECT_ID = " << obj.id
      << "\nCENTER_NAME = EARTH\nREF_FRAME = " << obj.frame << "\nTIME_SYSTEM = UTC\nSTART_TIME = "
      << t0.to_iso8601_utc(3).substr(0, 23) << "\nSTOP_TIME = " << t_end.to_iso8601_utc(3).substr(0, 23)
      << "\nMETA_STOP\n\nCOMMENT data follow\n";
    const CircularOrbit orbit{obj.u0, t0};
    for (int k = 0; k < n; ++k) {
      const astro::Epoch t = t0 + k * 600.0;
      astro::Vec3 r, v;
      orbit.state_at(t, r, v);
      if (std::string(obj.frame) == "ITRF") {
        const astro::Vec3 r_m = r * 1000.0;
        const astro::Vec3 v_m = v * 1000.0;
        r = astro::eci_to_ecef_position(r_m, t, daemon_earth_orientation()) / 1000.0;
        v = astro::eci_to_ecef_velocity(r_m, v_m, t, daemon_earth_orientation()) / 1000.0;
      }
      o << t.to_iso8601_utc(3).substr(0, 23) << ' ' << fmt(r.x()) << ' ' << fmt(r.y()) << ' ' << fmt(r.z()) << ' '
        << fmt(v.x()) << ' ' << fmt(v.y()) << ' ' << fmt(v.z()) << '\n';
    }
    if (std::string(obj.frame) == "EME2000") {
      o << "\nCOVARIANCE_START\nEPOCH = " << t0.to_iso8601_utc(3).substr(0, 23) << "\nCOV_REF_FRAME = EME2000\n"
        << "1.0e-4\n1.0e-6 1.0e-4\n1.0e-6 1.0e-6 1.0e-4\n1.0e-8 1.0e-8 1.0e-8 1.0e-8\n"
        << "1.0e-8 1.0e-8 1.0e-8 1.0e-9 1.0e-8\n1.0e-8 1.0e-8 1.0e-8 1.0e-9 1.0e-9 1.0e-8\nCOVARIANCE_STOP\n\n";
    }
  }
  return o.str();
}

}  // namespace dragfleet::testing
