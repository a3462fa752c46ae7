#include "sandbox/output/OutputFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <optional>
#include <streambuf>
#include <vector>

#include "sandbox/commands/CommandError.h"
#include "sandbox/commands/Interruption.h"

namespace tether::sandbox {

namespace fs = std::filesystem;

namespace {

// A stream buffer over a file descriptor that remembers the first failed write.
class DescriptorBuffer final : public std::streambuf {
 public:
  explicit DescriptorBuffer(int fd) : fd_(fd), buffer_(size_t(1) << 16) {
    setp(buffer_.data(), buffer_.data() + buffer_.size());
  }
  int error() const { return error_; }
  long long bytes() const { return written_ + (pptr() - pbase()); }
  bool flushAll() { return drain() && error_ == 0; }

 protected:
  int overflow(int c) override {
    if (!drain()) return traits_type::eof();
    if (c != traits_type::eof()) {
      *pptr() = char(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return drain() ? 0 : -1; }

 private:
  bool drain() {
    const char* data = pbase();
    size_t left = size_t(pptr() - pbase());
    while (left > 0 && error_ == 0) {
      const ssize_t n = ::write(fd_, data, left);
      if (n < 0) {
        if (errno == EINTR) continue;
        error_ = errno;
        break;
      }
      data += n;
      left -= size_t(n);
      written_ += n;
    }
    setp(buffer_.data(), buffer_.data() + buffer_.size());
    return error_ == 0;
  }

  int fd_;
  std::vector<char> buffer_;
  int error_ = 0;
  long long written_ = 0;
};

// Where the bytes go until commit.
enum class Mode {
  Unnamed,  // O_TMPFILE in the destination's folder, linked into place at commit
  Named,    // a hidden temporary file beside the destination, renamed at commit
  Direct,   // a device or FIFO: written as it goes
};

std::string hiddenName(const fs::path& target, const std::string& tag) {
  return (target.parent_path() / ("." + target.filename().string() + "." + tag + "-" + std::to_string(::getpid())))
      .string();
}

// Where an unnamed file cannot be linked (no /proc, no privilege): its bytes copied into
// a new file at path.
bool copyInto(int fd, const std::string& path) {
  const int out = ::open(path.c_str(), O_CREAT | O_EXCL | O_WRONLY | O_CLOEXEC, 0666);
  if (out < 0) return false;
  char chunk[1 << 16];
  off_t offset = 0;
  for (;;) {
    const ssize_t n = ::pread(fd, chunk, sizeof chunk, offset);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = n < 0 ? errno : 0;
      ::close(out);
      if (error == 0) return true;
      ::unlink(path.c_str());
      errno = error;
      return false;
    }
    for (ssize_t done = 0; done < n;) {
      const ssize_t m = ::write(out, chunk + done, size_t(n - done));
      if (m < 0 && errno == EINTR) continue;
      if (m < 0) {
        const int error = errno;
        ::close(out);
        ::unlink(path.c_str());
        errno = error;
        return false;
      }
      done += m;
    }
    offset += n;
  }
}

}  // namespace

struct OutputFile::Impl {
  Mode mode = Mode::Unnamed;
  int fd = -1;
  std::string destination;  // the file written: the path, or where its symbolic link points
  std::string temporary;    // Named: the hidden file
  std::optional<EmergencyCleanup> cleanup;
  std::unique_ptr<DescriptorBuffer> buffer;
  std::unique_ptr<std::ostream> stream;
  bool committed = false;
};

OutputFile::OutputFile(std::string path, std::string what)
    : impl_(std::make_unique<Impl>()), path_(std::move(path)), what_(std::move(what)) {
  auto fail = [&](const std::string& reason) {
    throw CommandError("cannot write " + what_ + " '" + path_ + "': " + reason);
  };
  if (path_.empty()) throw CommandError(what_ + ": expected a file name, got ''");
  Impl& f = *impl_;
  std::error_code ec;
  f.destination = path_;
  if (fs::is_symlink(fs::symlink_status(path_, ec))) {  // write through the link
    const fs::path target = fs::weakly_canonical(path_, ec);
    if (ec) fail(ec == std::errc::too_many_symbolic_link_levels ? "a loop of symbolic links" : ec.message());
    f.destination = target.string();
  }
  const fs::file_status status = fs::status(f.destination, ec);
  if (fs::is_directory(status)) fail("it is a directory");
  if (fs::exists(status) && !fs::is_regular_file(status)) {
    f.mode = Mode::Direct;
    f.fd = ::open(f.destination.c_str(), O_WRONLY | O_CLOEXEC);
    if (f.fd < 0) fail(systemErrorText());
  } else {
    const fs::path target(f.destination);
    const std::string folder = target.has_parent_path() ? target.parent_path().string() : ".";
    f.fd = ::open(folder.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0666);
    if (f.fd < 0 && (errno == EOPNOTSUPP || errno == EISDIR || errno == EINVAL)) {  // no unnamed files here
      f.mode = Mode::Named;
      f.temporary = hiddenName(target, "tmp");
      f.fd = ::open(f.temporary.c_str(), O_CREAT | O_TRUNC | O_RDWR | O_CLOEXEC, 0666);
      if (f.fd >= 0) f.cleanup.emplace(f.temporary);
    }
    if (f.fd < 0) fail(systemErrorText());
  }
  f.buffer = std::make_unique<DescriptorBuffer>(f.fd);
  f.stream = std::make_unique<std::ostream>(f.buffer.get());
  f.stream->precision(17);
}

OutputFile::~OutputFile() {
  Impl& f = *impl_;
  if (f.fd >= 0) ::close(f.fd);
  if (!f.committed && f.mode == Mode::Named) ::unlink(f.temporary.c_str());
}

std::ostream& OutputFile::stream() { return *impl_->stream; }

long long OutputFile::bytesWritten() const { return impl_->buffer->bytes(); }

std::string OutputFile::temporaryPath() const {
  const Impl& f = *impl_;
  if (f.mode == Mode::Named) return f.temporary;
  return "/proc/" + std::to_string(::getpid()) + "/fd/" + std::to_string(f.fd);
}

void OutputFile::prepare() {
  Impl& f = *impl_;
  f.stream->flush();
  if (!f.buffer->flushAll()) {
    throw CommandError("cannot write " + what_ + " '" + path_ + "': " + std::strerror(f.buffer->error()));
  }
}

void OutputFile::commit() {
  prepare();
  Impl& f = *impl_;
  auto fail = [&](int error) {
    throw CommandError("cannot write " + what_ + " '" + path_ + "': " + std::strerror(error));
  };
  if (f.mode == Mode::Named) {
    if (std::rename(f.temporary.c_str(), f.destination.c_str()) != 0) fail(errno);
  } else if (f.mode == Mode::Unnamed) {
    // The unnamed file gets a hidden name first (a link cannot replace a file), then
    // that name is renamed over the destination: a reader never sees half a file.
    const std::string linked = hiddenName(fs::path(f.destination), "new");
    EmergencyCleanup cleanup(linked);
    const std::string self = "/proc/self/fd/" + std::to_string(f.fd);
    if (::linkat(f.fd, "", AT_FDCWD, linked.c_str(), AT_EMPTY_PATH) != 0 &&  // needs CAP_DAC_READ_SEARCH
        ::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, linked.c_str(), AT_SYMLINK_FOLLOW) != 0 &&
        !copyInto(f.fd, linked)) {
      fail(errno);
    }
    if (std::rename(linked.c_str(), f.destination.c_str()) != 0) {
      const int error = errno;
      ::unlink(linked.c_str());
      fail(error);
    }
  }
  f.committed = true;
}

}  // namespace tether::sandbox
