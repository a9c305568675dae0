// SPDX-License-Identifier: MIT
// The OceanCast release every program reports (--version) and writes into its descriptors.
#pragma once

namespace ocast {

// "MAJOR.MINOR.PATCH" of the project (CMake's PROJECT_VERSION).
const char* version();

}  // namespace ocast
