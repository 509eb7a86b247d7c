// The window under Xvfb: `quicksand gui demo --quit-after-frames 120 --screenshot FILE` opens a
// real GLFW window on a virtual X server, steps the simulation (the simulated time it prints on
// exit has advanced), and writes a screenshot that is not blank and shows the panels: the
// control panel and the plot panel carry text and widgets on the panel colour, the 3-D view
// between them shows the scene, the status line carries text.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <string>

#include <stb_image.h>

namespace {

namespace fs = std::filesystem;

struct Stats {
  double mean[3] = {0, 0, 0};
  double stddev = 0.0;   // over all channels
  double off_bg = 0.0;   // fraction of pixels far from the colour `bg`
};

// Statistics of the rectangle [x0, x1) x [y0, y1) given as fractions of the image.
Stats regionStats(const unsigned char* px, int w, int h, double fx0, double fy0, double fx1,
                  double fy1, const int bg[3]) {
  const int x0 = static_cast<int>(fx0 * w), x1 = static_cast<int>(fx1 * w);
  const int y0 = static_cast<int>(fy0 * h), y1 = static_cast<int>(fy1 * h);
  Stats s;
  double sum = 0.0, sum2 = 0.0;
  long n = 0, off = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      const unsigned char* p = px + 3 * (static_cast<long>(y) * w + x);
      int dist = 0;
      for (int c = 0; c < 3; ++c) {
        s.mean[c] += p[c];
        sum += p[c];
        sum2 += double(p[c]) * p[c];
        dist += std::abs(p[c] - bg[c]);
      }
      off += dist > 60;
      ++n;
    }
  }
  for (double& m : s.mean) m /= n;
  const double mu = sum / (3.0 * n);
  s.stddev = std::sqrt(std::max(0.0, sum2 / (3.0 * n) - mu * mu));
  s.off_bg = static_cast<double>(off) / n;
  return s;
}

std::string runCapture(const std::string& cmd, int& status) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) {
    status = -1;
    return out;
  }
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  status = pclose(p);
  return out;
}

// A window screenshot, loaded as RGB; region() gives the statistics of a rectangle (fractions of
// the image) against the panels' colour, ImGuiCol_WindowBg of app/gui/window.cpp.
struct Screenshot {
  int w = 0, h = 0;
  unsigned char* px = nullptr;
  explicit Screenshot(const fs::path& path) {
    int channels = 0;
    px = stbi_load(path.string().c_str(), &w, &h, &channels, 3);
  }
  ~Screenshot() { stbi_image_free(px); }
  Screenshot(const Screenshot&) = delete;
  Screenshot& operator=(const Screenshot&) = delete;
  Stats region(double fx0, double fy0, double fx1, double fy1) const {
    static const int kPanelBg[3] = {41, 43, 51};
    return regionStats(px, w, h, fx0, fy0, fx1, fy1, kPanelBg);
  }
};

// GTEST_SKIP returns from the test's body only, so the check is a macro.
#define QS_SKIP_WITHOUT_XVFB()                                    \
  if (std::system("command -v xvfb-run >/dev/null 2>&1") != 0)    \
  GTEST_SKIP() << "xvfb-run is not installed (scripts/deps installs xvfb and xauth)"

// `quicksand gui ARGS` in its own folder `dir` (the packed-specimen cache and any output land
// there) on a virtual X server, stderr with stdout.
std::string guiCommand(const fs::path& dir, const std::string& args) {
  fs::create_directories(dir);
  return "cd '" + dir.string() + "' && xvfb-run -a -s '-screen 0 1600x900x24' '" + std::string(QS_BINARY_DIR) +
         "/quicksand' gui " + args + " 2>&1";
}

std::string testSpecimens() { return "--set specimen.cache_dir='" + std::string(QS_BINARY_DIR) + "/test-specimens'"; }

