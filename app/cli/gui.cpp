// `quicksand gui [SCENARIO | DIR]`: the live window, or the replay of a run's folder (window.h).
#include <memory>
#include <string>
#include <vector>

#include <iostream>

#include "app/cli/command.h"
#include "app/sim/error.h"
#include "app/gui/window.h"

namespace qs::app {

void addGuiCommand(CLI::App& cli, Action& action) {
  auto opt = std::make_shared<GuiOptions>();
  CLI::App* cmd = cli.add_subcommand(
      "gui", "open the live window: step a scenario, colour, inspect and plot it (F1: keys); "
             "or replay a finished run's folder");
  cmd->add_option("scenario", opt->scenario,
                  "built-in name or scenario file (default: demo), or a run's folder (its replay.qsr)");
  cmd->add_option("--at", opt->replay_at, "replay: open at this simulated time, s (default: the last record)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--set", opt->sets, "override a scenario key, key=value (repeatable)");
  cmd->add_option("--threads", opt->threads,
                  "physics threads (default: all cores but one, so drawing keeps a core)")
      ->check(threadCount());
  cmd->add_option("--size", [opt](const CLI::results_t& r) {
       return std::sscanf(r[0].c_str(), "%dx%d", &opt->width, &opt->height) == 2 &&
              opt->width > 0 && opt->height > 0;
     }, "window size WxH (default 1600x900 or the screen)")->type_name("WxH");
  cmd->add_option("--steps-per-frame", opt->steps_per_frame, "initial speed, steps per frame")
      ->check(wholeNumber(1, 1000000, "steps per frame"));
  cmd->add_flag("--classroom", opt->classroom,
                "classroom preset: large fonts, thick lines, a caption of what is happening");
  cmd->add_option("--record-dir", opt->record_dir,
                  "folder for recorded frames (Ctrl+R), default out/gui/frames");
  cmd->add_option("--record", opt->record,
                  "record from the first frame, as Ctrl+R: the 3-D view (view) or the whole window "
                  "(window); the movie is made when the window closes")
      ->check(CLI::IsMember({"view", "window"}));
  cmd->add_option("--quit-after-frames", opt->quit_after_frames,
                  "close after N frames (for tests)")
      ->check(wholeNumber(1, 1000000000, "frames"));
  cmd->add_option("--quit-at", opt->quit_at,
                  "close once the test (not the packing) has reached this simulated time, s "
                  "(with --screenshot: a picture of that moment on any machine)")
      ->check(CLI::Range(1e-9, 1e6));
  cmd->add_option("--screenshot", opt->screenshot,
                  "write a PNG of the whole window on exit (with --quit-after-frames or --quit-at: "
                  "the last frame)");
#if QS_WITH_GUI
  cmd->callback([&action, opt] { action = [opt] { return runGui(*opt); }; });
#else
  cmd->callback([&action] {
    action = [] {
      std::cerr << "quicksand gui: this build has no window (configured with QS_WITH_RENDER=OFF)\n";
      return kExitFailure;
    };
  });
#endif
}

}  // namespace qs::app
