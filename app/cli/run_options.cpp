#include "app/cli/run_options.h"

#include "app/cli/command.h"
#if QS_WITH_RENDER
#include "app/view/quantity.h"
#endif

#include <algorithm>
#include <cmath>
#include <string>
#include <thread>

namespace qs::app {

// A finite number in (0, 1e6], refused naming the text and what it should be (CLI11's own
// PositiveNumber prints the largest double in full).
CLI::Validator positiveUpTo1e6(const std::string& what, const std::string& name) {
  return CLI::Validator(
      [what](std::string& text) -> std::string {
        double t = 0.0;
        if (!CLI::detail::lexical_cast(text, t) || !std::isfinite(t) || !(t > 0.0) || t > 1e6) {
          return "'" + text + "': expected " + what + ", greater than 0 and at most 1e6";
        }
        return {};
      },
      name + " in (0, 1e6]");
}

CLI::Validator wholeNumber(long long lo, long long hi, const std::string& what) {
  return CLI::Validator(
      [lo, hi, what](std::string& text) -> std::string {
        long long n = 0;
        if (text.empty() || !CLI::detail::lexical_cast(text, n) || n < lo || n > hi) {
          return "'" + text + "': expected " + what + ", a whole number from " + std::to_string(lo) + " to " +
                 std::to_string(hi);
        }
        return {};
      },
      std::to_string(lo) + ".." + std::to_string(hi));
}

CLI::Validator simulatedTime() { return positiveUpTo1e6("a simulated time in seconds", "SECONDS"); }

CLI::Validator threadCount() {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return CLI::Validator(
      [cores](std::string& text) -> std::string {
        int n = -1;
        if (text.empty() || !CLI::detail::lexical_cast(text, n) || n < 0 || n > cores) {
          return "'" + text + "': expected 0 (all cores) or a thread count from 1 to " +
                 std::to_string(cores) + " (this machine's cores; more only slows the run)";
        }
        return {};
      },
      "0.." + std::to_string(cores));
}

void addRunOptions(CLI::App* cmd, RunOptions& opt) {
  cmd->add_option("scenario", opt.scenario, "built-in name (see `quicksand scenarios`) or path")
      ->required();
  cmd->add_option("--out", opt.out, "output folder (default out/<scenario name>)");
  cmd->add_option("--set", opt.sets,
                  "override a key: --set water.bulk_modulus=2.2e9 (repeatable)");
  cmd->add_option("--until", opt.until,
                  "end the test at this simulated time, s (the packing, when it runs first, "
                  "always completes)")
      ->check(simulatedTime());
  cmd->add_option("--threads", opt.threads, "worker threads (0 = all cores)")
      ->check(threadCount());
  cmd->add_flag("--vtk", opt.vtk, "write a ParaView series (particles .vtp, cells .vti, .pvd)");
  cmd->add_flag("--resume", opt.resume, "continue from DIR/checkpoint.qs");
  cmd->add_flag("!--no-replay", opt.replay, "do not write DIR/replay.qsr (what `quicksand gui DIR` opens)");
  cmd->add_flag("--frames", opt.frames,
                "write PNG frames DIR/frames/frame_NNNNN.png (OSMesa) during the test");
  cmd->add_option("--fps", opt.fps, "with --frames: the film's frames per second of playback (default 25)")
      ->check(positiveUpTo1e6("frames per second of film", "FPS"));
  cmd->add_option("--duration", opt.duration,
                  "with --frames: the film's length in seconds, the run's span spread over it (default 10)")
      ->check(positiveUpTo1e6("the film's length in seconds", "SECONDS"));
  cmd->add_option("--speed", opt.speed,
                  "with --frames: simulated seconds a film second shows (instead of --duration)")
      ->check(positiveUpTo1e6("simulated seconds per film second", "SECONDS"));
  cmd->add_option("--size", opt.size, "frame size WIDTHxHEIGHT (default 1280x720)");
#if QS_WITH_RENDER
  cmd->add_option("--color-by", opt.color_by,
                  "with --frames: " + quantityNames() + " (default pressure)");
#else
  cmd->add_option("--color-by", opt.color_by, "with --frames (not in this build)");
#endif
  cmd->add_option("--view", opt.view, "iso, x, y or z (default iso)");
  cmd->add_option("--range", opt.range,
                  "with --frames: the colour range: LO:HI, auto (each frame its own) or auto-run (over "
                  "the whole run: the filmed part runs twice); default the test's physical range (the "
                  "pressure +- the stress the water carries, r_u 0:1, the effective stress 0:sigma'_v), "
                  "else the first frame's, kept for the series");
  cmd->add_option("--layout", opt.layout,
                  "with --frames: plots (the 3-D view with a caption, its colour bar and scale bar, and the "
                  "procedure's four time-history plots), view (the 3-D view alone) or auto (plots from 960 "
                  "pixels wide; the default)");
  cmd->add_flag("--section", opt.section,
                "with --frames: the vertical section of seed Fig. 11 (cells cut by the mid y "
                "plane, the strip's elements small with displacement vectors, looking along y)");
  cmd->add_flag("--force-network", opt.force_network,
                "with --frames: the contact-force network, a band per touching pair as wide as "
                "its force, over grains drawn small");
  cmd->add_flag("--movie", opt.movie,
                "with --frames: also DIR/movie.mp4 when ffmpeg is on the PATH");
  cmd->add_option("--realisations", opt.realisations,
                  "run N specimen seeds (specimen.seed, +1, ...) side by side, one thread each, "
                  "into DIR/seed_<s>/, and write the statistics of what the procedure reports "
                  "to DIR/ensemble.md and DIR/ensemble.csv")
      ->check(wholeNumber(1, 10000, "the number of realisations"));
  cmd->add_option("--jobs", opt.jobs, "with --realisations: runs at a time (default: one per core)")
      ->check(wholeNumber(0, 1024, "runs at a time (0: one per core)"));
}

}  // namespace qs::app
