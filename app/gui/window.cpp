#include "app/gui/window.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <thread>

#include "app/gui/glfw_context.h"
#include "app/gui/gl.h"
#include "app/gui/help.h"
#include "app/gui/keys.h"
#include "app/gui/panels.h"
#include "app/gui/state.h"
#include "app/gui/status.h"
#include "app/gui/view.h"
#include "app/io/movie.h"
#include "app/io/png_writer.h"
#include "app/gui/replay_source.h"
#include "app/gui/sim_thread.h"
#include "app/gui/timeline.h"
#include "render/renderer.h"

namespace qs::app {

namespace {

using Clock = std::chrono::steady_clock;

// Fonts: DejaVu Sans when installed (fonts-dejavu-core), else ImGui's built-in font scaled.
// One normal and one large (classroom) face, each rasterised at its size so text stays sharp.
struct Fonts {
  ImFont* normal = nullptr;
  ImFont* large = nullptr;
};

Fonts loadFonts() {
  ImGuiIO& io = ImGui::GetIO();
  Fonts f;
  const char* kPaths[] = {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
                          "/usr/share/fonts/TTF/DejaVuSans.ttf"};
  for (const char* path : kPaths) {
    if (!std::filesystem::exists(path)) continue;
    f.normal = io.Fonts->AddFontFromFileTTF(path, 17.0f);
    f.large = io.Fonts->AddFontFromFileTTF(path, 27.0f);
    if (f.normal && f.large) return f;
  }
  ImFontConfig cfg;
  cfg.SizePixels = 16.0f;
  f.normal = io.Fonts->AddFontDefault(&cfg);
  cfg.SizePixels = 26.0f;
  f.large = io.Fonts->AddFontDefault(&cfg);
  return f;
}

void applyStyle(ImGuiStyle& style, bool classroom) {
  ImGui::StyleColorsDark(&style);
  style.WindowRounding = 0.0f;
  style.FrameRounding = 3.0f;
  style.WindowBorderSize = 0.0f;
  style.Colors[ImGuiCol_WindowBg] = ImVec4(0.16f, 0.17f, 0.20f, 1.0f);
  style.Colors[ImGuiCol_ChildBg] = ImVec4(0.0f, 0.0f, 0.0f, 0.0f);
  if (classroom) style.ScaleAllSizes(1.5f);
}

// Where a frame's time went, summed over the run (printed on exit).
struct FrameTimes {
  double panels = 0.0;   // ImGui layout of panels and plots, s
  double view = 0.0;     // 3-D scene build + render + copy, s
  double draw = 0.0;     // ImGui draw, screenshot and swap, s
  long view_redraws = 0;
};

void printSummary(long frames, double seconds, const Snapshot& s, const FrameTimes& t) {
  const double n = std::max(1L, frames);
  std::printf("quicksand gui: %ld frames in %.2f s (%.1f frames/s); simulated time %.6g s after "
              "%lld steps\n",
              frames, seconds, seconds > 0.0 ? frames / seconds : 0.0, s.sim.state.time,
              static_cast<long long>(s.sim.state.step));
  std::printf("quicksand gui: per frame %.1f ms panels, %.1f ms 3-D view (%ld redraws, %.1f ms "
              "each), %.1f ms drawing and swap\n",
              1e3 * t.panels / n, 1e3 * t.view / n, t.view_redraws,
              t.view_redraws ? 1e3 * t.view / t.view_redraws : 0.0, 1e3 * t.draw / n);
  std::fflush(stdout);
}

// A recording just ended: its frames (record_dir/frame_NNNNN.png, a frame per new snapshot)
// become record_dir.mp4 at 25 frames/s when ffmpeg is on the PATH.
void finishRecording(GuiState& g) {
  std::string dir = g.record_dir;
  while (dir.size() > 1 && dir.back() == '/') dir.pop_back();
  std::string message;
  if (makeMovie(dir, dir + ".mp4", 25.0, &message)) {
    g.message = "recorded " + std::to_string(g.record_index) + " frames: " + dir + ".mp4";
  } else {
    g.message = "recorded " + std::to_string(g.record_index) + " frames in " + dir + " (" + message + ")";
  }
  std::printf("quicksand gui: %s\n", g.message.c_str());
}

// CPU seconds this thread has used (with LP_NUM_THREADS=0 llvmpipe renders on it too).
double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string numbered(const std::string& dir, const char* stem, int digits, int index) {
  char name[64];
  std::snprintf(name, sizeof name, "%s_%0*d.png", stem, digits, index);
  return dir.empty() ? std::string(name) : (std::filesystem::path(dir) / name).string();
}

}  // namespace

int runGui(const GuiOptions& opt) {
  // The physics first: a bad scenario fails before any window opens.
  int threads = opt.threads;
  if (threads <= 0) {
    threads = std::max(1, static_cast<int>(std::thread::hardware_concurrency()) - 1);
  }
  // Mesa's software rasteriser (llvmpipe, where there is no GPU) draws with a thread per core;
  // beside a physics thread on every core but one those workers take the physics' cores from it
  // (the physics runs at a lower priority so that the window answers). Unless the user chose,
  // llvmpipe gets the cores the physics leaves: none on two cores, so it draws on this thread.
  // Measured on two cores, cyclic torsion with one physics thread: 998 steps/s with llvmpipe's
  // two workers, 1404 with none, against 1454 headless (docs/performance.md).
  if (!std::getenv("LP_NUM_THREADS")) {
    const int cores = static_cast<int>(std::thread::hardware_concurrency());
    const int spare = std::max(0, cores - 1 - threads);
    setenv("LP_NUM_THREADS", std::to_string(spare).c_str(), 0);
  }
  // A run's folder replays that run; anything else names a scenario to simulate.
  const std::string replay_dir = replayFolder(opt.scenario);
  std::unique_ptr<SnapshotSource> source;
  ReplaySource* replay = nullptr;
  if (!replay_dir.empty()) {
    auto r = std::make_unique<ReplaySource>(replay_dir, opt.replay_at);
    replay = r.get();
    source = std::move(r);
    if (!replay->problem().empty()) std::cerr << "quicksand gui: " << replay->problem() << "\n";
  } else {
    source = std::make_unique<SimThread>(opt.scenario, opt.sets, threads);
  }
  SnapshotSource& sim = *source;
  if (opt.steps_per_frame > 0) {
    sim.withControls([&](Controls& c) {
      c.flat_out = false;  // slowed on purpose: frame k is k * steps_per_frame steps
      c.steps_per_frame = opt.steps_per_frame;
    });
  }

  int width = opt.width, height = opt.height;
  if (width <= 0 || height <= 0) {
    width = 1600;
    height = 900;
    if (glfwInit()) {
      if (const GLFWvidmode* mode = glfwGetVideoMode(glfwGetPrimaryMonitor())) {
        width = std::min(width, mode->width);
        height = std::min(height, mode->height);
      }
    }
  }
  GlfwContext ctx(width, height, "quicksand — " + (replay ? "replay of " : std::string()) + opt.scenario);
  ctx.makeCurrent();
  ctx.setSwapInterval(0);
  const GuiGl gl = loadGuiGl(ctx);
  render::Renderer renderer(ctx);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini next to the user's files
  const Fonts fonts = loadFonts();
  ImGuiStyle normal_style, classroom_style;
  applyStyle(normal_style, false);
  applyStyle(classroom_style, true);
  ImGui_ImplGlfw_InitForOpenGL(ctx.window(), true);
  ImGui_ImplOpenGL3_Init("#version 330 core");

  GuiState g;
  g.replay = replay;
  g.classroom = opt.classroom;
  g.record_dir = opt.record_dir;
  g.recording = !opt.record.empty();
  g.record_window = opt.record == "window";
  ViewTexture view_tex;
  render::Scene last_scene;
  render::Image image;

  const auto t_start = Clock::now();
  const double cpu_start = threadCpuSeconds();
  auto t_fps = t_start;
  long frames = 0, fps_frames = 0;
  // At most 40 frames/s: above the 30 the window promises, and the rest of a small machine is
  // left to the physics thread.
  const double min_frame_seconds = 1.0 / 40.0;
  FrameTimes times;
  while (!ctx.shouldClose() && !g.quit) {
    const auto t_frame = Clock::now();
    glfwPollEvents();
    sim.requestFrame();
    if (sim.takeSnapshot(g.snap)) {
      g.have_snap = true;
      if (replay) {
        showRecord(g, *replay);
      } else {
        appendSample(g.history, g.snap);
      }
      g.view_dirty = true;
      if (!g.editing) g.edit = g.snap.sim.live;
    }

    const auto t_panels = Clock::now();
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::GetStyle() = g.classroom ? classroom_style : normal_style;
    ImGui::NewFrame();
    ImGui::PushFont(g.classroom ? fonts.large : fonts.normal);
    handleKeys(g, sim);
    const Controls controls = sim.peekControls();
    const float status_h = drawStatusBar(g, controls.playing,
                                         controls.flat_out && !g.replay ? 0 : controls.steps_per_frame);
    const GuiLayout layout = computeLayout(status_h, g.classroom);
    if (!g.classroom) drawControlPanel(g, sim, layout);
    drawPlotPanel(g, layout);

    // The 3-D view: the texture of the last drawing, as an image between the panels.
    const ImVec2 fb_scale = io.DisplayFramebufferScale;
    const int vw = std::max(16, static_cast<int>(layout.view_size.x * fb_scale.x));
    const int vh = std::max(16, static_cast<int>(layout.view_size.y * fb_scale.y));
    ImGui::SetNextWindowPos(layout.view_pos);
    ImGui::SetNextWindowSize(layout.view_size);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
    ImGui::Begin("##view", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoBackground | ImGuiWindowFlags_NoMove |
                     ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus |
                     ImGuiWindowFlags_NoScrollWithMouse);
    if (view_tex.id != 0) {
      const float u1 = static_cast<float>(view_tex.used_w) / view_tex.width;
      const float v1 = static_cast<float>(view_tex.used_h) / view_tex.height;
      ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(view_tex.id)),
                   layout.view_size, ImVec2(0.0f, v1), ImVec2(u1, 0.0f));
    } else {
      ImGui::InvisibleButton("##noview", layout.view_size);
    }
    handleViewMouse(g, sim, layout.view_pos, layout.view_size, last_scene);
    ImGui::End();
    ImGui::PopStyleVar();
    drawInspector(g, layout);
    if (g.classroom) drawClassroomStrip(g, sim, layout);
    // The caption along the view's bottom, clear of the renderer's time line and colour bar.
    drawCaption(g, layout.view_pos.x, layout.view_pos.x + layout.view_size.x,
                layout.view_pos.y + layout.view_size.y - 0.8f * ImGui::GetFontSize());
    drawHelp(g.show_help);
    ImGui::PopFont();
    ImGui::Render();
    times.panels += since(t_panels);

