#include "app/io/movie.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace qs::app {

bool ffmpegAvailable() { return std::system("command -v ffmpeg >/dev/null 2>&1") == 0; }

namespace {
// Single-quoted for /bin/sh.
std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
}  // namespace

bool makeMovie(const std::string& frames_dir, const std::string& movie_path, double video_fps,
               std::string* message) {
  if (!ffmpegAvailable()) {
    if (message) *message = "ffmpeg is not on the PATH; frames are in " + frames_dir;
    return false;
  }
  const std::string tmp = movie_path + ".tmp.mp4";
  std::ostringstream cmd;
  cmd << "ffmpeg -y -loglevel error -framerate " << video_fps << " -i "
      << shellQuote((std::filesystem::path(frames_dir) / "frame_%05d.png").string())
      << " -c:v libx264 -pix_fmt yuv420p -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' "
      << shellQuote(tmp);
  if (std::system(cmd.str().c_str()) != 0) {
    std::remove(tmp.c_str());
    if (message) *message = "ffmpeg failed: " + cmd.str();
    return false;
  }
  std::error_code ec;
  std::filesystem::rename(tmp, movie_path, ec);
  if (ec) {
    if (message) *message = "could not rename " + tmp + ": " + ec.message();
    return false;
  }
  if (message) *message = "wrote " + movie_path;
  return true;
}

}  // namespace qs::app
