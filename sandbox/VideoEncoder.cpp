#include "sandbox/VideoEncoder.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "sandbox/CommandError.h"

namespace tether::sandbox {

namespace {

// A path in single quotes for /bin/sh, with any single quote inside escaped.
std::string shellQuoted(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::string findFfmpegOrThrow();

// The path, once it is known that a video can be made there (checked before the output
// file is created).
const std::string& checkedVideoPath(const std::string& path) {
  if (videoFormat(path).empty()) {
    throw CommandError("--video: expected a file ending in .mp4 or .gif, got '" + path + "'");
  }
  findFfmpegOrThrow();
  return path;
}

std::string findFfmpegOrThrow() {
  std::string ffmpeg = findFfmpeg();
  if (ffmpeg.empty()) {
    throw CommandError("--video needs ffmpeg, which is not installed (Debian: apt-get install ffmpeg); "
                       "--frames DIR writes PNG frames without it");
  }
  return ffmpeg;
}

}  // namespace

std::string findFfmpeg() {
  const char* path = std::getenv("PATH");
  std::stringstream folders(path ? path : "");
  std::string folder;
  while (std::getline(folders, folder, ':')) {
    if (folder.empty()) continue;
    const std::string candidate = folder + "/ffmpeg";
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "";
}

std::string videoFormat(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (extension == ".mp4") return "mp4";
  if (extension == ".gif") return "gif";
  return "";
}

VideoEncoder::VideoEncoder(const std::string& path, int width, int height, double framesPerSecond)
    : output_(checkedVideoPath(path), "video"),
      width_(width),
      height_(height) {
  const std::string ffmpeg = findFfmpegOrThrow();
  const std::string format = videoFormat(path);
  std::ostringstream command;
  command << shellQuoted(ffmpeg) << " -hide_banner -loglevel error -nostdin -y -f rawvideo -pix_fmt rgba -s "
          << width << 'x' << height << " -framerate " << framesPerSecond << " -i -";
  if (format == "mp4") {
    // H.264 wants even sides and 4:2:0 chroma for players to accept it.
    command << " -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' -c:v libx264 -preset veryfast -crf 20 -pix_fmt yuv420p"
               " -movflags +faststart -f mp4 ";
  } else {
    // GIF frame delays are in hundredths of a second and viewers slow anything above
    // 50 fps, so at most 25 fps; one palette for the whole clip.
    const std::string rate = framesPerSecond > 25.0 ? "fps=25," : "";
    command << " -vf '" << rate << "split[a][b];[a]palettegen=stats_mode=diff[p];[b][p]paletteuse=dither=bayer:bayer_scale=4'"
            << " -loop 0 -f gif ";
  }
  command << shellQuoted(output_.temporaryPath());
  // A dying ffmpeg must not kill the sandbox with SIGPIPE: the write fails instead.
  std::signal(SIGPIPE, SIG_IGN);
  pipe_ = ::popen(command.str().c_str(), "w");
  if (!pipe_) throw CommandError("--video: could not start ffmpeg: " + systemErrorText());
}

VideoEncoder::~VideoEncoder() {
  if (pipe_) ::pclose(pipe_);
}

void VideoEncoder::addFrame(const render::Image& frame) {
  if (frame.width != width_ || frame.height != height_) {
    throw CommandError("--video: every frame must be " + std::to_string(width_) + "x" + std::to_string(height_));
  }
  if (std::fwrite(frame.rgba.data(), 1, frame.rgba.size(), pipe_) != frame.rgba.size()) {
    throw CommandError("--video: ffmpeg stopped taking frames while writing '" + output_.path() + "'");
  }
  ++frames_;
}

void VideoEncoder::finish() {
  const int status = ::pclose(pipe_);
  pipe_ = nullptr;
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw CommandError("--video: ffmpeg failed to encode '" + output_.path() + "' (exit status " +
                       std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
  }
  output_.commit();
}

}  // namespace tether::sandbox
