// SPDX-License-Identifier: MIT
// ocast-shader-source STAGE [DEFINE...]: prints a stage's source as the renderer compiles it
// (includes expanded with #line directives, defines injected), for the glslangValidator test;
// --list names the files, --programs the vertex/fragment pairs the renderer links.
#include <iostream>

#include "ocast/cli.hpp"
#include "shaders.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Print a shader stage as ocast-render compiles it (includes expanded, defines injected)", "ocast-shader-source"};
  std::string stage;
  std::vector<std::string> defines;
  bool list = false, programs = false;
  app.add_option("STAGE", stage, "Shader file, e.g. raycast.frag");
  app.add_option("DEFINE", defines, "Defines as \"NAME VALUE\" (e.g. \"SAMPLING 2\"), one argument each");
  app.add_flag("--list", list, "Print the shader files compiled into the renderer, one a line");
  app.add_flag("--programs", programs, "Print the vertex and fragment stage of each program the renderer links, one pair a line");
  return ocast::cli_main(app, argc, argv, [&] {
    if (list) {
      for (const auto& n : ocast::render::shader_files()) std::cout << n << "\n";
    } else if (programs) {
      for (const auto& p : ocast::render::program_stages()) std::cout << p.vertex << " " << p.fragment << "\n";
    } else {
      if (stage.empty()) throw ocast::Error(ocast::Exit::usage, "STAGE is required (or --list, --programs)");
      std::cout << ocast::render::shader_source(stage, defines);
    }
  });
}
