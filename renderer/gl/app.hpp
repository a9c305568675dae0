// SPDX-License-Identifier: MIT
// One rendering job: headless to a PNG (and optional statistics JSON), or an interactive window.
#pragma once
#include "options.hpp"

namespace ocast::render {

void run_headless(const RenderOptions& options);
void run_window(const RenderOptions& options);

}  // namespace ocast::render
