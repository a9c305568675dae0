# SPDX-License-Identifier: MIT
# Writes OUT, a C++ file holding every file of shaders/ as a string keyed by its name, so the
# renderer binary needs no shader files at run time.
set(body "// Generated from shaders/ by embed_shaders.cmake. Do not edit.\n#include <string>\n#include <utility>\n#include <vector>\nnamespace ocast::render {\nconst std::vector<std::pair<std::string, std::string>>& embedded_shaders() {\n  static const std::vector<std::pair<std::string, std::string>> s = {\n")
file(GLOB files RELATIVE ${DIR} ${DIR}/*.glsl ${DIR}/*.vert ${DIR}/*.frag)
list(SORT files)
foreach(name IN LISTS files)
  file(READ ${DIR}/${name} text)
  string(APPEND body "    {\"${name}\", R\"ocastglsl(${text})ocastglsl\"},\n")
endforeach()
string(APPEND body "  };\n  return s;\n}\n}  // namespace ocast::render\n")
file(WRITE ${OUT}.new "${body}")
file(COPY_FILE ${OUT}.new ${OUT} ONLY_IF_DIFFERENT)
