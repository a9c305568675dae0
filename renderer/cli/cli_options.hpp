// SPDX-License-Identifier: MIT
// Command-line options shared by ocast-render and ocast-reference (camera, variable, colour
// mapping, transfer function, exaggeration). Their main()s go through ocast::cli_main.
#pragma once
#include <CLI/CLI.hpp>

#include <string>

#include "ocast/cli.hpp"
#include "options.hpp"

namespace ocast::render {

struct CliText {
  std::string camera, nonlinear = "auto", opacity, correction = "on";
};

// Adds --width --height --camera --var --colormap --nonlinear --opacity --tf --exaggeration
// --opacity-correction --no-legend --stats-json.
void add_view_options(CLI::App& app, RenderOptions& o, CliText& text);
// Turns the parsed strings into values; Error(usage) naming the option.
void finish_view_options(RenderOptions& o, const CliText& text);

}  // namespace ocast::render
