#include "src/sim/sweep_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <fstream>
#include <sstream>

#include "src/report/output_file.h"
#include "src/sim/scenario.h"

namespace auvdive {
namespace {

// This process's command line, arguments separated by spaces.
std::string own_command_line() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string cmd = ss.str();
  while (!cmd.empty() && cmd.back() == '\0') cmd.pop_back();
  for (char& c : cmd) {
    if (c == '\0') c = ' ';
  }
  return cmd;
}

std::string holder_text() {
  char host[256] = "?";
  ::gethostname(host, sizeof host - 1);
  char when[64] = "?";
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  if (::gmtime_r(&now, &tm)) std::strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return "pid " + std::to_string(::getpid()) + " on " + host + " since " + when + ": " +
         own_command_line() + "\n";
}

std::string read_holder(int fd) {
  std::string text;
  char buf[1024];
  ssize_t n;
  while ((n = ::pread(fd, buf, sizeof buf, static_cast<off_t>(text.size()))) > 0) {
    text.append(buf, static_cast<size_t>(n));
    if (text.size() > 4096) break;
  }
  while (!text.empty() && (text.back() == '\n' || text.back() == '\0')) text.pop_back();
  return text.empty() ? "a process that has not yet written its name" : text;
}

}  // namespace

SweepDirectoryLock::SweepDirectoryLock(const std::string& dir) : path_(dir + "/sweep.lock") {
  create_output_directory(dir);
  do {
    fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
  } while (fd_ < 0 && errno == EINTR);
  if (fd_ < 0) {
    throw OutputError(path_ + ": cannot open the lock file: " + std::strerror(errno));
  }
  int rc;
  do {
    rc = ::flock(fd_, LOCK_EX | LOCK_NB);
  } while (rc != 0 && errno == EINTR);
  if (rc != 0) {
    const int err = errno;
    const std::string holder = err == EWOULDBLOCK ? read_holder(fd_) : std::strerror(err);
    ::close(fd_);
    fd_ = -1;
    if (err == EWOULDBLOCK) {
      throw ScenarioError(dir + " is being written by another sweep or merge (" + holder +
                          "; lock file " + path_ +
                          "): wait for it to finish or choose another --out");
    }
    throw OutputError(path_ + ": cannot lock: " + holder);
  }
  const std::string me = holder_text();
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, me.data(), me.size(), 0) < 0) {
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    throw OutputError(path_ + ": cannot write the lock file: " + std::strerror(err));
  }
}

SweepDirectoryLock::~SweepDirectoryLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the flock
}

}  // namespace auvdive