TEST(GuiWindow, OpensStepsAndScreenshotsUnderXvfb) {
  QS_SKIP_WITHOUT_XVFB();
  const fs::path dir = fs::path(QS_BINARY_DIR) / "gui_test";
  const fs::path shot = dir / "gui_window.png";
  fs::remove(shot);
  const std::string cmd = guiCommand(dir, "demo --quit-after-frames 120 --screenshot '" + shot.string() + "'");
  int status = 0;
  const std::string out = runCapture(cmd, status);
  ASSERT_EQ(status, 0) << cmd << "\n" << out;

  // The simulated time advanced.
  std::smatch m;
  ASSERT_TRUE(std::regex_search(out, m, std::regex("(\\d+) frames in .*simulated time ([0-9.eE+-]+) s after (\\d+) steps")))
      << out;
  EXPECT_EQ(std::stol(m[1]), 120);
  EXPECT_GT(std::stod(m[2]), 0.0) << out;
  EXPECT_GT(std::stol(m[3]), 0) << out;

  // The screenshot: the whole window, not blank, with its panels.
  const Screenshot image(shot);
  ASSERT_NE(image.px, nullptr) << "no screenshot at " << shot;
  EXPECT_EQ(image.w, 1600);
  EXPECT_EQ(image.h, 900);
  EXPECT_GT(image.region(0.0, 0.0, 1.0, 1.0).stddev, 10.0) << "blank screenshot";
  // Control panel (left): mostly the panel colour, with text and widgets on it.
  const Stats left = image.region(0.0, 0.05, 0.18, 0.9);
  EXPECT_NEAR(left.mean[2], 70.0, 45.0);
  EXPECT_GT(left.off_bg, 0.03) << "control panel has no widgets";
  EXPECT_GT(left.stddev, 8.0);
  // Plot panel (right): frames, grid, curves and labels.
  const Stats right = image.region(0.72, 0.05, 1.0, 0.9);
  EXPECT_GT(right.off_bg, 0.01) << "plot panel is empty";
  EXPECT_GT(right.stddev, 5.0);
  // 3-D view (middle): the scene, unlike the panels; status line (bottom strip): text.
  EXPECT_GT(image.region(0.35, 0.2, 0.6, 0.8).off_bg, 0.2) << "the 3-D view shows nothing";
  EXPECT_GT(image.region(0.0, 0.965, 0.6, 1.0).off_bg, 0.02) << "no status line";
}

// The classroom preset, closed by --quit-at once the test has reached 2 ms on its clock (from the
// suite's packed demo specimen, or packing it first): the window stepped the test flat out to
// that time, and its screenshot shows the classroom's strip of buttons over the view's top left
// and its four plots on the right.
TEST(GuiWindow, ClassroomPresetQuitsAtATestTime) {
  QS_SKIP_WITHOUT_XVFB();
  const fs::path dir = fs::path(QS_BINARY_DIR) / "gui_test";
  const fs::path shot = dir / "gui_classroom.png";
  fs::remove(shot);
  const std::string cmd = guiCommand(dir, "demo --classroom --quit-at 0.002 " + testSpecimens() +
                                              " --screenshot '" + shot.string() + "'");
  int status = 0;
  const std::string out = runCapture(cmd, status);
  ASSERT_EQ(status, 0) << cmd << "\n" << out;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(out, m, std::regex("simulated time ([0-9.eE+-]+) s after (\\d+) steps"))) << out;
  EXPECT_GE(std::stod(m[1]), 0.002) << out;
  EXPECT_LT(std::stod(m[1]), 0.1) << out;  // it closed near the time asked for

  const Screenshot image(shot);
  ASSERT_NE(image.px, nullptr) << "no screenshot at " << shot;
  // The buttons' strip (ImGui's blue buttons) under the time line at the view's top left.
  const Stats strip = image.region(0.01, 0.08, 0.25, 0.13);
  EXPECT_GT(strip.mean[2], strip.mean[0] + 15.0) << "no Play/Pause strip";
  // The four plots on the right.
  EXPECT_GT(image.region(0.64, 0.05, 1.0, 0.9).off_bg, 0.01) << "plot panel is empty";
}

// A recording of the whole window from the first frame (--record window, as Ctrl+R and the
// checkbox): its frames have even sides whatever the window's size (H.264 takes no odd ones),
// and when the window closes they become a movie when ffmpeg is installed.
TEST(GuiWindow, RecordsEvenSizedFramesAndAMovie) {
  QS_SKIP_WITHOUT_XVFB();
  const fs::path dir = fs::path(QS_BINARY_DIR) / "gui_test";
  const fs::path frames = dir / "recording";
  fs::remove_all(frames);
  fs::remove(dir / "recording.mp4");
  const std::string cmd = guiCommand(dir, "demo --size 801x603 --record window --record-dir '" + frames.string() +
                                              "' --quit-after-frames 40 " + testSpecimens());
  int status = 0;
  const std::string out = runCapture(cmd, status);
  ASSERT_EQ(status, 0) << cmd << "\n" << out;
  int n = 0;
  for (const auto& e : fs::directory_iterator(frames)) {
    if (e.path().extension() != ".png") continue;
    ++n;
    int w = 0, h = 0, channels = 0;
    ASSERT_TRUE(stbi_info(e.path().string().c_str(), &w, &h, &channels)) << e.path();
    EXPECT_EQ(w % 2, 0) << e.path();
    EXPECT_EQ(h % 2, 0) << e.path();
    EXPECT_GE(w, 790) << "the whole window, not the 3-D view alone";
  }
  EXPECT_GT(n, 2) << out;
  if (std::system("command -v ffmpeg >/dev/null 2>&1") == 0) {
    EXPECT_TRUE(fs::exists(dir / "recording.mp4")) << out;
    EXPECT_GT(fs::file_size(dir / "recording.mp4"), 1000u);
  }
}

}  // namespace
