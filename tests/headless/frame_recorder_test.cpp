// A short headless recording: a sphere falls under gravity (core::advance); the recorder writes
// the requested number of frames of the requested size, frame k after k * steps-per-frame steps,
// and the first and last frames differ.
#include <gtest/gtest.h>

#include <filesystem>

#include "app/headless/frame_recorder.h"
#include "core/particles.h"
#include "core/step.h"

#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#include <stb/stb_image.h>

namespace qs::app {
namespace {

TEST(FrameRecorder, StepsPerFrame) {
  EXPECT_EQ(FrameRecorder::stepsPerFrame(1e-5, 25.0), 4000);
  EXPECT_EQ(FrameRecorder::stepsPerFrame(1e-3, 3000.0), 1);  // never zero
  EXPECT_EQ(FrameRecorder::stepsPerFrame(2e-4, 60.0), 83);
}

TEST(FrameRecorder, FallingSphereWritesFramesThatChange) {
  core::Model model;
  model.domain.lo = core::Vec3(0, 0, 0);
  model.domain.hi = core::Vec3(0.1, 0.1, 0.2);
  model.dt = 1e-4;
  model.n_threads = 1;  // two particles: threads would only wait on each other
  core::State state;
  core::addParticle(state, core::Vec3(0.05, 0.05, 0.15), 0.01, 2650.0);
  // A second one held in place (base plate), so that speeds spread from the first step on.
  model.boundary.fixed[static_cast<int>(core::ElementType::kBasePlate)] = true;
  core::addParticle(state, core::Vec3(0.02, 0.05, 0.02), 0.01, 2650.0,
                    core::ElementType::kBasePlate);
  core::prepareState(state, model.walls.size());
  core::Workspace ws;

  const std::string dir =
      (std::filesystem::path(QS_BINARY_DIR) / "test_frames_falling_sphere").string();
  std::filesystem::remove_all(dir);
  FrameOptions fo;
  fo.dir = dir;
  fo.width = 96;
  fo.height = 64;
  fo.fps = 50.0;  // 200 steps per frame at dt = 1e-4
  fo.scene.color_by = ColorBy::kSpeed;
  fo.scene.view = render::ViewPreset::kY;
  FrameRecorder rec(fo, model, state);
  ASSERT_EQ(rec.stepsPerFrame(), 200);
  recordFrames(model, state, ws, rec, 6);
  EXPECT_EQ(rec.framesWritten(), 6);
  EXPECT_EQ(state.step, 5 * 200);  // frame 5 is the state after 5 * 200 steps

  int count = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) count += e.path().extension() == ".png";
  EXPECT_EQ(count, 6);
  std::vector<unsigned char> first, last;
  for (int k : {0, 5}) {
    int w = 0, h = 0, c = 0;
    unsigned char* px = stbi_load(rec.framePath(k).c_str(), &w, &h, &c, 3);
    ASSERT_NE(px, nullptr) << rec.framePath(k);
    EXPECT_EQ(w, 96);
    EXPECT_EQ(h, 64);
    (k == 0 ? first : last).assign(px, px + w * h * 3);
    stbi_image_free(px);
  }
  std::size_t differ = 0;
  for (std::size_t i = 0; i < first.size(); ++i) differ += first[i] != last[i];
  EXPECT_GT(differ, 50u);  // the sphere fell ~0.12 m: it moved in the picture
  // The speed range was fixed at the first frame with a spread and kept.
  EXPECT_FALSE(rec.sceneOptions().auto_range);
}

TEST(FrameRecorder, MovieWhenFfmpegIsThere) {
  if (!ffmpegAvailable()) GTEST_SKIP() << "no ffmpeg on the PATH";
  core::Model model;
  model.dt = 1e-3;
  core::State state;
  core::addParticle(state, core::Vec3(0.5, 0.5, 0.8), 0.05, 2650.0);
  core::prepareState(state, 0);
  core::Workspace ws;
  const std::string dir = (std::filesystem::path(QS_BINARY_DIR) / "test_frames_movie").string();
  std::filesystem::remove_all(dir);
  FrameOptions fo;
  fo.dir = dir + "/frames";
  fo.width = 64;
  fo.height = 48;
  fo.fps = 100.0;
  FrameRecorder rec(fo, model, state);
  recordFrames(model, state, ws, rec, 4);
  std::string msg;
  ASSERT_TRUE(makeMovie(fo.dir, dir + "/movie.mp4", 25.0, &msg)) << msg;
  EXPECT_GT(std::filesystem::file_size(dir + "/movie.mp4"), 100u);
}

}  // namespace
}  // namespace qs::app
