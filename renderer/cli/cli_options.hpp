// SPDX-License-Identifier: MIT
// Command-line options shared by ocast-render and ocast-reference (camera, variable, colour
// range and mapping, transfer function, exaggeration, figure layout, saved views) and the
// ray-casting method options. Their main()s go through ocast::cli_main.
#pragma once
#include <CLI/CLI.hpp>

#include <string>

#include "ocast/cli.hpp"
#include "options.hpp"

namespace ocast::render {

// Options parsed as text; empty means "not given" (the view file's value, else the default).
struct CliText {
  std::string camera, nonlinear, opacity, correction, range, range_from, view, legend;
  std::string sampling, proxy, interp, refine, terrain, globe, preintegrate, layer_step;
};

// Adds --width --height --camera --var --colormap --range --range-from --nonlinear --opacity
// --tf --exaggeration --opacity-correction --legend --no-legend --title --scale-note --view
// --stats-json.
void add_view_options(CLI::App& app, RenderOptions& o, CliText& text);
// Adds --interp, and with all = true also --sampling --sf --step-m --proxy --refine --layer-step
// --tf-refine --preintegrate --terrain --globe.
void add_method_options(CLI::App& app, RenderOptions& o, CliText& text, bool all);
// Turns the parsed strings into values, over the view file's values (--view) where an option
// was not given; Error(usage) naming the option, Error(descriptor) naming a bad file.
void finish_view_options(const CLI::App& app, RenderOptions& o, const CliText& text);

}  // namespace ocast::render
