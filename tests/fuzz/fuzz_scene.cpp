// SPDX-License-Identifier: MIT
// libFuzzer target: what the renderer loads before any GL call. The first byte picks the input:
// even, the rest is a PLY proxy mesh given to read_ply; odd, the rest is a manifest given to
// load_scene in a copy of tests/fuzz/scene (a small real scene: its textures, DEM, statistics and
// mesh are there, so a mutated manifest reaches past the schema into the hashes, sizes and the
// files it names). Each must load or be refused with an ocast::Error; a crash, a sanitizer report
// or any other exception is a finding.
#include <unistd.h>

#include <cstdint>
#include <exception>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "fuzz_expect.hpp"
#include "ocast/error.hpp"
#include "ocast/proxy_mesh.hpp"
#include "ocast/scene.hpp"

#ifndef OCAST_FUZZ_SCENE
#error "OCAST_FUZZ_SCENE must name the scene folder"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const std::filesystem::path dir = [] {
    std::filesystem::path d = "/tmp/ocast-fuzz-scene-" + std::to_string(getpid());
    std::filesystem::remove_all(d);
    std::filesystem::copy(OCAST_FUZZ_SCENE, d, std::filesystem::copy_options::recursive);
    return d;
  }();
  const std::filesystem::path file = dir / ((data[0] & 1) ? "fuzz.json" : "fuzz.ply");
  std::ofstream(file, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  expect_success_or_refusal([&] {
    if (data[0] & 1) (void)ocast::load_scene(file);
    else (void)ocast::read_ply(file, "fuzz.ply");
  });
  return 0;
}
