// SPDX-License-Identifier: MIT
#include "shaders.hpp"

#include <epoxy/gl.h>

#include <set>
#include <sstream>

#include "ocast/error.hpp"

namespace ocast::render {

const std::vector<std::pair<std::string, std::string>>& embedded_shaders();

namespace {

const std::string& file_text(const std::string& name) {
  for (const auto& [n, text] : embedded_shaders())
    if (n == name) return text;
  throw Error(Exit::internal, "shader file " + name + " is not compiled into this build");
}

// Appends file `name` with its includes expanded (each once). Every file's text is preceded by
// `#line 1 N` (N its source-string number, shader_source_number) and every return from an
// include by `#line NEXT PARENT`, so compiler messages "N:LINE" point into the files themselves.
void expand(const std::string& name, std::set<std::string>& seen, std::ostringstream& out, int depth) {
  if (depth > 8) throw Error(Exit::internal, "shader include cycle at " + name);
  std::istringstream in(file_text(name));
  std::string line;
  int number = 0;
  const int self = shader_source_number(name);
  if (depth > 0) out << "#line 1 " << self << "\n";
  while (std::getline(in, line)) {
    ++number;
    if (line.find("#include \"") == 0) {
      const std::string inc = line.substr(10, line.find('"', 10) - 10);
      if (seen.insert(inc).second) {
        expand(inc, seen, out, depth + 1);
        out << "#line " << number + 1 << " " << self << "\n";
      } else {
        out << "\n";  // already included: keep the line numbering
      }
      continue;
    }
    out << line << "\n";
  }
}

}  // namespace

std::string shader_source(const std::string& name, const std::vector<std::string>& defines) {
  std::set<std::string> seen;
  std::ostringstream body;
  expand(name, seen, body, 0);
  std::string text = body.str();
  const auto version_end = text.find('\n', text.find("#version")) + 1;
  std::string defs;
  for (const auto& d : defines) defs += "#define " + d + "\n";
  defs += "#line 2 " + std::to_string(shader_source_number(name)) + "\n";
  return text.substr(0, version_end) + defs + text.substr(version_end);
}

int shader_source_number(const std::string& name) {
  const auto& files = embedded_shaders();
  for (std::size_t i = 0; i < files.size(); ++i)
    if (files[i].first == name) return static_cast<int>(i);
  throw Error(Exit::internal, "shader file " + name + " is not compiled into this build");
}

std::string shader_source_numbers() {
  std::string s;
  for (const auto& name : shader_files()) s += (s.empty() ? "" : ", ") + std::to_string(shader_source_number(name)) + " = " + name;
  return s;
}

const std::vector<ProgramStages>& program_stages() {
  static const std::vector<ProgramStages> p = {
      {"mesh.vert", "surface.frag"}, {"mesh.vert", "proxy.frag"}, {"fullscreen.vert", "background.frag"}, {"fullscreen.vert", "raycast.frag"}};
  return p;
}

std::vector<std::string> shader_files() {
  std::vector<std::string> names;
  for (const auto& [n, text] : embedded_shaders()) names.push_back(n);
  return names;
}

namespace {

// Throws Error(gl) with the info log when a shader or program failed its compile or link step.
template <class GetIv, class GetLog, class Delete>
void check_status(GLuint object, GLenum status, GetIv get_iv, GetLog get_log, Delete del, const std::string& what) {
  GLint ok = 0;
  get_iv(object, status, &ok);
  if (ok) return;
  char log[4096];
  get_log(object, sizeof log, nullptr, log);
  del(object);
  throw Error(Exit::gl, what + " (source strings " + shader_source_numbers() + "): " + log);
}

GLuint compile(GLenum stage, const std::string& name, const std::string& source) {
  GLuint s = glCreateShader(stage);
  const char* src = source.c_str();
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  check_status(s, GL_COMPILE_STATUS, glGetShaderiv, glGetShaderInfoLog, glDeleteShader, "compiling shader " + name);
  return s;
}

}  // namespace

unsigned build_program(const std::string& vertex, const std::string& fragment, const std::vector<std::string>& defines) {
  GLuint vs = compile(GL_VERTEX_SHADER, vertex, shader_source(vertex, defines));
  GLuint fs = compile(GL_FRAGMENT_SHADER, fragment, shader_source(fragment, defines));
  GLuint p = glCreateProgram();
  glAttachShader(p, vs);
  glAttachShader(p, fs);
  glLinkProgram(p);
  glDeleteShader(vs);
  glDeleteShader(fs);
  check_status(p, GL_LINK_STATUS, glGetProgramiv, glGetProgramInfoLog, glDeleteProgram, "linking " + vertex + " + " + fragment);
  return p;
}

}  // namespace ocast::render