    // Redraw the 3-D view only when the snapshot or the view changed (llvmpipe is spared).
    const auto t_view = Clock::now();
    if (g.have_snap && (g.view_dirty || view_tex.used_w != vw || view_tex.used_h != vh)) {
      ++times.view_redraws;
      last_scene = buildViewScene(g, vw, vh);
      renderer.render(last_scene, vw, vh);
      if (g.recording && !g.record_window && g.snap.serial != g.recorded_serial) {
        renderer.readPixels(image);
        render::cropToEvenSize(image);  // so that the frames encode as H.264
        std::filesystem::create_directories(g.record_dir);
        writePng(numbered(g.record_dir, "frame", 5, g.record_index++), image);
        g.recorded_serial = g.snap.serial;
      }
      copyViewToTexture(gl, view_tex, vw, vh);
      g.view_dirty = false;
    }
    times.view += since(t_view);
    const auto t_draw = Clock::now();

    // The window: ImGui over a cleared back buffer.
    const int fbw = ctx.width(), fbh = ctx.height();
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    gl.Viewport(0, 0, fbw, fbh);
    // The panels' background (they draw none themselves).
    const ImVec4 bg = normal_style.Colors[ImGuiCol_WindowBg];
    gl.ClearColor(bg.x, bg.y, bg.z, 1.0f);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    ++frames;
    ++fps_frames;
    const bool test_reached = opt.quit_at > 0.0 && g.have_snap && g.snap.sim.control.phase != Phase::kPacking &&
                              g.snap.sim.state.time >= opt.quit_at;
    const bool last = (opt.quit_after_frames > 0 && frames >= opt.quit_after_frames) || test_reached;
    if (g.recording && g.record_window && g.have_snap && g.snap.serial != g.recorded_serial) {
      readBackBuffer(gl, fbw, fbh, image);
      render::cropToEvenSize(image);
      std::filesystem::create_directories(g.record_dir);
      writePng(numbered(g.record_dir, "frame", 5, g.record_index++), image);
      g.recorded_serial = g.snap.serial;
    }
    if (g.was_recording && (!g.recording || last)) finishRecording(g);
    g.was_recording = g.recording;
    if (g.screenshot_requested || (last && !opt.screenshot.empty())) {
      readBackBuffer(gl, fbw, fbh, image);
      std::string path;
      if (last && !opt.screenshot.empty()) {
        path = opt.screenshot;
      } else {
        path = numbered("", "screenshot", 6, g.screenshot_index++);
        g.message = "wrote " + path;
      }
      try {
        writePng(path, image);
      } catch (const std::exception& e) {
        g.message = e.what();
      }
      g.screenshot_requested = false;
    }
    ctx.endFrame();
    times.draw += since(t_draw);
    if (last) break;

    const double fps_window = std::chrono::duration<double>(Clock::now() - t_fps).count();
    if (fps_window >= 0.5) {
      g.fps = fps_frames / fps_window;
      fps_frames = 0;
      t_fps = Clock::now();
    }
    const double spent = std::chrono::duration<double>(Clock::now() - t_frame).count();
    if (spent < min_frame_seconds) {
      std::this_thread::sleep_for(std::chrono::duration<double>(min_frame_seconds - spent));
    }
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - t_start).count();
  // The newest state the physics reached (the window may not have taken the last publish).
  sim.takeSnapshot(g.snap);
  printSummary(frames, seconds, g.snap, times);
  const double cpu = threadCpuSeconds() - cpu_start;
  std::printf("quicksand gui: render thread CPU %.1f ms per frame (%.0f frames/s on a free core)\n",
              1e3 * cpu / std::max(1L, frames), cpu > 0.0 ? frames / cpu : 0.0);

  freeViewTexture(gl, view_tex);
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  return 0;
}

}  // namespace qs::app
