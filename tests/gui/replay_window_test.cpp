// The window replaying a finished run: `quicksand gui DIR` opens a demo run's folder under Xvfb,
// by default at its last record, with `--at 0` at its first; the two screenshots differ in the
// 3-D view (the grains have moved and the pressure has risen) and in the plots (drawn up to the
// record's time), and the printed simulated time is the record's. A folder without replay.qsr
// and a damaged replay.qsr are refused with exit code 2, naming the file, before any window.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include <sys/wait.h>

#include <stb_image.h>

namespace {

namespace fs = std::filesystem;

std::string quicksand() { return std::string(QS_BINARY_DIR) + "/quicksand"; }

std::string runCapture(const std::string& cmd, int& status) {
  std::string out;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p) {
    status = -1;
    return out;
  }
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  const int rc = pclose(p);
  status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  return out;
}

struct Image {
  int w = 0, h = 0;
  std::vector<unsigned char> px;  // RGB
};

Image load(const fs::path& path) {
  Image im;
  int channels = 0;
  unsigned char* p = stbi_load(path.string().c_str(), &im.w, &im.h, &channels, 3);
  if (p) {
    im.px.assign(p, p + 3L * im.w * im.h);
    stbi_image_free(p);
  }
  return im;
}

// Mean absolute difference per channel over the rectangle given as fractions of the images.
double meanDifference(const Image& a, const Image& b, double fx0, double fy0, double fx1, double fy1) {
  const int x0 = static_cast<int>(fx0 * a.w), x1 = static_cast<int>(fx1 * a.w);
  const int y0 = static_cast<int>(fy0 * a.h), y1 = static_cast<int>(fy1 * a.h);
  double sum = 0.0;
  long n = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      for (int c = 0; c < 3; ++c) {
        const long i = 3L * (static_cast<long>(y) * a.w + x) + c;
        sum += std::abs(static_cast<int>(a.px[i]) - static_cast<int>(b.px[i]));
        ++n;
      }
    }
  }
  return n ? sum / n : 0.0;
}

// `quicksand gui 'PATH'` (built by appending: GCC 12 warns, wrongly, of an overlap in
// "literal" + std::string chains here).
std::string guiCommand(const fs::path& path) {
  std::string cmd = "'";
  cmd += quicksand();
  cmd += "' gui '";
  cmd += path.string();
  cmd += "'";
  return cmd;
}

// A demo run's folder `dir`/run (fresh) to `until` seconds; the run's exit status, its log in `log`.
int makeRun(const fs::path& dir, const std::string& until, std::string& log) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string cmd = "cd '" + dir.string() + "' && '" + quicksand() + "' run demo --out run --until " + until +
                          " --set specimen.cache_dir='" + (fs::path(QS_BINARY_DIR) / "test-specimens").string() + "'";
  int status = 0;
  log = runCapture(cmd, status);
  return status;
}

TEST(ReplayWindow, OpensARunAtItsLastRecordAndItsFirst) {
  if (std::system("command -v xvfb-run >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "xvfb-run is not installed (scripts/deps installs xvfb and xauth)";
  }
  // Into the loading, where the pressure rises and the grains move.
  const fs::path dir = fs::path(QS_BINARY_DIR) / "gui_test" / "replay-open";
  std::string log;
  ASSERT_EQ(makeRun(dir, "0.12", log), 0) << log;
  const auto shoot = [&](const std::string& extra, const fs::path& shot, std::string& out) {
    fs::remove(shot);
    const std::string cmd = "cd '" + dir.string() + "' && xvfb-run -a -s '-screen 0 1600x900x24' '" +
                            quicksand() + "' gui run --size 1600x900 --quit-after-frames 8 --screenshot '" +
                            shot.string() + "'" + extra;
    int status = 0;
    out = runCapture(cmd, status);
    return status;
  };
  std::string last_out, first_out;
  ASSERT_EQ(shoot("", dir / "last.png", last_out), 0) << last_out;
  ASSERT_EQ(shoot(" --at 0", dir / "first.png", first_out), 0) << first_out;
  // The simulated time printed on exit is the record shown: the run's end, then its start.
  std::smatch m;
  ASSERT_TRUE(std::regex_search(last_out, m, std::regex("simulated time ([0-9.eE+-]+) s"))) << last_out;
  EXPECT_NEAR(std::stod(m[1]), 0.12, 1e-6) << last_out;
  ASSERT_TRUE(std::regex_search(first_out, m, std::regex("simulated time ([0-9.eE+-]+) s"))) << first_out;
  EXPECT_EQ(std::stod(m[1]), 0.0) << first_out;

  const Image last = load(dir / "last.png"), first = load(dir / "first.png");
  ASSERT_EQ(last.w, 1600);
  ASSERT_EQ(last.h, 900);
  ASSERT_EQ(first.w, last.w);
  ASSERT_EQ(first.h, last.h);
  // The 3-D view (between the panels) and the plot panel (right) both changed.
  EXPECT_GT(meanDifference(first, last, 0.3, 0.1, 0.65, 0.9), 1.0) << "the view shows the same state";
  EXPECT_GT(meanDifference(first, last, 0.72, 0.05, 1.0, 0.9), 1.0) << "the plots are the same";
}

TEST(ReplayWindow, RefusesAFolderWithoutAReplayAndADamagedOne) {
  const fs::path dir = fs::path(QS_BINARY_DIR) / "gui_test" / "replay-refuse";
  std::string log;
  ASSERT_EQ(makeRun(dir, "0.002", log), 0) << log;
  const fs::path empty = dir / "empty";
  fs::create_directories(empty);
  int status = 0;
  std::string out = runCapture(guiCommand(empty), status);
  EXPECT_EQ(status, 2) << out;
  EXPECT_NE(out.find((empty / "replay.qsr").string()), std::string::npos) << out;

  const fs::path damaged = dir / "damaged";
  fs::remove_all(damaged);
  fs::copy(dir / "run", damaged, fs::copy_options::recursive);
  const fs::path file = damaged / "replay.qsr";
  {
    std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(12);
    f.put('\x7f');  // inside the header's length: no longer a whole header
  }
  out = runCapture(guiCommand(damaged), status);
  EXPECT_EQ(status, 2) << out;
  EXPECT_NE(out.find(file.string()), std::string::npos) << out;

  std::ofstream(file, std::ios::trunc) << "not a replay\n";
  out = runCapture(guiCommand(file), status);
  EXPECT_EQ(status, 2) << out;
  EXPECT_NE(out.find("not a quicksand replay file"), std::string::npos) << out;
}

}  // namespace
