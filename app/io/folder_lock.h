// One run per output folder: a run holds an advisory lock (flock) on DIR/.lock while it writes
// there, so a second run into the same folder is refused instead of interleaving its history
// rows with the first's. The kernel drops the lock when the holder exits, however it exits
// (kill -9 included), so a stale lock file never blocks a later run.
#pragma once

#include <string>

namespace qs::app {

class FolderLock {
 public:
  // Throws InputError naming the folder and the holder's pid when another process holds it.
  explicit FolderLock(const std::string& dir);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace qs::app
