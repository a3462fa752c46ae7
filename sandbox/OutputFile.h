#pragma once
// An output file that appears whole or not at all: written to a temporary file beside
// the destination, renamed over it by commit(). If the command fails before commit(),
// the temporary file is removed and the destination is left as it was.

#include <fstream>
#include <string>

namespace tether::sandbox {

class OutputFile {
 public:
  // Opens the temporary file now, so an unwritable path fails before any work is done.
  // Throws CommandError naming the path and the reason.
  OutputFile(std::string path, std::string what);
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile();

  std::ostream& stream() { return stream_; }
  const std::string& path() const { return path_; }
  // For a program that writes the file itself (ffmpeg): it writes here, commit() renames.
  const std::string& temporaryPath() const { return temporaryPath_; }
  void commit();

 private:
  std::string path_;
  std::string what_;
  std::string temporaryPath_;
  std::ofstream stream_;
  bool committed_ = false;
};

}  // namespace tether::sandbox
