// SPDX-License-Identifier: MIT
// ocast-shader-source STAGE [DEFINE...]: prints a stage's source as the renderer compiles it
// (includes expanded, defines injected), for the glslangValidator test; `--list` names the files.
#include <iostream>

#include "ocast/error.hpp"
#include "shaders.hpp"

int main(int argc, char** argv) {
  try {
    if (argc < 2) {
      std::cerr << "usage: ocast-shader-source STAGE [DEFINE...] | --list\n";
      return 2;
    }
    if (std::string(argv[1]) == "--list") {
      for (const auto& n : ocast::render::shader_files()) std::cout << n << "\n";
      return 0;
    }
    std::vector<std::string> defines(argv + 2, argv + argc);
    std::cout << ocast::render::shader_source(argv[1], defines);
    return 0;
  } catch (const ocast::Error& e) {
    std::cerr << "ocast-shader-source: error: " << e.what() << "\n";
    return static_cast<int>(e.code());
  }
}
