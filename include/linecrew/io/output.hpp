#pragma once
/// \file The one writer of every output file and of standard output: each write is checked,
/// files appear whole or not at all (temporary file + rename), and a failure is an OutputError
/// naming the path and the operating system's reason.

#include <filesystem>
#include <memory>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace linecrew::io {

/// A write that failed. `path()` is the output as the caller named it ("-" for standard
/// output), `reason()` says why, e.g. "cannot write: No space left on device". what() is
/// "<path>: <reason>" with "standard output" for "-".
class OutputError : public std::runtime_error {
 public:
  OutputError(std::string path, std::string reason);
  const std::string& path() const { return path_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string path_;
  std::string reason_;
};

/// One output of a program, written in full or not at all.
///
/// - `""` or `"-"`: standard output (file descriptor 1; std::cout is flushed first so earlier
///   text keeps its place).
/// - A regular file, or a path that does not exist yet: written to a temporary file in the same
///   directory (`.<name>.<pid>-<n>.tmp`, the existing file's permissions), renamed over the
///   path by commit(). Until then, and when commit() is never reached (an exception, an early
///   return), the path keeps its old content and the temporary file is removed. A symbolic link
///   is followed: the file it names is replaced, the link stays.
/// - A device, FIFO or socket (`/dev/null`, `/dev/stdout`, a pipe): written in place.
///
/// The constructor opens the output, so a bad path fails before any work is done. Every write
/// is checked; after the first failure later writes are dropped and that failure is what
/// commit() reports. Not thread safe; one Output per destination at a time.
///
/// ```cpp
/// io::Output out(path);               // throws OutputError: "/nonexistent/p.json: cannot ..."
/// out.stream() << text;               // or out.write(text)
/// out.commit();                       // flush, sync, close, rename; throws OutputError
/// ```
class Output {
 public:
  /// Opens `path` (see above). Throws OutputError.
  explicit Output(const std::filesystem::path& path);
  Output(const Output&) = delete;
  Output& operator=(const Output&) = delete;
  Output(Output&&) noexcept;
  Output& operator=(Output&&) noexcept;
  /// Removes the temporary file unless commit() succeeded.
  ~Output();

  /// A stream over this output (buffered; errors are remembered, see commit()).
  std::ostream& stream();
  /// Append `text`; throws OutputError when an earlier or this write failed.
  void write(std::string_view text);
  /// Flush everything, then (files) sync, close and rename into place. Throws OutputError
  /// naming the path and the first failure. A second call does nothing.
  void commit();

  /// The path as given ("-" for standard output).
  const std::string& path() const;
  /// True for standard output.
  bool is_stdout() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Output(path), write(content), commit(): the whole-content convenience.
void write_output(const std::filesystem::path& path, std::string_view content);

/// Flush std::cout (and C stdio's stdout) and report whether everything written so far reached
/// standard output; throws OutputError("-", ...) when not. For programs that wrote through
/// std::cout directly (help texts, third-party code).
void flush_standard_output();

}  // namespace linecrew::io
