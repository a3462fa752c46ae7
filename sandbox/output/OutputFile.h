#pragma once
// An output file that appears whole or not at all.
//
// A regular file (or one that does not exist yet) is written to an unnamed temporary
// file in the destination's folder (Linux O_TMPFILE), which is given its name only by
// commit(): a run that fails, is interrupted, or is killed (even by SIGKILL) leaves
// nothing behind. Where the file system has no unnamed files, a hidden temporary file
// beside the destination is used instead, and removed on failure or interruption.
// A symbolic link is written through (the file it points to is replaced, the link stays);
// a device or a FIFO (/dev/stdout, a named pipe) is written directly, as it goes.
//
// Several outputs of one command commit together: prepare() every one of them (which
// finds a full disk or a failed write), then commit() them.

#include <memory>
#include <ostream>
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

  std::ostream& stream();
  const std::string& path() const { return path_; }
  // A path another program (ffmpeg) can write the file at until commit().
  std::string temporaryPath() const;
  // Bytes written through stream() so far.
  long long bytesWritten() const;

  void prepare();  // everything written and flushed; throws CommandError if a write failed
  void commit();   // prepare(), then the file takes its name

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string path_;
  std::string what_;
};

}  // namespace tether::sandbox
