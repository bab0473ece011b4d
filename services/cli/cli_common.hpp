#pragma once
// Shared pieces of the dragfleet command-line tool: option parsing helpers that turn malformed input into a
// UsageError naming the option (exit code 2), and JSON output.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <string_view>

#include "astro/core/vector_types.hpp"
#include "astro/time/epoch.hpp"

namespace dragfleet::cli {

/// A user's mistake on the command line or in an input file: printed as one line, exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// "x,y,z" -> Vec3; every component must be a finite number.
astro::Vec3 parse_vec3(std::string_view option, std::string_view text);
/// A finite number.
double parse_finite(std::string_view option, std::string_view text);
/// ISO-8601 UTC epoch.
astro::Epoch parse_epoch(std::string_view option, std::string_view text);

/// Writes the document to stdout (pretty), refusing any non-finite number inside it.
void print_json(const nlohmann::json& doc);
/// Throws if any number in the document is NaN or infinite (nlohmann would print them as null).
void require_finite(const nlohmann::json& doc, const std::string& path = "");

nlohmann::json to_json(const astro::Vec3& v);

/// Reads a whole text file; UsageError naming the option and path if it cannot be read.
std::string read_file(std::string_view option, const std::string& path);

/// Each subcommand registers itself on the app; the callback runs when the subcommand is selected.
void register_elements(CLI::App& app);
void register_propagate(CLI::App& app);
void register_simulate(CLI::App& app);
void register_atmosphere(CLI::App& app);
void register_aero(CLI::App& app);
void register_allocate(CLI::App& app);
void register_plan(CLI::App& app);
void register_plan3d(CLI::App& app);
void register_post_oem(CLI::App& app);
void register_fleet(CLI::App& app);
void register_commands(CLI::App& app);
void register_ack(CLI::App& app);
void register_maneuver(CLI::App& app);
void register_upload(CLI::App& app);
void register_frames(CLI::App& app);

}  // namespace dragfleet::cli
