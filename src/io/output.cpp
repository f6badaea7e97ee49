// The one checked, atomic writer (see output.hpp). POSIX file descriptors rather than
// std::ofstream so that every failure keeps the operating system's reason (errno).
#include "linecrew/io/output.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <streambuf>
#include <system_error>

namespace linecrew::io {
namespace {

std::string display_name(const std::string& path) {
  return path.empty() || path == "-" ? std::string("standard output") : path;
}

std::string os_reason(const char* what, int error) {
  return std::string(what) + ": " + std::strerror(error);
}

/// A stream buffer over a file descriptor that remembers the first failed write (errno) and
/// drops everything after it.
class FdBuffer final : public std::streambuf {
 public:
  void attach(int fd) {
    fd_ = fd;
    setp(buffer_.data(), buffer_.data() + buffer_.size());
  }
  /// Write out the buffer; false once any write failed.
  bool flush() {
    const std::ptrdiff_t pending = pptr() - pbase();
    if (pending > 0) write_all(pbase(), static_cast<std::size_t>(pending));
    setp(buffer_.data(), buffer_.data() + buffer_.size());
    return error_ == 0;
  }
  int error() const { return error_; }

 protected:
  int_type overflow(int_type c) override {
    if (!flush()) return traits_type::eof();
    if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
    *pptr() = traits_type::to_char_type(c);
    pbump(1);
    return c;
  }
  std::streamsize xsputn(const char* data, std::streamsize n) override {
    if (error_ != 0) return 0;
    const std::ptrdiff_t room = epptr() - pptr();
    if (n <= room) {
      std::memcpy(pptr(), data, static_cast<std::size_t>(n));
      pbump(static_cast<int>(n));
      return n;
    }
    // Large pieces go straight to the descriptor after what is buffered.
    if (!flush() || !write_all(data, static_cast<std::size_t>(n))) return 0;
    return n;
  }
  int sync() override { return flush() ? 0 : -1; }

 private:
  bool write_all(const char* data, std::size_t size) {
    while (size > 0 && error_ == 0) {
      const ssize_t written = ::write(fd_, data, size);
      if (written < 0) {
        if (errno != EINTR) error_ = errno;
        continue;
      }
      if (written == 0) error_ = EIO;
      data += written;
      size -= static_cast<std::size_t>(written);
    }
    return error_ == 0;
  }

  int fd_ = -1;
  int error_ = 0;
  std::array<char, 1 << 16> buffer_{};
};

}  // namespace

OutputError::OutputError(std::string path, std::string reason)
    : std::runtime_error(display_name(path) + ": " + reason),
      path_(std::move(path)),
      reason_(std::move(reason)) {}

struct Output::Impl {
  std::string path;                 // as given
  std::filesystem::path target;     // the file renamed into place ("" when written in place)
  std::filesystem::path temporary;  // "" when written in place
  int fd = -1;
  bool standard_output = false;
  bool committed = false;
  FdBuffer buffer;
  std::ostream stream{&buffer};

  Impl() = default;
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
  // Here rather than in ~Output, so a moved-over Output cleans up too.
  ~Impl() {
    if (committed) return;
    if (standard_output) buffer.flush();  // a stream, not a file: best effort
    discard();
  }

  [[noreturn]] void fail(const std::string& reason) {
    discard();
    throw OutputError(path, reason);
  }
  // Close and remove the temporary file (idempotent); standard output is left open.
  void discard() {
    if (fd >= 0 && !standard_output) ::close(fd);
    fd = -1;
    if (!temporary.empty()) ::unlink(temporary.c_str());
    temporary.clear();
  }
  void open_in_place() {
    fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
    if (fd < 0) fail(os_reason("cannot open", errno));
  }
  void open_temporary(const std::filesystem::path& file, mode_t mode, bool keep_mode) {
    target = file;
    const std::filesystem::path dir = file.has_parent_path() ? file.parent_path() : ".";
    // Built by appending: g++ 12 warns falsely (-Wrestrict) on "lit" + std::string here.
    std::string stem(1, '.');
    stem += file.filename().string();
    stem += '.';
    stem += std::to_string(::getpid());
    for (int n = 0; fd < 0; ++n) {
      temporary = dir / (stem + "-" + std::to_string(n) + ".tmp");
      fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, mode);
      if (fd < 0 && (errno != EEXIST || n >= 1000)) {
        temporary.clear();
        fail(os_reason("cannot create", errno));
      }
    }
    // The replaced file keeps its permissions (best effort: ownership cannot be kept).
    if (keep_mode) (void)::fchmod(fd, mode);
  }
};

Output::Output(const std::filesystem::path& path) : impl_(std::make_unique<Impl>()) {
  Impl& o = *impl_;
  o.path = path.string();
  if (o.path.empty() || o.path == "-") {
    o.path.assign(1, '-');
    flush_standard_output();  // earlier std::cout text keeps its place
    o.standard_output = true;
    o.fd = STDOUT_FILENO;
  } else {
    struct stat st {};
    if (::stat(o.path.c_str(), &st) == 0) {
      if (S_ISDIR(st.st_mode)) o.fail("is a directory");
      if (S_ISREG(st.st_mode)) {
        std::error_code ec;
        const std::filesystem::path real = std::filesystem::canonical(path, ec);
        o.open_temporary(ec ? path : real, st.st_mode & 07777, true);
      } else {
        o.open_in_place();
      }
    } else if (errno == ENOENT) {
      o.open_temporary(path, 0666, false);  // umask applies, as for any new file
    } else {
      o.fail(os_reason("cannot write", errno));
    }
  }
  o.buffer.attach(o.fd);
}

Output::Output(Output&&) noexcept = default;
Output& Output::operator=(Output&&) noexcept = default;

Output::~Output() = default;

std::ostream& Output::stream() {
  return impl_->stream;
}

void Output::write(std::string_view text) {
  impl_->stream.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (impl_->buffer.error() != 0) impl_->fail(os_reason("cannot write", impl_->buffer.error()));
}

void Output::commit() {
  Impl& o = *impl_;
  if (o.committed) return;
  if (!o.buffer.flush()) o.fail(os_reason("cannot write", o.buffer.error()));
  if (!o.standard_output) {
    // fsync before the rename, so a crash never leaves a renamed but empty file; devices and
    // pipes cannot sync (EINVAL), which is fine.
    if (::fsync(o.fd) != 0 && errno != EINVAL && errno != EROFS)
      o.fail(os_reason("cannot write", errno));
    const int fd = o.fd;
    o.fd = -1;
    if (::close(fd) != 0) o.fail(os_reason("cannot write", errno));
    if (!o.temporary.empty()) {
      if (::rename(o.temporary.c_str(), o.target.c_str()) != 0)
        o.fail(os_reason("cannot replace", errno));
      o.temporary.clear();
    }
  }
  o.committed = true;
}

const std::string& Output::path() const {
  return impl_->path;
}

bool Output::is_stdout() const {
  return impl_->standard_output;
}

void write_output(const std::filesystem::path& path, std::string_view content) {
  Output out(path);
  out.write(content);
  out.commit();
}

void flush_standard_output() {
  errno = 0;
  std::cout.flush();
  const bool ok = static_cast<bool>(std::cout) && std::fflush(stdout) == 0 && !std::ferror(stdout);
  if (!ok) {
    const int error = errno;
    throw OutputError("-", error != 0 ? os_reason("cannot write", error) : "cannot write");
  }
}

}  // namespace linecrew::io
