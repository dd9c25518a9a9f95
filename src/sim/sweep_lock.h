// The lock of a sweep results directory: one writer at a time.
//
// Two sweeps writing one --out directory (the same shard twice, two shards
// resuming one directory, a merge into a directory a sweep is writing)
// would lose or repeat runs. The writer holds an flock(2) on DIR/sweep.lock
// for as long as it writes, and writes into the file who it is (pid, host,
// command line, start time), so that a second writer is refused with the
// holder's name. The lock goes with the process (also when it is killed);
// the file stays and is reused.
#pragma once

#include <string>

namespace auvdive {

class SweepDirectoryLock {
 public:
  // Creates dir if needed and takes its lock. Throws ScenarioError naming
  // the directory and the holder when another process holds it, and
  // OutputError when the lock file cannot be made.
  explicit SweepDirectoryLock(const std::string& dir);
  ~SweepDirectoryLock();
  SweepDirectoryLock(const SweepDirectoryLock&) = delete;
  SweepDirectoryLock& operator=(const SweepDirectoryLock&) = delete;

  // The lock file, DIR/sweep.lock.
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace auvdive
