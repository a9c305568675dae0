// SPDX-License-Identifier: MIT
// Saved views (kind "ocast-view", schemas/view.schema.json): the camera, variable, colour range,
// colormap, L, transfer function, method options and figure layout that make one figure from a
// scene. Read by --view (ocast-render, ocast-reference, ocast-bench), written by the window's
// "v" key, so that a figure found by hand is reproduced from a Makefile.
#pragma once
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "ocast/document.hpp"
#include "options.hpp"

namespace ocast::render {

// A validated camera object {lon, lat, range_km, heading, pitch} (views and camera paths).
Camera camera_from(const json& camera);

// A validated view document. Error(descriptor) naming the file and JSON path.
json read_view(const std::filesystem::path& file);

// Sets every member of `view` into `o` and `camera`, except those whose command-line option
// given("--name") reports as given (the command line wins). Error(descriptor) naming `file`.
void apply_view(const json& view, const std::string& file, RenderOptions& o,
                const std::function<bool(const char* option)>& given);

// The view that reproduces a rendering: options o with camera cam of variable `variable`,
// with the colour range and L in effect written as numbers.
json view_document(const RenderOptions& o, const Camera& cam, const std::string& variable, const ColourRange& range, double L);

}  // namespace ocast::render
