// Checked output files (beside the figures, which every area of src/
// writes through them): every open, write, flush and close is checked, and
// a failure names the file and the system's reason (errno text).
//
// An OutputFile never throws while it is being written: the first failure
// is kept and every later write is skipped, so a run that streams rows
// (log.csv, trajectory.csv) finishes and its other files are still
// written. close() (or check()) throws OutputError with the kept failure.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace auvdive {

// A file or directory that could not be written; what() names it, e.g.
// "runs/a/log.csv: cannot write: No space left on device".
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class OutputFile {
 public:
  enum class Mode { kTruncate, kAppend };

  OutputFile() = default;
  // Opens path (see open()).
  explicit OutputFile(const std::string& path, Mode mode = Mode::kTruncate);
  // Closes the file if it is open; a failure there is lost (call close()).
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  // Opens (creates) path for writing; a failure is kept (see the header).
  void open(const std::string& path, Mode mode = Mode::kTruncate);
  bool is_open() const { return fd_ >= 0 || !error_.empty(); }
  // Buffers text; writes the buffer when it is full.
  void write(std::string_view text);
  // Writes the buffer to the file (not to the disk: no fsync).
  void flush();
  // Flushes and closes; throws OutputError if any step since open failed.
  void close();
  // Throws OutputError if any step so far failed.
  void check() const;

  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  const std::string& path() const { return path_; }

 private:
  void fail(const char* what, int err);
  void write_out(const char* data, size_t n);

  std::string path_;
  int fd_ = -1;
  std::string buffer_;
  std::string error_;
};

// Writes text into path (truncating it) and closes it; throws OutputError.
void write_output_file(const std::string& path, std::string_view text);

// Writes text into path through a temporary file beside it that is renamed
// over path, so a reader never sees half a file; throws OutputError.
void replace_output_file(const std::string& path, std::string_view text);

// Creates a directory and its parents; throws OutputError naming the first
// one that cannot be made (e.g. a regular file in its place).
void create_output_directory(const std::string& path);

// The failures of several independent writes: each is attempted, the
// failures are collected, and throw_if_any() reports all of them at once,
// so that one file that cannot be written does not cost the others.
class OutputFailures {
 public:
  // Runs write; an OutputError (or std::filesystem error) it throws is kept.
  void attempt(const std::function<void()>& write);
  void add(const std::string& message) { messages_.push_back(message); }
  bool empty() const { return messages_.empty(); }
  const std::vector<std::string>& messages() const { return messages_; }
  // Throws OutputError joining the messages ("; "), if there are any.
  void throw_if_any() const;

 private:
  std::vector<std::string> messages_;
};

}  // namespace auvdive
