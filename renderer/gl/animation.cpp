// SPDX-License-Identifier: MIT
#include "animation.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "ocast/document.hpp"
#include "ocast/error.hpp"

extern char** environ;

namespace ocast::render {
namespace fs = std::filesystem;

namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// One %d-style conversion (%d, %04d, %5d), no other '%' but "%%".
bool one_integer_conversion(const std::string& s) {
  int conversions = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '%') continue;
    if (i + 1 < s.size() && s[i + 1] == '%') {
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) ++j;
    if (j >= s.size() || s[j] != 'd') return false;
    ++conversions;
    i = j;
  }
  return conversions == 1;
}

// Runs argv (no shell) and waits; Error(output) when it cannot start or fails.
void run_child(const std::vector<std::string>& args, const std::string& what) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid;
  if (posix_spawnp(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0)
    throw Error(Exit::output, what + ": cannot run " + args[0] + " (install ffmpeg: tools/install-deps.sh)");
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw Error(Exit::output, what + ": " + args[0] + " failed (exit status " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
}

}  // namespace

FrameSink::FrameSink(const std::string& out) : out(out), mp4(ends_with(out, ".mp4")) {
  if (mp4) {
    scratch_ = out + ".frames.tmp";
    fs::remove_all(scratch_);
    std::error_code ec;
    fs::create_directories(scratch_, ec);
    if (ec) throw Error(Exit::output, out + ": cannot make the frames folder " + scratch_ + ": " + ec.message());
  } else if (!one_integer_conversion(fs::path(out).filename().string())) {
    throw Error(Exit::usage, "--out " + out + ": several time steps make an animation: give NAME.mp4 or a frame pattern such as frames/frame_%04d.png");
  }
}

FrameSink::~FrameSink() {
  if (!scratch_.empty()) {
    std::error_code ec;
    fs::remove_all(scratch_, ec);
  }
}

std::string FrameSink::frame_file(std::size_t k) const {
  char buf[4096];
  if (mp4) std::snprintf(buf, sizeof buf, "%s/frame_%06zu.png", scratch_.c_str(), k);
  else std::snprintf(buf, sizeof buf, fs::path(out).filename().string().c_str(), static_cast<int>(k));
  return mp4 ? std::string(buf) : (fs::path(out).parent_path() / buf).string();
}

void FrameSink::finish(std::size_t frames, int fps) const {
  if (!mp4) return;
  const std::string tmp = out + ".tmp.mp4";
  // H.264 in yuv420p (what browsers play) needs even sizes; bitexact keeps the encoder's version
  // out of the file, and x264 is deterministic unless told otherwise.
  run_child({"ffmpeg", "-nostdin", "-loglevel", "error", "-y", "-framerate", std::to_string(fps), "-i", scratch_ + "/frame_%06d.png",
             "-frames:v", std::to_string(frames), "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-pix_fmt", "yuv420p",
             "-preset", "medium", "-crf", "18", "-movflags", "+faststart", "-map_metadata", "-1", "-fflags", "+bitexact",
             "-flags:v", "+bitexact", tmp},
            "--out " + out);
  std::error_code ec;
  fs::rename(tmp, out, ec);
  if (ec) throw Error(Exit::output, out + ": cannot rename " + tmp + ": " + ec.message());
}

void write_frames(std::size_t n, const std::function<Image(std::size_t)>& draw, const std::function<std::string(std::size_t)>& label,
                  const FrameSink& sink, int fps) {
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t k = 0; k < n; ++k) {
    const std::string file = sink.frame_file(k);
    if (!fs::path(file).parent_path().empty()) fs::create_directories(fs::path(file).parent_path());
    write_png_rgba(file, draw(k));
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double rate = static_cast<double>(k + 1) / std::max(s, 1e-9);
    char line[256];
    std::snprintf(line, sizeof line, "ocast-render: frame %zu of %zu (%s), %.2f frames/s, %.0f s left\n", k + 1, n, label(k).c_str(),
                  rate, static_cast<double>(n - k - 1) / rate);
    std::cerr << line;
  }
  sink.finish(n, fps);
  std::cerr << "ocast-render: wrote " << sink.out << " (" << n << " frames" << (sink.mp4 ? ", " + std::to_string(fps) + " frames/s" : "") << ")\n";
}

}  // namespace ocast::render
