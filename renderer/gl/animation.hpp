// SPDX-License-Identifier: MIT
// Animations: one frame per time step, written as numbered PNGs or encoded to H.264 MP4 by
// ffmpeg (a child process: the renderer links no video library).
#pragma once
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "ocast/png.hpp"

namespace ocast::render {

// Where the frames of an animation go: --out NAME.mp4, or a printf pattern of one integer
// conversion (frames/frame_%04d.png). Error(usage) for anything else.
struct FrameSink {
  std::string out;
  bool mp4 = false;
  explicit FrameSink(const std::string& out);
  std::string frame_file(std::size_t k) const;  // the PNG of frame k (for an MP4: in a scratch folder)
  // Encodes the frames written (an MP4: ffmpeg, then the scratch folder is removed).
  void finish(std::size_t frames, int fps) const;
  ~FrameSink();

 private:
  std::string scratch_;
};

// Draws frames 0..n-1 with draw(k) into sink, with a progress line per frame on stderr
// ("frame k of n (date), F frames/s, S s left"); `label(k)` names frame k in it.
void write_frames(std::size_t n, const std::function<Image(std::size_t)>& draw, const std::function<std::string(std::size_t)>& label,
                  const FrameSink& sink, int fps);

}  // namespace ocast::render
