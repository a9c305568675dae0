// SPDX-License-Identifier: MIT
// Command-line options shared by ocast-render, ocast-reference and ocast-bench (camera,
// variable, colour mapping, transfer function, exaggeration), and the one catch block of
// their main()s.
#pragma once
#include <CLI/CLI.hpp>

#include <functional>
#include <string>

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
// Parses, runs work, and maps exceptions to the documented exit codes with one stderr line.
int cli_main(CLI::App& app, int argc, char** argv, const std::function<void()>& work);

}  // namespace ocast::render
