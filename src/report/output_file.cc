#include "src/report/output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace auvdive {
namespace {

constexpr size_t kBufferSize = 1 << 16;

std::string reason(int err) {
  return std::strerror(err);
}

}  // namespace

OutputFile::OutputFile(const std::string& path, Mode mode) {
  open(path, mode);
}

OutputFile::~OutputFile() {
  if (fd_ >= 0) {
    flush();
    ::close(fd_);
  }
}

void OutputFile::open(const std::string& path, Mode mode) {
  if (fd_ >= 0) ::close(fd_);
  path_ = path;
  fd_ = -1;
  buffer_.clear();
  error_.clear();
  const int flags = O_WRONLY | O_CREAT | O_CLOEXEC | (mode == Mode::kAppend ? O_APPEND : O_TRUNC);
  do {
    fd_ = ::open(path.c_str(), flags, 0666);
  } while (fd_ < 0 && errno == EINTR);
  if (fd_ < 0) fail("cannot open for writing", errno);
}

void OutputFile::fail(const char* what, int err) {
  if (error_.empty()) error_ = path_ + ": " + what + ": " + reason(err);
}

void OutputFile::write_out(const char* data, size_t n) {
  while (n > 0 && error_.empty()) {
    const ssize_t w = ::write(fd_, data, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      fail("cannot write", errno);
      return;
    }
    data += w;
    n -= static_cast<size_t>(w);
  }
}

void OutputFile::write(std::string_view text) {
  if (fd_ < 0 || !error_.empty()) return;
  if (buffer_.size() + text.size() > kBufferSize) {
    flush();
    if (text.size() > kBufferSize) {
      write_out(text.data(), text.size());
      return;
    }
  }
  buffer_.append(text);
}

void OutputFile::flush() {
  if (fd_ < 0) return;
  write_out(buffer_.data(), buffer_.size());
  buffer_.clear();
}

void OutputFile::close() {
  if (fd_ >= 0) {
    flush();
    if (::close(fd_) != 0) fail("cannot close", errno);
    fd_ = -1;
  }
  check();
}

void OutputFile::check() const {
  if (!error_.empty()) throw OutputError(error_);
}

void write_output_file(const std::string& path, std::string_view text) {
  OutputFile f(path);
  f.write(text);
  f.close();
}

void replace_output_file(const std::string& path, std::string_view text) {
  const std::string tmp = path + ".tmp";
  write_output_file(tmp, text);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    std::remove(tmp.c_str());
    throw OutputError(path + ": cannot replace it with " + tmp + ": " + reason(err));
  }
}

void create_output_directory(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) return;
  // the first missing ancestor that cannot be made is the one to name
  fs::path p;
  for (const fs::path& part : fs::path(path)) {
    p /= part;
    if (fs::is_directory(p, ec)) continue;
    if (fs::exists(fs::symlink_status(p, ec))) {
      throw OutputError(p.string() + ": cannot create the directory" +
                        (p == fs::path(path) ? std::string() : " " + path) +
                        ": a file that is not a directory is in the way");
    }
    if (::mkdir(p.c_str(), 0777) != 0 && errno != EEXIST) {
      throw OutputError(p.string() + ": cannot create the directory: " + reason(errno));
    }
  }
}

void OutputFailures::attempt(const std::function<void()>& write) {
  try {
    write();
  } catch (const OutputError& e) {
    messages_.push_back(e.what());
  } catch (const std::filesystem::filesystem_error& e) {
    messages_.push_back(e.what());
  }
}

void OutputFailures::throw_if_any() const {
  if (messages_.empty()) return;
  std::string m;
  for (const std::string& s : messages_) m += (m.empty() ? "" : "; ") + s;
  throw OutputError(m);
}

}  // namespace auvdive
