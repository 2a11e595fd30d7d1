// "The GIF plays in Chromium": a `cglab shot --video x.gif` GIF loaded in headless Chromium and
// decoded there by the browser's own GIF decoder (WebCodecs' ImageDecoder): every frame decodes,
// at the shot's size and in the shot's number, and the last frame drawn to a canvas has the mean
// colour of the picture `shot -o` writes for that frame (within the GIF's palette). Skips without
// chromium or ffmpeg.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "core/image.h"
#include "support/decoded_video.h"
#include "support/run_command.h"

namespace cglab {
namespace {

std::string scratch(const std::string& name) {
  return ::testing::TempDir() + "cglab-video-browser-" + std::to_string(getpid()) + "-" + name;
}

std::string base64(const std::string& bytes) {
  static const char digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string text;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    unsigned value = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) value |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) value |= static_cast<unsigned char>(bytes[i + 2]);
    text += digits[(value >> 18) & 63];
    text += digits[(value >> 12) & 63];
    text += i + 1 < bytes.size() ? digits[(value >> 6) & 63] : '=';
    text += i + 2 < bytes.size() ? digits[value & 63] : '=';
  }
  return text;
}

// What runs in the page: decodes the GIF (embedded) and resolves to what it found.
std::string decoding_script(const std::string& gif) {
  return R"((async () => {
  try {
    const bytes = Uint8Array.from(atob(')" +
         base64(gif) + R"('), c => c.charCodeAt(0));
    const decoder = new ImageDecoder({data: bytes, type: 'image/gif'});
    await decoder.tracks.ready;
    await decoder.completed;
    const track = decoder.tracks.selectedTrack;
    let sizes = [], mean = [0, 0, 0];
    for (let i = 0; i < track.frameCount; ++i) {
      const {image} = await decoder.decode({frameIndex: i});
      sizes.push(image.displayWidth + 'x' + image.displayHeight);
      if (i == track.frameCount - 1) {
        const canvas = new OffscreenCanvas(image.displayWidth, image.displayHeight);
        const context = canvas.getContext('2d');
        context.drawImage(image, 0, 0);
        const pixels = context.getImageData(0, 0, canvas.width, canvas.height).data;
        for (let k = 0; k < pixels.length; k += 4) for (let c = 0; c < 3; ++c) mean[c] += pixels[k + c];
        mean = mean.map(v => (v / (pixels.length / 4)).toFixed(2));
      }
      image.close();
    }
    return 'frames=' + track.frameCount + ' sizes=' + [...new Set(sizes)].join(',') + ' mean=' + mean.join(',');
  } catch (e) { return 'error=' + e; }
})())";
}

