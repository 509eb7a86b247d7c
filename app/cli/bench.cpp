#include <iostream>
#include <memory>

#include "bench/bed_bench.h"
#include "app/cli/command.h"
#ifdef QS_WITH_RENDER
#include "bench/render_bench.h"
#endif

namespace qs::app {

void addBenchCommand(CLI::App& cli, Action& action) {
  auto opt = std::make_shared<BedBenchOptions>();
  CLI::App* cmd = cli.add_subcommand(
      "bench", "measure the step's throughput on a settled bed (LAMMPS data file)");
  cmd->add_option("--bed", opt->bed, "LAMMPS/LIGGGHTS data file of the bed (required unless --render)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--threads", opt->threads, "worker threads (0: all cores)")
      ->check(threadCount());
  cmd->add_option("--steps", opt->steps, "timed steps")->check(wholeNumber(1, 1000000000, "timed steps"));
  cmd->add_option("--warmup", opt->warmup, "untimed steps before timing")
      ->check(wholeNumber(0, 1000000000, "untimed steps"));
  // --fluid on: add the pore-water stages (cells two mean diameters wide, real water).
  auto fluid = std::make_shared<std::string>("off");
  cmd->add_option("--fluid", *fluid,
                  "pore water on, off (default), or compare (the bed dry and with water side by "
                  "side, alternately every 100 timed steps)")
      ->check(CLI::IsMember({"on", "off", "compare"}));
  cmd->add_option("--near", opt->near,
                  "the pair pass's near list: tuned (default), always, never, or compare "
                  "(alternately without and with it, every 100 timed steps)")
      ->check(CLI::IsMember({"tuned", "always", "never", "compare"}));
  auto balance = std::make_shared<std::string>("on");
  cmd->add_option("--balance", *balance,
                  "under mpirun: on (default) cuts the bricks again after the warm-up for the "
                  "ranks' speeds over it, as a run does; off keeps equal grain counts")
      ->check(CLI::IsMember({"on", "off"}));
#ifdef QS_WITH_RENDER
  // --render: frames/s of the headless renderer instead (app/render_bench.h).
  auto render = std::make_shared<RenderBenchOptions>();
  auto render_on = std::make_shared<bool>(false);
  auto size = std::make_shared<std::string>("1280x720");
  cmd->add_flag("--render", *render_on, "measure the headless renderer's frames/s instead");
  cmd->add_option("--size", *size, "render size WxH (with --render)");
  cmd->add_option("--particles", render->particles,
                  "sphere counts (with --render; default 10000 100000)")
      ->check(wholeNumber(1, 100000000, "a sphere count"));
  cmd->add_option("--screenshot", render->screenshot,
                  "write the last frame of the first count as PNG (with --render)");
#endif
  // The bed's bench from its options (with or without the renderer's bench beside it).
  const auto bedBench = [opt, fluid, balance, &action] {
    if (opt->bed.empty()) throw CLI::RequiredError("--bed");
    opt->fluid = *fluid != "off";
    opt->fluid_compare = *fluid == "compare";
    opt->balance = *balance == "on";
    if (opt->fluid_compare && opt->near == "compare") {
      throw CLI::ValidationError("--fluid compare", "compares one thing at a time: not with --near compare");
    }
    action = [opt] { return runBedBench(*opt, std::cout); };
  };
#ifdef QS_WITH_RENDER
  cmd->callback([bedBench, render, render_on, size, &action] {
    if (*render_on) {
      if (!parseSize(*size, render->width, render->height)) {
        throw CLI::ValidationError("--size", "expected WxH, e.g. 1280x720, got " + *size);
      }
      action = [render] { return runRenderBench(*render, std::cout); };
      return;
    }
    bedBench();
  });
#else
  cmd->callback(bedBench);
#endif
}

}  // namespace qs::app
