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

void expand(const std::string& name, std::set<std::string>& seen, std::ostringstream& out, int depth) {
  if (depth > 8) throw Error(Exit::internal, "shader include cycle at " + name);
  std::istringstream in(file_text(name));
  std::string line;
  while (std::getline(in, line)) {
    const auto p = line.find("#include \"");
    if (p == 0) {
      const std::string inc = line.substr(10, line.find('"', 10) - 10);
      if (seen.insert(inc).second) expand(inc, seen, out, depth + 1);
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
  return text.substr(0, version_end) + defs + text.substr(version_end);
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
  throw Error(Exit::gl, what + ": " + log);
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
