// dragfleetd: the ground-segment service. Runs in the foreground (systemd unit: deploy/dragfleetd.service).
//   dragfleetd [--config FILE] [--db PATH] [--listen HOST:PORT] [--port-file PATH] ...   serve
//   dragfleetd migrate --db PATH                                                        create/upgrade the schema
//   dragfleetd token create --db PATH --role operator|uploader|viewer [--name NAME]     print a new token
//   dragfleetd token list --db PATH | token revoke --db PATH --id N
// Exit codes: 0 success, 2 a mistake in the command line or configuration, 1 anything else.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <malloc.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "services/daemon/auth.hpp"
#include "services/daemon/clock.hpp"
#include "astro/frames/earth_orientation.hpp"
#include "services/daemon/config.hpp"
#include "services/daemon/earth_orientation_file.hpp"
#include "services/daemon/http_server.hpp"
#include "services/daemon/logging.hpp"
#include "services/daemon/runner_wiring.hpp"
#include "services/daemon/service.hpp"
#include "storage/connection_pool.hpp"
#include "storage/migrations.hpp"
#include "storage/token_repository.hpp"
#include "storage/transaction.hpp"

namespace fs = std::filesystem;
using namespace dragfleet;
using namespace dragfleet::service;

namespace {

struct RunArgs {
  std::string config_file, db, listen, port_file, log_level, log_format;
  bool test_doubles = false;
};

void ensure_parent_directory(const std::string& db_path) {
  if (db_path == ":memory:") return;
  const fs::path parent = fs::path(db_path).parent_path();
  if (!parent.empty()) fs::create_directories(parent);
}

int migrate_database(const std::string& path) {
  ensure_parent_directory(path);
  storage::Database db(path);
  const int before = storage::current_schema_version(db);
  const int after = storage::migrate(db, SystemClock().now_iso());
  spdlog::info("database {}: schema version {} -> {}", path, before, after);
  return after;
}

void write_port_file(const std::string& path, unsigned short port) {
  // Written whole then renamed, so that a reader never sees a half-written number.
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << port << '\n';
    if (!out) throw std::runtime_error("cannot write port file '" + tmp + "'");
  }
  fs::rename(tmp, path);
}

int serve(const RunArgs& args) {
  DaemonConfig config = args.config_file.empty() ? DaemonConfig{} : load_config_file(args.config_file);
  if (!args.db.empty()) config.db_path = args.db;
  if (!args.listen.empty()) apply_listen(config, args.listen);
  if (!args.log_level.empty()) config.log_level = args.log_level;
  if (!args.log_format.empty()) config.log_format = args.log_format;
  if (args.test_doubles) config.test_double_runners = true;
  if (!args.port_file.empty()) config.port_file = args.port_file;
  validate(config);
  configure_logging(config.log_level, config.log_format);
  install_earth_orientation(config.eop_file);  // before any model is built (runners, ingest)
  // Request bodies of megabytes are parsed into DOMs and freed at every ingest request: keep glibc from handing
  // that memory back to the kernel (and faulting it in again) each time.
  mallopt(M_MMAP_THRESHOLD, 64 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 256 * 1024 * 1024);
  spdlog::info("dragfleetd starting: database {}, Earth orientation {}", config.db_path,
               astro::EarthOrientation::standard()->description());
  migrate_database(config.db_path);
  auto pool = std::make_shared<storage::ConnectionPool>(config.db_path,
                                                        config.io_threads + config.read_workers + config.workers + 3);
  auto clock = std::make_shared<SystemClock>();
  Service service(config, pool, clock, wire_runners(config));
  ServerOptions options;
  options.host = config.listen_host;
  options.port = config.listen_port;
  options.io_threads = config.io_threads;
  options.body_limit_bytes = config.body_limit_bytes;
  options.request_timeout_s = config.request_timeout_s;
  options.idle_timeout_s = config.idle_timeout_s;
  HttpServer server(options, [&service](HttpRequest request, std::function<void(HttpResponse)> done) {
    service.handle_async(std::move(request), std::move(done));
  });
  const unsigned short port = server.listen();
  service.start();
  if (config.port_file) write_port_file(*config.port_file, port);
  spdlog::info("listening on http://{}:{} ({} I/O threads, {} job worker(s), body limit {} B)", config.listen_host,
               port, config.io_threads, config.workers, config.body_limit_bytes);
  server.run();
  spdlog::info("stopping: waiting for running jobs");
  service.stop();
  spdlog::info("stopped");
  return 0;
}

