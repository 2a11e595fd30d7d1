// Videos of a lab's frames — MP4 (H.264) and GIF — for the students' hand-ins of their
// helicopters and particles (docs/reference.md, "Videos"). The encoding is done by a program made
// for it, Debian's ffmpeg, fed raw frames on a socket: nothing here encodes by hand, and the frames
// stream through (a long video is never held in memory). The same frames give the same file
// (single-threaded, bit-exact encoding), so a replayed session always makes the same video.
#pragma once

#include <sys/types.h>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/image.h"

namespace cglab {

enum class VideoFormat { mp4, gif };

// The format a path's extension names (.mp4 or .gif, any case); Error for any other.
VideoFormat video_format_of(const std::string& path);

// The encoder program: $CGLAB_FFMPEG when set, else `ffmpeg` on PATH.
std::string video_encoder_program();

class VideoEncoder {
 public:
  // Starts the encoder for frames of width × height at `fps` frames per second. Throws Error with
  // what to install when the encoder program is missing.
  VideoEncoder(VideoFormat format, int width, int height, int fps);
  ~VideoEncoder();  // an unfinished encoder is stopped and its temporary files removed
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // One frame: width × height, RGB or RGBA (alpha ignored), row 0 at the top. Throws Error when
  // the frame's size differs or the encoder stopped (with the encoder's own last message).
  void add_frame(const Image& frame);
  // Waits for the encoder and returns the video file's bytes, for the output writer.
  std::string finish();
  int frame_count() const { return frames_; }

 private:
  void stop() noexcept;
  [[noreturn]] void fail(std::string_view what);

  VideoFormat format_;
  int width_, height_;
  int frames_ = 0;
  int input_ = -1;  // our end of the encoder's standard input
  pid_t child_ = -1;
  std::string folder_;  // private temporary folder: the encoder's output and its messages
};

}  // namespace cglab
