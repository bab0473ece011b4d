#pragma once
// One in-process dragfleetd service per fuzzing process, as tests/services/in_process_service.hpp builds it (without
// GoogleTest): a migrated SQLite file in a fresh temporary directory (removed at exit), a fixed clock, no runners
// (no job ever runs), the scheduler off, an operator token, and fleet "f" with satellites "a" and "b".
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <random>
#include <string>
#include "astro/time/epoch.hpp"
#include "services/daemon/auth.hpp"
#include "services/daemon/service.hpp"
#include "storage/migrations.hpp"
#include "storage/token_repository.hpp"

namespace dragfleet::fuzz {

class FuzzService {
 public:
  static FuzzService& instance() {
    static FuzzService s;
    return s;
  }
  service::Service& service() { return *service_; }
  const std::string& token() const { return operator_; }

  service::HttpResponse call(const std::string& method, const std::string& target, const std::string& body,
                             const std::string& type = "application/json") {
    service::HttpRequest r;
    r.method = method;
    r.target = target;
    r.body = body;
    if (!body.empty()) r.headers["content-type"] = type;
    r.headers["authorization"] = "Bearer " + operator_;
    return service_->handle(r);
  }

  ~FuzzService() {
    service_.reset();
    pool_.reset();
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }

 private:
  FuzzService() {
    std::random_device rd;
    dir_ = std::filesystem::temp_directory_path() / ("dragfleet_fuzz_" + std::to_string(rd()) + std::to_string(rd()));
    std::filesystem::create_directories(dir_);
    const std::string db_path = (dir_ / "s.db").string();
    {
      storage::Database db(db_path);
      storage::migrate(db, "2024-03-01T00:00:00.000Z");
    }
    pool_ = std::make_shared<storage::ConnectionPool>(db_path, 4);
    auto clock = std::make_shared<service::FixedClock>(astro::Epoch::from_utc(2024, 3, 1, 11, 0, 0.0));
    {
      operator_ = service::generate_token();
      auto lease = pool_->acquire();
      storage::TokenRecord t;
      t.token_sha256 = service::sha256_hex(operator_);
      t.role = "operator";
      t.name = "operator";
      t.created_at = "2024-03-01T00:00:00.000Z";
      storage::TokenRepository(lease.db()).insert(t);
    }
    service::DaemonConfig config;
    config.scheduler_enabled = false;
    config.db_path = db_path;
    service_ = std::make_unique<service::Service>(config, pool_, clock, service::RunnerRegistry{});
    service_->start();
    expect(call("POST", "/api/v1/fleets", R"({"name": "f", "method": "phasing", "cycle_utc": "12:00:00"})"), 201);
    for (const char* s : {"a", "b"}) {
      expect(call("PUT", std::string("/api/v1/fleets/f/satellites/") + s,
                  R"({"mass_kg": 5.0, "bc_low_kg_m2": 50.0, "bc_high_kg_m2": 15.0})"),
             201);
    }
  }
  static void expect(const service::HttpResponse& r, int status) {
    if (r.status != status) {
      std::fprintf(stderr, "fuzz service setup: got %d: %s\n", r.status, r.body.c_str());
      std::abort();
    }
  }

  std::filesystem::path dir_;
  std::shared_ptr<storage::ConnectionPool> pool_;
  std::unique_ptr<service::Service> service_;
  std::string operator_;
};

}  // namespace dragfleet::fuzz