int token_create(const std::string& db_path, const std::string& role, std::string name) {
  if (!parse_role(role)) throw CLI::ValidationError("--role", "must be operator, uploader or viewer");
  migrate_database(db_path);
  storage::Database db(db_path);
  const std::string token = generate_token();
  storage::TokenRecord rec;
  rec.token_sha256 = sha256_hex(token);
  rec.role = role;
  rec.created_at = SystemClock().now_iso();
  rec.name = name.empty() ? role + "-" + rec.created_at : name;
  std::int64_t id = 0;
  {
    storage::Transaction tx(db);
    id = storage::TokenRepository(db).insert(rec);
    tx.commit();
  }
  std::cout << token << std::endl;
  std::cerr << "token " << id << " (" << rec.name << ", role " << role
            << ") created; it is shown only now, the database keeps its SHA-256" << std::endl;
  return 0;
}

int token_list(const std::string& db_path) {
  storage::Database db(db_path, storage::OpenOptions{true, 10000});
  for (const auto& t : storage::TokenRepository(db).list()) {
    std::cout << t.id << '\t' << t.role << '\t' << t.name << '\t' << t.created_at << '\t'
              << (t.revoked_at ? "revoked " + *t.revoked_at : "active") << '\n';
  }
  return 0;
}

int token_revoke(const std::string& db_path, std::int64_t id) {
  storage::Database db(db_path);
  storage::Transaction tx(db);
  const bool ok = storage::TokenRepository(db).revoke(id, SystemClock().now_iso());
  tx.commit();
  if (!ok) {
    std::cerr << "dragfleetd: no active token with id " << id << '\n';
    return 2;
  }
  std::cerr << "token " << id << " revoked\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"dragfleetd: drag-only fleet control service (HTTP JSON API over SQLite)"};
  RunArgs run;
  app.add_option("--config", run.config_file, "TOML configuration file (deploy/dragfleetd.example.toml)")
      ->check(CLI::ExistingFile);
  app.add_option("--db", run.db, "SQLite database file (overrides [database] path)");
  app.add_option("--listen", run.listen, "HOST:PORT to listen on (overrides [server] listen; port 0 = ephemeral)");
  app.add_option("--port-file", run.port_file, "write the bound port to this file once listening");
  app.add_option("--log-level", run.log_level, "trace, debug, info, warn, error");
  app.add_option("--log-format", run.log_format, "text or json");
  app.add_flag("--test-double-runners", run.test_doubles,
               "register the deterministic test doubles of the controllers (tests only, never operations)");

  std::string db_path, role, name;
  std::int64_t id = 0;
  CLI::App* migrate = app.add_subcommand("migrate", "create or upgrade the database schema and exit");
  migrate->add_option("--db", db_path, "SQLite database file")->required();
  CLI::App* token = app.add_subcommand("token", "manage API tokens");
  token->require_subcommand(1);
  CLI::App* create = token->add_subcommand("create", "create a token and print it on stdout");
  create->add_option("--db", db_path, "SQLite database file")->required();
  create->add_option("--role", role, "operator, uploader or viewer")->required();
  create->add_option("--name", name, "who or what uses the token (logged with its requests)");
  CLI::App* list = token->add_subcommand("list", "list tokens (never the tokens themselves)");
  list->add_option("--db", db_path, "SQLite database file")->required();
  CLI::App* revoke = token->add_subcommand("revoke", "revoke a token");
  revoke->add_option("--db", db_path, "SQLite database file")->required();
  revoke->add_option("--id", id, "token id (see token list)")->required();

  try {
    app.parse(argc, argv);
    if (*migrate || *token) configure_logging("info", "text");
    if (*migrate) {
      migrate_database(db_path);
      return 0;
    }
    if (*create) return token_create(db_path, role, name);
    if (*list) return token_list(db_path);
    if (*revoke) return token_revoke(db_path, id);
    return serve(run);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const ConfigError& e) {
    std::cerr << "dragfleetd: configuration: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "dragfleetd: error: " << e.what() << '\n';
    spdlog::error("fatal: {}", e.what());
    return 1;
  }
}
