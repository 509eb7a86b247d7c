// Movies from numbered frames: ffmpeg (from Debian) encodes DIR/frame_%05d.png as H.264, for the
// headless films and the window's recordings alike. The movie is written whole (a temporary file,
// then renamed).
#pragma once

#include <string>

namespace qs::app {

// True when an `ffmpeg` executable is on the PATH.
bool ffmpegAvailable();

// Encodes frames_dir/frame_%05d.png into `movie_path` (H.264, yuv420p, even size) at
// `video_fps` frames per second of video. Returns false with a reason in `message` when ffmpeg
// is missing or fails.
bool makeMovie(const std::string& frames_dir, const std::string& movie_path, double video_fps,
               std::string* message = nullptr);

}  // namespace qs::app
