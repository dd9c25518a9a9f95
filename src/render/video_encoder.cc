#include "src/render/video_encoder.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace auvdive::render {
namespace {

bool is_executable_file(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(path.c_str(), X_OK) == 0;
}

std::vector<char*> argv_of(const std::string& program, const std::vector<std::string>& args,
                           std::vector<std::string>* storage) {
  storage->clear();
  storage->push_back(program);
  storage->insert(storage->end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& s : *storage) argv.push_back(s.data());
  argv.push_back(nullptr);
  return argv;
}

// Exit status of a finished child, -1 when it died of a signal.
int wait_for(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The last `lines` lines of a text file.
std::string tail_of(const std::string& path, int lines) {
  std::ifstream in(path);
  std::vector<std::string> all;
  for (std::string l; std::getline(in, l);) all.push_back(l);
  std::string out;
  for (size_t i = all.size() > static_cast<size_t>(lines) ? all.size() - lines : 0; i < all.size();
       ++i) {
    out += all[i] + "\n";
  }
  return out;
}

// ffmpeg's filters: a flip for bottom-up frames (ffmpeg flips by a negative
// line stride, no copy) and, for odd sizes only, a pad to even ones
// (yuv420p).
std::string video_filter(const VideoSettings& s) {
  std::string f = s.bottom_up ? "vflip" : "";
  if (s.width % 2 != 0 || s.height % 2 != 0) {
    f += std::string(f.empty() ? "" : ",") + "pad=ceil(iw/2)*2:ceil(ih/2)*2";
  }
  return f.empty() ? "null" : f;
}

}  // namespace

std::string find_program(const std::string& program, const std::string& path_env) {
  if (program.empty()) return "";
  if (program.find('/') != std::string::npos) return is_executable_file(program) ? program : "";
  std::stringstream dirs(path_env);
  for (std::string dir; std::getline(dirs, dir, ':');) {
    if (dir.empty()) continue;
    const std::string candidate = dir + "/" + program;
    if (is_executable_file(candidate)) return candidate;
  }
  return "";
}

int run_program(const std::string& program, const std::vector<std::string>& args,
                std::string* out) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) return -1;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], 1);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  posix_spawn_file_actions_addclose(&actions, fds[1]);
  std::vector<std::string> storage;
  std::vector<char*> argv = argv_of(program, args, &storage);
  pid_t pid;
  const int rc = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[1]);
  if (rc != 0) {
    ::close(fds[0]);
    return -1;
  }
  char buf[4096];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof(buf))) != 0;) {
    if (n < 0) {
      if (errno == EINTR) continue;
      break;
    }
    if (out) out->append(buf, static_cast<size_t>(n));
  }
  ::close(fds[0]);
  return wait_for(pid);
}

bool ffmpeg_has_libx264(const std::string& ffmpeg_path) {
  std::string list;
  if (run_program(ffmpeg_path, {"-hide_banner", "-encoders"}, &list) != 0) return false;
  return list.find(" libx264 ") != std::string::npos;
}

VideoEncoder::VideoEncoder(const VideoSettings& s) : settings_(s), log_path_(s.output + ".log") {
  if (s.width <= 0 || s.height <= 0 || !(s.fps > 0)) {
    throw std::invalid_argument("video: bad frame size or rate");
  }
  char size[64], rate[32];
  std::snprintf(size, sizeof(size), "%dx%d", s.width, s.height);
  std::snprintf(rate, sizeof(rate), "%.6g", s.fps);
  // raw RGB frames on stdin; even sizes for yuv420p (pad one pixel if odd)
  const std::vector<std::string> args = {"-hide_banner",
                                         "-loglevel",
                                         "error",
                                         "-nostdin",
                                         "-y",
                                         "-f",
                                         "rawvideo",
                                         "-pix_fmt",
                                         "rgb24",
                                         "-s",
                                         size,
                                         "-framerate",
                                         rate,
                                         "-i",
                                         "pipe:0",
                                         "-vf",
                                         video_filter(s),
                                         "-c:v",
                                         "libx264",
                                         "-preset",
                                         s.preset,
                                         "-crf",
                                         std::to_string(s.crf),
                                         "-pix_fmt",
                                         "yuv420p",
                                         "-movflags",
                                         "+faststart",
                                         s.output};

  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0)
    throw std::runtime_error("video: cannot create a pipe to ffmpeg");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], 0);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, log_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  std::vector<std::string> storage;
  std::vector<char*> argv = argv_of(s.ffmpeg_path, args, &storage);
  pid_t pid;
  const int rc = posix_spawn(&pid, s.ffmpeg_path.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[0]);
  if (rc != 0) {
    ::close(fds[1]);
    throw std::runtime_error("video: cannot start " + s.ffmpeg_path + ": " + std::strerror(rc));
  }
  pid_ = pid;
  pipe_fd_ = fds[1];
  feeder_ = std::thread([this] { feed(); });
}

VideoEncoder::~VideoEncoder() {
  if (!finished_) finish();
}

bool VideoEncoder::push(std::shared_ptr<const RgbImage> image) {
  std::unique_lock<std::mutex> lock(mutex_);
  not_full_.wait(lock, [this] {
    return frames_.size() < static_cast<size_t>(std::max(1, settings_.queue)) || failed_;
  });
  if (failed_) return false;
  frames_.push_back(std::move(image));
  not_empty_.notify_one();
  return true;
}

void VideoEncoder::feed() {
  // a broken pipe (ffmpeg gone) must give EPIPE here, not kill the process
  sigset_t block;
  sigemptyset(&block);
  sigaddset(&block, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &block, nullptr);

  while (true) {
    std::shared_ptr<const RgbImage> image;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      not_empty_.wait(lock, [this] { return !frames_.empty() || closing_; });
      if (frames_.empty()) return;
      image = std::move(frames_.front());
      frames_.pop_front();
      not_full_.notify_one();
    }
    const unsigned char* p = image->rgb.data();
    size_t left = image->rgb.size();
    while (left > 0) {
      const ssize_t n = ::write(pipe_fd_, p, left);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        // consume the pending SIGPIPE of this thread, then report
        const timespec zero{0, 0};
        sigtimedwait(&block, nullptr, &zero);
        std::lock_guard<std::mutex> lock(mutex_);
        failed_ = true;
        failure_ = "ffmpeg stopped reading frames";
        frames_.clear();
        not_full_.notify_all();
        return;
      }
      p += n;
      left -= static_cast<size_t>(n);
    }
  }
}

std::string VideoEncoder::finish() {
  if (finished_) return failure_;
  finished_ = true;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  not_empty_.notify_all();
  if (feeder_.joinable()) feeder_.join();
  ::close(pipe_fd_);
  pipe_fd_ = -1;
  const int status = wait_for(pid_);
  if (status != 0 || failed_) {
    const std::string log = tail_of(log_path_, 8);
    failure_ = (failed_ ? failure_ : "ffmpeg exited with status " + std::to_string(status)) +
               (log.empty() ? "" : ":\n" + log);
    return failure_;
  }
  std::error_code ec;
  std::filesystem::remove(log_path_, ec);
  return "";
}

}  // namespace auvdive::render
