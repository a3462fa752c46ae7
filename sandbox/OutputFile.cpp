#include "sandbox/OutputFile.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "sandbox/CommandError.h"

namespace tether::sandbox {

namespace fs = std::filesystem;

OutputFile::OutputFile(std::string path, std::string what)
    : path_(std::move(path)), what_(std::move(what)) {
  std::error_code ec;
  if (path_.empty()) throw CommandError(what_ + ": expected a file name");
  if (fs::is_directory(path_, ec)) {
    throw CommandError("cannot write " + what_ + " '" + path_ + "': it is a directory");
  }
  const fs::path target(path_);
  std::string temporaryName = ".";  // hidden, beside the destination (same file system)
  temporaryName += target.filename().string();
  temporaryName += ".tmp-";
  temporaryName += std::to_string(::getpid());
  temporaryPath_ = (target.parent_path() / temporaryName).string();
  stream_.open(temporaryPath_, std::ios::out | std::ios::trunc | std::ios::binary);
  if (!stream_) {
    throw CommandError("cannot write " + what_ + " '" + path_ + "': " + systemErrorText());
  }
  stream_.precision(17);
}

void OutputFile::commit() {
  stream_.flush();
  const bool written = bool(stream_);
  stream_.close();
  if (!written || std::rename(temporaryPath_.c_str(), path_.c_str()) != 0) {
    const std::string reason = systemErrorText();
    std::remove(temporaryPath_.c_str());
    throw CommandError("cannot write " + what_ + " '" + path_ + "': " + reason);
  }
  committed_ = true;
}

OutputFile::~OutputFile() {
  if (!committed_) {
    stream_.close();
    std::remove(temporaryPath_.c_str());
  }
}

}  // namespace tether::sandbox
