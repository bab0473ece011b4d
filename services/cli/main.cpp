// dragfleet: the command-line tool. Each subcommand lives in its own cmd_<name>.cpp and registers itself here.
// Exit codes: 0 success, 2 a user's mistake (bad option, malformed number, unknown model), 1 anything else.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "astro/core/errors.hpp"
#include "services/cli/cli_common.hpp"
#include "services/cli/cmd_montecarlo.hpp"
#include "services/cli/cmd_tle.hpp"
#include "services/cli/earth_orientation_option.hpp"

int main(int argc, char** argv) {
  CLI::App app{"dragfleet: drag-only fleet control, flight-dynamics tools"};
  app.require_subcommand(1);
  dragfleet::cli::register_elements(app);
  dragfleet::cli::register_propagate(app);
  dragfleet::cli::register_simulate(app);
  dragfleet::cli::register_montecarlo(app);
  dragfleet::cli::register_atmosphere(app);
  dragfleet::cli::register_aero(app);
  dragfleet::cli::register_allocate(app);
  dragfleet::cli::register_plan(app);
  dragfleet::cli::register_plan3d(app);
  dragfleet::cli::register_post_oem(app);
  dragfleet::cli::register_fleet(app);
  dragfleet::cli::register_commands(app);
  dragfleet::cli::register_ack(app);
  dragfleet::cli::register_maneuver(app);
  dragfleet::cli::register_upload(app);
  dragfleet::cli::register_tle(app);
  dragfleet::cli::register_frames(app);
  try {
    // Before any command builds a model: every gravity field and atmosphere takes this Earth orientation.
    dragfleet::cli::install_standard_earth_orientation();
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "dragfleet: " << e.what() << '\n';
    return 2;
  } catch (const dragfleet::cli::UsageError& e) {
    std::cerr << "dragfleet: " << e.what() << '\n';
    return 2;
  } catch (const dragfleet::InvalidArgument& e) {
    std::cerr << "dragfleet: " << e.what() << '\n';
    return 2;
  } catch (const dragfleet::ParseError& e) {
    std::cerr << "dragfleet: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "dragfleet: error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
