// `quicksand run`'s options: parsed by CLI11 into RunOptions, apart from the run loop (run.cpp).
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace qs::app {

struct RunOptions {
  std::string scenario;
  std::string out;
  std::vector<std::string> sets;
  double until = -1.0;
  int threads = -1;
  bool vtk = false;
  bool resume = false;
  bool replay = true;        // DIR/replay.qsr (--no-replay: none)
  bool frames = false;       // --frames: PNG frames through OSMesa
  double fps = 25.0;         // the film's frames per second of playback
  double speed = 0.0;        // simulated seconds a film second shows (0: from the duration)
  double duration = 0.0;     // the film's length, s (0: kFilmSeconds unless --speed)
  std::string size = "1280x720";
  std::string color_by = "pressure";
  std::string view = "iso";
  std::string layout;        // --layout auto|view|plots (empty: auto)
  bool section = false;      // --section: the vertical section of seed Fig. 11
  bool force_network = false;  // --force-network: the contact-force network over small grains
  std::string range;         // --range LO:HI, the fixed colour range
  bool movie = false;
  int realisations = 0;      // --realisations N: N specimen seeds side by side (0: one run)
  int jobs = 0;              // with --realisations: runs at a time (0: one per core)
};

// Adds run's options to its subcommand, writing into `opt`.
void addRunOptions(CLI::App* cmd, RunOptions& opt);

}  // namespace qs::app
