// SPDX-License-Identifier: MIT
// The command-line pieces every program shares (CLI11 is linked by programs only): the one
// catch block of every main(), and the --region and --memory-limit options.
#pragma once
#include <CLI/CLI.hpp>
#include <exception>
#include <functional>
#include <iostream>
#include <optional>
#include <vector>

#include "ocast/error.hpp"
#include "ocast/memory.hpp"
#include "ocast/region.hpp"
#include "ocast/version.hpp"

namespace ocast {

// Parses argv with app, then calls work. Usage errors exit 2; ocast::Error exits with its
// code; anything else exits 1. Errors go to stderr as one line "PROGRAM: error: MESSAGE".
// --version prints "PROGRAM VERSION". Shared by the preprocessing tools and the renderer's programs.
inline int cli_main(CLI::App& app, int argc, char** argv, const std::function<void()>& work) {
  app.set_version_flag("--version", std::string(app.get_name()) + " " + version());
  try {
    app.parse(argc, argv);
    work();
    return 0;
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << app.get_name() << ": error: " << e.what() << " (see --help)\n";
    return static_cast<int>(Exit::usage);
  } catch (const Error& e) {
    std::cerr << app.get_name() << ": error: " << e.what() << "\n";
    return static_cast<int>(e.code());
  } catch (const std::exception& e) {
    std::cerr << app.get_name() << ": internal error: " << e.what() << "\n";
    return static_cast<int>(Exit::internal);
  }
}

// Adds the --region option with its parser.
inline CLI::Option* add_region(CLI::App& app, std::optional<Region>& region, const std::string& help) {
  return app
      .add_option_function<std::string>(
          "--region", [&region](const std::string& s) { region = Region::parse(s); }, help)
      ->type_name("W,S,E,N");
}

// Curvilinear (ROMS) grids: the regular grid's spacing and depth levels (ocast/native_grid.hpp).
inline CLI::Option* add_grid_resolution(CLI::App& app, std::optional<double>& deg) {
  return app.add_option("--resolution", deg, "Curvilinear (ROMS) grids: regular grid spacing in degrees (default: the median native spacing)")
      ->check(CLI::PositiveNumber);
}
inline CLI::Option* add_levels(CLI::App& app, std::vector<double>& levels) {
  return app.add_option("--levels", levels, "Curvilinear (ROMS) grids: depth levels in metres, increasing (default: the s-levels' depths in the deepest column)")
      ->delimiter(',')
      ->type_name("Z1,Z2,...");
}

inline CLI::Option* add_memory_limit(CLI::App& app, std::size_t& limit) {
  return app
      .add_option_function<std::string>(
          "--memory-limit", [&limit](const std::string& s) { limit = parse_bytes(s); },
          "Refuse requests needing more memory than this (default: half of physical memory)")
      ->type_name("SIZE");
}

}  // namespace ocast
