// VideoEncoder: raw RGB frames streamed to Debian's ffmpeg over a socket (a socket rather than a
// pipe so that a dead encoder is an EPIPE error here, not a SIGPIPE that ends cglab).
#include "video/video_encoder.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/error.h"

extern char** environ;

namespace cglab {
namespace {

std::string lower_extension(const std::string& path) {
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string extension = path.substr(dot + 1);
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension;
}

std::string read_whole_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

// The encoder's last non-empty line of messages, for an error that says what went wrong.
std::string last_line(const std::string& text) {
  std::istringstream lines(text);
  std::string line, last;
  while (std::getline(lines, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  if (last.size() > 200) last = last.substr(0, 200) + "...";
  return escape_for_message(last);
}

std::vector<std::string> encoder_arguments(VideoFormat format, int width, int height, int fps,
                                           const std::string& output) {
  std::vector<std::string> args = {video_encoder_program(),
                                   "-hide_banner",
                                   "-loglevel",
                                   "error",
                                   "-nostdin",
                                   "-f",
                                   "rawvideo",
                                   "-pix_fmt",
                                   "rgb24",
                                   "-video_size",
                                   std::to_string(width) + "x" + std::to_string(height),
                                   "-framerate",
                                   std::to_string(fps),
                                   "-i",
                                   "pipe:0",
                                   "-threads",
                                   "1",
                                   "-fflags",
                                   "+bitexact",
                                   "-flags:v",
                                   "+bitexact",
                                   "-map_metadata",
                                   "-1"};
  if (format == VideoFormat::mp4) {
    // 4:2:0 H.264 plays everywhere (browsers, slides, Gradescope's viewer); it needs even sizes,
    // so an odd side gets one black row or column. CRF 12 keeps the labs' thin lines crisp.
    for (const char* a : {"-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-preset", "medium", "-crf", "12",
                          "-pix_fmt", "yuv420p", "-movflags", "+faststart", "-f", "mp4"})
      args.emplace_back(a);
  } else {
    // One palette for the whole video, taken from every frame, and no dithering: flat lab colours
    // stay flat and the same frames give the same file.
    for (const char* a :
         {"-filter_complex", "[0:v]split[a][b];[a]palettegen=stats_mode=full[p];[b][p]paletteuse=dither=none", "-loop",
          "0", "-f", "gif"})
      args.emplace_back(a);
  }
  args.push_back(output);
  return args;
}

}  // namespace

VideoFormat video_format_of(const std::string& path) {
  const std::string extension = lower_extension(path);
  if (extension == "mp4") return VideoFormat::mp4;
  if (extension == "gif") return VideoFormat::gif;
  throw Error(escape_for_message(path) + ": a video is .mp4 or .gif");
}

std::string video_encoder_program() {
  const char* program = std::getenv("CGLAB_FFMPEG");
  return program && *program ? program : "ffmpeg";
}

VideoEncoder::VideoEncoder(VideoFormat format, int width, int height, int fps)
    : format_(format), width_(width), height_(height) {
  if (width < 1 || height < 1 || fps < 1) throw Error("video: bad frame size or rate");
  const char* tmp = std::getenv("TMPDIR");
  std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/cglab-video-XXXXXX";
  std::vector<char> buffer(pattern.begin(), pattern.end());
  buffer.push_back('\0');
  if (!mkdtemp(buffer.data()))
    throw Error("video: cannot make a temporary folder: " + std::string(std::strerror(errno)));
  folder_ = buffer.data();

  int sockets[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sockets) != 0) {
    stop();
    throw Error("video: cannot start the encoder: " + std::string(std::strerror(errno)));
  }
  input_ = sockets[0];

  const std::vector<std::string> args = encoder_arguments(format, width, height, fps, folder_ + "/video");
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, sockets[1], 0);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, (folder_ + "/messages").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  const int spawned = posix_spawnp(&child_, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(sockets[1]);
  if (spawned != 0) {
    child_ = -1;
    stop();
    if (spawned == ENOENT)
      throw Error("video: the encoder program '" + escape_for_message(args[0]) +
                  "' was not found; install ffmpeg (Debian: apt-get install ffmpeg) or set CGLAB_FFMPEG");
    throw Error("video: cannot start '" + escape_for_message(args[0]) + "': " + std::strerror(spawned));
  }
}

VideoEncoder::~VideoEncoder() { stop(); }

void VideoEncoder::stop() noexcept {
  if (input_ >= 0) close(input_);
  input_ = -1;
  if (child_ > 0) {
    kill(child_, SIGKILL);
    waitpid(child_, nullptr, 0);
  }
  child_ = -1;
  if (!folder_.empty()) {
    unlink((folder_ + "/video").c_str());
    unlink((folder_ + "/messages").c_str());
    rmdir(folder_.c_str());
  }
  folder_.clear();
}

void VideoEncoder::fail(std::string_view what) {
  if (input_ >= 0) close(input_);
  input_ = -1;
  int status = 0;
  if (child_ > 0 && waitpid(child_, &status, 0) == child_) child_ = -1;
  const std::string said = folder_.empty() ? "" : last_line(read_whole_file(folder_ + "/messages"));
  stop();
  throw Error("video: " + std::string(what) + (said.empty() ? "" : ": " + said));
}

void VideoEncoder::add_frame(const Image& frame) {
  if (input_ < 0) throw Error("video: the encoder has finished");
  if (frame.width != width_ || frame.height != height_ || (frame.channels != 3 && frame.channels != 4))
    throw Error("video: frame " + std::to_string(frames_ + 1) + " is " + std::to_string(frame.width) + "x" +
                std::to_string(frame.height) + ", the video is " + std::to_string(width_) + "x" +
                std::to_string(height_));
  std::vector<std::uint8_t> rgb;
  const std::uint8_t* bytes = frame.pixels.data();
  std::size_t size = frame.pixels.size();
  if (frame.channels == 4) {
    rgb.resize(static_cast<std::size_t>(width_) * height_ * 3);
    for (std::size_t i = 0, j = 0; j < rgb.size(); i += 4, j += 3) std::memcpy(&rgb[j], &frame.pixels[i], 3);
    bytes = rgb.data();
    size = rgb.size();
  }
  while (size > 0) {
    const ssize_t sent = send(input_, bytes, size, MSG_NOSIGNAL);
    if (sent < 0) {
      if (errno == EINTR) continue;
      fail("the encoder stopped at frame " + std::to_string(frames_ + 1));
    }
    bytes += sent;
    size -= static_cast<std::size_t>(sent);
  }
  ++frames_;
}

std::string VideoEncoder::finish() {
  if (input_ < 0) throw Error("video: the encoder has finished");
  if (frames_ == 0) fail("no frames to encode");
  close(input_);
  input_ = -1;
  int status = 0;
  pid_t waited;
  do waited = waitpid(child_, &status, 0);
  while (waited < 0 && errno == EINTR);
  child_ = -1;
  if (waited < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) fail("the encoder failed");
  std::string video = read_whole_file(folder_ + "/video");
  if (video.empty()) fail("the encoder wrote nothing");
  stop();
  return video;
}

}  // namespace cglab