// Headless Chromium driven over its DevTools pipe (--remote-debugging-pipe: commands on its fd 3,
// answers on its fd 4, each a JSON message ending in NUL): a new tab navigated to the file `page`, `script` evaluated
// there with its promise awaited, the string it resolved to returned ("" when Chromium did not answer).
std::string evaluate_in_chromium(const std::string& page, const std::string& script) {
  int to_browser[2], from_browser[2];
  if (pipe(to_browser) != 0 || pipe(from_browser) != 0) return "";
  const std::string profile = scratch("profile");  // a fresh one, so parallel runs never share it
  const std::string profile_option = "--user-data-dir=" + profile;
  const pid_t child = fork();
  if (child == 0) {
    dup2(to_browser[0], 3);
    dup2(from_browser[1], 4);
    for (int fd : {to_browser[0], to_browser[1], from_browser[0], from_browser[1]})
      if (fd > 4) close(fd);
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, 1), dup2(null, 2);
    execlp("chromium", "chromium", "--headless", "--no-sandbox", "--disable-gpu", "--remote-debugging-pipe",
           profile_option.c_str(), "about:blank", static_cast<char*>(nullptr));
    _exit(127);
  }
  close(to_browser[0]), close(from_browser[1]);
  const auto send = [&](const std::string& message) {
    const std::string framed = message + std::string(1, '\0');
    return write(to_browser[1], framed.data(), framed.size()) == static_cast<ssize_t>(framed.size());
  };
  std::string buffer;
  // The answer to command `id` (events before it are skipped).
  const auto answer = [&](int id) -> std::string {
    const std::string wanted = "\"id\":" + std::to_string(id) + ",";
    for (;;) {
      for (std::size_t end; (end = buffer.find('\0')) != std::string::npos;) {
        std::string message = buffer.substr(0, end);
        buffer.erase(0, end + 1);
        if (message.find(wanted) != std::string::npos) return message;
      }
      char chunk[65536];
      const ssize_t n = read(from_browser[0], chunk, sizeof chunk);
      if (n <= 0) return "";
      buffer.append(chunk, static_cast<std::size_t>(n));
    }
  };
  const auto field = [](const std::string& message, const std::string& name) {
    const std::string key = "\"" + name + "\":\"";
    const auto at = message.find(key);
    if (at == std::string::npos) return std::string();
    return message.substr(at + key.size(), message.find('"', at + key.size()) - at - key.size());
  };
  std::string result;
  if (send(R"({"id":1,"method":"Target.createTarget","params":{"url":"about:blank"}})")) {
    const std::string target = field(answer(1), "targetId");
    if (send(R"({"id":2,"method":"Target.attachToTarget","params":{"targetId":")" + target + R"(","flatten":true}})")) {
      const std::string session = field(answer(2), "sessionId");
      // A page of a file: a secure context, where WebCodecs' ImageDecoder exists (about:blank has none).
      send(R"({"id":3,"sessionId":")" + session + R"(","method":"Page.navigate","params":{"url":"file://)" + page +
           "\"}}");
      answer(3);
      std::string expression;
      for (char c : script)
        expression += c == '\n'   ? std::string("\\n")
                      : c == '"'  ? std::string("\\\"")
                      : c == '\\' ? std::string("\\\\")
                                  : std::string(1, c);
      if (send(R"({"id":4,"sessionId":")" + session +
               R"(","method":"Runtime.evaluate","params":{"awaitPromise":true,"returnByValue":true,"expression":")" +
               expression + "\"}}"))
        result = field(answer(4), "value");
      send(R"({"id":5,"method":"Browser.close"})");
    }
  }
  close(to_browser[1]), close(from_browser[0]);
  int status = 0;
  waitpid(child, &status, 0);
  std::filesystem::remove_all(profile);
  return result;
}

TEST(ShotVideoInChromium, TheGifDecodesInTheBrowserFrameForFrame) {
  if (std::system("command -v chromium >/dev/null 2>&1") != 0) GTEST_SKIP() << "chromium is not installed";
  if (!testing::have_ffmpeg()) GTEST_SKIP() << "ffmpeg is not installed";
  const std::string gif = scratch("x.gif"), png = scratch("last.png"), page = scratch("page.html");
  const std::string shot = "shot rotations --size 96x64 --input '+X +X +Y' --frames 7";
  const auto video =
      testing::run_cglab(shot + " --video '" + gif + "' -o '" + png + "'", scratch("run"), "EGL_PLATFORM=surfaceless");
  ASSERT_EQ(video.status, 0) << video.err;
  testing::write_whole_file(page, "<!doctype html><title>cglab GIF</title>\n");
  const std::string found = evaluate_in_chromium(page, decoding_script(testing::read_whole_file(gif)));
  ASSERT_EQ(found.rfind("frames=", 0), 0u) << "Chromium's answer: " << found;
  int frames = 0;
  char sizes[64] = {};
  double r = 0, g = 0, b = 0;
  ASSERT_EQ(std::sscanf(found.c_str(), "frames=%d sizes=%63s mean=%lf,%lf,%lf", &frames, sizes, &r, &g, &b), 5)
      << found;
  EXPECT_EQ(frames, 7) << found;
  EXPECT_EQ(std::string(sizes), "96x64") << "every frame at the shot's size: " << found;
  const Image last = read_image(png);
  double mean[3] = {0, 0, 0};
  for (std::size_t k = 0; k < last.pixels.size(); ++k) mean[k % 3] += last.pixels[k];
  const double pixels = static_cast<double>(last.pixels.size() / 3);
  EXPECT_NEAR(r, mean[0] / pixels, 4.0) << found;
  EXPECT_NEAR(g, mean[1] / pixels, 4.0) << found;
  EXPECT_NEAR(b, mean[2] / pixels, 4.0) << found;
  for (const std::string& f : {gif, png, page}) unlink(f.c_str());
}

}  // namespace
}  // namespace cglab
