// SPDX-License-Identifier: MIT
// GLSL sources from shaders/ (compiled into the binary), with `#include "x.glsl"` resolved,
// `#line` directives after each expansion and feature defines injected after the #version
// line, and the programs built from them. Every define is NAME VALUE (shaders/defines.glsl).
#pragma once
#include <string>
#include <vector>

namespace ocast::render {

// The source of stage file `name` with its includes expanded and `defines` ("NAME" or
// "NAME VALUE") inserted. Error(internal) for an unknown file or include cycle.
std::string shader_source(const std::string& name, const std::vector<std::string>& defines);
std::vector<std::string> shader_files();
// The source-string number `#line` gives file `name` (its index among shader_files()), and
// the whole mapping as "0 = a.glsl, 1 = b.vert, ...".
int shader_source_number(const std::string& name);
std::string shader_source_numbers();

// The vertex/fragment pairs the renderer links into programs.
struct ProgramStages { std::string vertex, fragment; };
const std::vector<ProgramStages>& program_stages();

// Compiles and links a program; Error(gl) with the info log (and stage name) on failure.
unsigned build_program(const std::string& vertex, const std::string& fragment, const std::vector<std::string>& defines);

}  // namespace ocast::render
