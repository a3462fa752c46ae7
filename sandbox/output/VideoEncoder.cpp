#include "sandbox/output/VideoEncoder.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sandbox/commands/CommandError.h"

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
  // ffmpeg's own messages go to a file: on failure its first line joins ours (one line).
  char messages[] = "/tmp/tether-ffmpeg-XXXXXX";
  const int messagesFd = ::mkstemp(messages);
  if (messagesFd >= 0) {
    ::close(messagesFd);
    messagesPath_ = messages;
  }
  command << shellQuoted(output_.temporaryPath()) << " 2>" << shellQuoted(messagesPath_.empty() ? "/dev/null" : messagesPath_);
  pipe_ = ::popen(command.str().c_str(), "w");
  if (!pipe_) throw CommandError("--video: could not start ffmpeg: " + systemErrorText());
}

VideoEncoder::~VideoEncoder() {
  if (pipe_) ::pclose(pipe_);
  if (!messagesPath_.empty()) ::unlink(messagesPath_.c_str());
}

std::string VideoEncoder::ffmpegSaid() const {
  std::ifstream in(messagesPath_);
  std::string line;
  std::getline(in, line);
  return line.empty() ? "" : ": ffmpeg said \"" + line + "\"";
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
    throw CommandError("--video: ffmpeg failed to encode '" + output_.path() + "' (" +
                       (WIFSIGNALED(status) ? "killed by signal " + std::to_string(WTERMSIG(status))
                                            : "exit status " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1)) +
                       ")" + ffmpegSaid() + "; no video written");
  }
  // ffmpeg does not always say when its output was cut short (a full disk): look.
  std::ifstream written(output_.temporaryPath(), std::ios::binary);
  std::ostringstream bytes;
  bytes << written.rdbuf();
  if (!isWholeVideo(bytes.str(), videoFormat(output_.path()))) {
    throw CommandError("--video: ffmpeg wrote an incomplete " + videoFormat(output_.path()) + " file for '" +
                       output_.path() + "' (a full disk?)" + ffmpegSaid() + "; no video written");
  }
}

bool isWholeVideo(const std::string& bytes, const std::string& format) {
  if (format == "gif") {
    return bytes.size() > 13 && bytes.compare(0, 6, "GIF89a") == 0 && bytes.back() == '\x3b';
  }
  // MP4: a sequence of boxes, each a 32-bit big-endian size (1: a 64-bit size follows) and
  // a four-letter type, that ends exactly at the end of the file.
  size_t at = 0;
  bool movie = false, media = false;
  auto byte = [&](size_t i) { return uint64_t(static_cast<unsigned char>(bytes[i])); };
  while (at + 8 <= bytes.size()) {
    uint64_t size = (byte(at) << 24) | (byte(at + 1) << 16) | (byte(at + 2) << 8) | byte(at + 3);
    const std::string type = bytes.substr(at + 4, 4);
    if (size == 1 && at + 16 <= bytes.size()) {
      size = 0;
      for (size_t k = 0; k < 8; ++k) size = (size << 8) | byte(at + 8 + k);
    }
    if (size < 8 || size > bytes.size() - at) return false;
    movie = movie || type == "moov";
    media = media || type == "mdat";
    at += size;
  }
  return at == bytes.size() && movie && media;
}

}  // namespace tether::sandbox
