// video.mp4 from rendered frames: raw RGB piped to an `ffmpeg` child
// process that encodes H.264 (libx264), yuv420p, in an MP4 that ordinary
// players open. Frames are fed from a thread of their own so encoding runs
// alongside the rendering.
#pragma once

#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "src/render/png_writer.h"

namespace auvdive::render {

// The full path of `program`: as given when it contains a '/', else found
// in the directories of `path_env` (a PATH-like list). "" when there is no
// executable file of that name.
std::string find_program(const std::string& program, const std::string& path_env);

// Runs `program` with `args` (no shell), returns its exit status (-1 if it
// could not start or died of a signal) and its standard output in *out.
int run_program(const std::string& program, const std::vector<std::string>& args, std::string* out);

// Whether the ffmpeg at `ffmpeg_path` lists the libx264 encoder.
bool ffmpeg_has_libx264(const std::string& ffmpeg_path);

struct VideoSettings {
  std::string ffmpeg_path;  // full path (find_program)
  std::string output;       // video.mp4
  int width = 0, height = 0;
  double fps = 30.0;
  std::string preset = "superfast";  // x264 preset: 1280x720 costs about 7 ms of CPU a
                                     // frame (veryfast 11 ms) for twice the file size
  int crf = 20;                      // x264 quality (lower is better)
  bool bottom_up = false;            // frames come bottom row first (OpenGL): ffmpeg flips them
  int queue = 8;                     // frames waiting for the pipe at most
};

class VideoEncoder {
 public:
  // Starts ffmpeg. Throws std::runtime_error when it cannot start; its
  // messages go to `output` + ".log", removed after a clean finish.
  explicit VideoEncoder(const VideoSettings& settings);
  // Stops ffmpeg if finish() was not called (the video is then incomplete).
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // Queues one frame (width x height RGB, rows in the settings' order). Blocks while the
  // queue is full. Returns false once ffmpeg has failed (see finish()).
  bool push(std::shared_ptr<const RgbImage> image);
  // Closes the pipe, waits for ffmpeg and returns "" on success, else why
  // it failed (with the end of ffmpeg's messages).
  std::string finish();

 private:
  void feed();

  VideoSettings settings_;
  std::string log_path_;
  int pid_ = -1;
  int pipe_fd_ = -1;
  std::mutex mutex_;
  std::condition_variable not_empty_, not_full_;
  std::deque<std::shared_ptr<const RgbImage>> frames_;
  bool closing_ = false;
  bool failed_ = false;
  std::string failure_;
  std::thread feeder_;
  bool finished_ = false;
};

}  // namespace auvdive::render
