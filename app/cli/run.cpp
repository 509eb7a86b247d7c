// `quicksand run SCENARIO [--out DIR] [--set key=value]... [--until SECONDS] [--threads N]
// [--vtk] [--resume]`: the headless runner. It drives the same advanceSimulation as the window
// and writes DIR/scenario.toml (resolved), DIR/history.csv, DIR/checkpoint.qs every
// time.checkpoint_steps steps (write-then-rename), DIR/packing.csv when the packing ran first,
// DIR/strip.csv for sand boiling and, with --vtk, the ParaView series.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/io/atomic_file.h"
#include "app/io/checkpoint.h"
#include "app/io/history_csv.h"
#include "app/io/scenario_file.h"
#include "app/io/specimen_cache.h"
#include "app/cli/command.h"
#include "app/sim/error.h"
#include "app/sim/history.h"
#include "app/cli/progress.h"
#include "app/sim/simulation.h"
#if QS_HAVE_VTK
#include "app/io/vtk_writer.h"
#endif
#include "core/stage.h"
#if QS_WITH_RENDER
#include "app/headless/frame_recorder.h"
#include "render/camera.h"
#endif

namespace qs::app {

namespace {

struct RunOptions {
  std::string scenario;
  std::string out;
  std::vector<std::string> sets;
  double until = -1.0;
  int threads = -1;
  bool vtk = false;
  bool resume = false;
  bool frames = false;       // --frames: PNG frames through OSMesa
  double fps = 25.0;         // frames per simulated second
  std::string size = "1280x720";
  std::string color_by = "pressure";
  std::string view = "iso";
  bool section = false;      // --section: the vertical section of seed Fig. 11
  std::string range;         // --range LO:HI, the fixed colour range
  bool movie = false;
};

// Sand boiling: the displacement of every strip element at each output row.
void appendStrip(const Simulation& sim, const std::string& path, bool header) {
  const Controller& c = sim.control;
  if (c.strip.empty()) return;
  std::ofstream out(path, header ? std::ios::trunc : std::ios::app);
  if (header) out << "time,element,x0,y0,z0,dx,dy,dz\n";
  char buf[256];
  for (std::size_t k = 0; k < c.strip.size(); ++k) {
    const core::Vec3 d = sim.state.travel[c.strip[k]] - c.strip_travel0[k];
    const core::Vec3& x0 = c.strip_x0[k];
    std::snprintf(buf, sizeof buf, "%.10g,%u,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n", sim.state.time, c.strip[k],
                  x0.x(), x0.y(), x0.z(), d.x(), d.y(), d.z());
    out << buf;
  }
}

int runScenario(const RunOptions& opt) {
  std::vector<std::string> sets = opt.sets;
  if (opt.threads >= 0) sets.push_back("time.threads=" + std::to_string(opt.threads));
  Scenario scenario = readScenario(opt.scenario, sets);
  if (opt.until > 0.0) scenario.end_time = opt.until;
  const std::string dir = opt.out.empty() ? "out/" + scenario.name : opt.out;
  std::filesystem::create_directories(dir);
  const std::string ckpt = dir + "/checkpoint.qs";
  if (opt.resume && !std::filesystem::exists(ckpt)) {
    throw InputError(ckpt + ": no checkpoint to resume from (expected the DIR of an earlier run)");
  }

  Simulation sim = openSimulation(scenario);
  writeFileAtomically(dir + "/scenario.toml", resolvedToml(sim.scenario));
  if (opt.resume) readCheckpoint(sim, ckpt);
  std::cerr << "quicksand run " << scenario.name << ": " << sim.state.size() << " elements, dt "
            << scenario.dt << " s, end " << scenario.end_time << " s, output in " << dir << "/"
            << (opt.resume ? " (resumed at t = " + std::to_string(sim.state.time) + " s)" : "") << "\n";
  for (const std::string& line : sim.log) std::cerr << "  " << line << "\n";
  std::size_t logged = sim.log.size();

  HistoryFile history(dir + "/history.csv", sim.history);
  const std::string strip_csv = dir + "/strip.csv";
  bool strip_header = !opt.resume || !std::filesystem::exists(strip_csv);
#if QS_HAVE_VTK
  std::unique_ptr<VtkSeries> vtk;
  if (opt.vtk) vtk = std::make_unique<VtkSeries>(dir, opt.resume ? sim.state.time : -1.0);
#else
  if (opt.vtk) throw InputError("--vtk: this build has no VTK (QS_WITH_VTK=OFF)");
#endif
  const auto steps_of = [&](double t) {
    return std::max<std::int64_t>(1, static_cast<std::int64_t>(std::llround(t / scenario.dt)));
  };
  const std::int64_t ckpt_steps = scenario.checkpoint_steps;
  const std::int64_t vtk_steps = steps_of(scenario.vtk_interval);
  const std::int64_t out_steps = steps_of(scenario.output_interval);

#if QS_WITH_RENDER
  FrameOptions fo;
  std::unique_ptr<FrameRecorder> rec;
  Field field;
  if (opt.frames) {
    fo.dir = dir + "/frames";
    fo.fps = opt.fps;
    int w = 0, h = 0;
    if (std::sscanf(opt.size.c_str(), "%dx%d", &w, &h) != 2 || w < 16 || h < 16 || w > 8192 || h > 8192) {
      throw InputError("--size " + opt.size + ": expected WIDTHxHEIGHT in pixels, e.g. 1280x720");
    }
    fo.width = w;
    fo.height = h;
    fo.scene.color_by = parseColorBy(opt.color_by);
    if (fo.scene.color_by == ColorBy::kField && opt.color_by != "pressure" && opt.color_by != "ru" &&
        opt.color_by != "void_ratio") {
      throw InputError("--color-by " + opt.color_by +
                       ": expected one of pressure, ru, void_ratio, speed, displacement, type, single");
    }
    if (opt.color_by == "pressure") fo.scene.map = render::ColorMap::kCoolWarm;
    if (!render::parseViewPreset(opt.view, fo.scene.view)) {
      throw InputError("--view " + opt.view + ": expected one of iso, x, y, z");
    }
    fo.scene.title = scenario.name;
    if (!opt.range.empty()) {
      double lo = 0.0, hi = 0.0;
      char tail = 0;
      if (std::sscanf(opt.range.c_str(), "%lf:%lf%c", &lo, &hi, &tail) != 2 || !(hi > lo)) {
        throw InputError("--range " + opt.range + ": expected LO:HI with LO < HI, e.g. -2e4:2e4");
      }
      fo.scene.auto_range = false;
      fo.scene.lo = lo;
      fo.scene.hi = hi;
    } else if (scenario.procedure == Procedure::kCyclicTorsion && opt.color_by == "pressure") {
      // The scale of the test: u rises towards the total vertical stress the plate applies.
      fo.scene.auto_range = false;
      fo.scene.lo = -scenario.vertical_stress;
      fo.scene.hi = scenario.vertical_stress;
    } else if (opt.color_by == "ru") {
      fo.scene.auto_range = false;
      fo.scene.lo = 0.0;
      fo.scene.hi = 1.0;
    }
  }
  const auto makeRecorder = [&] {
    if (opt.frames && !rec && (sim.control.phase != Phase::kPacking || scenario.procedure == Procedure::kPacking)) {
      if (opt.section) {
        // Seed Fig. 11: looking along y at the section, its cells cut by the mid plane coloured
        // by the quantity, its elements drawn small with their displacement since the test began.
        SceneOptions& so = fo.scene;
        sectionBox(sim, so.strip_lo, so.strip_hi);
        so.view = render::ViewPreset::kY;
        so.cell_view = render::CellView::kSlice;
        so.slice_axis = 1;
        so.slice_position = 0.5 * (so.strip_lo.y() + so.strip_hi.y());
        so.cell_alpha = 0.9f;
        so.vectors = true;
        so.project_axis = 1;
        so.vector_scale = 1.0;
        so.radius_factor = 0.35;
        so.hide_outside_strip = true;
        so.travel_ref = sim.state.travel;
      }
      rec = std::make_unique<FrameRecorder>(fo, sim.model, sim.state);
      if (opt.section) {
        // Frame the sliced grid across x and z (the slice spans it), the section's depth in y,
        // with room above for the grains the seepage lifts.
        const core::CellGrid& g = sim.model.fluid.grid;
        core::Vec3 lo = g.origin, hi = g.origin + g.n.cast<double>().cwiseProduct(g.width);
        lo.y() = fo.scene.strip_lo.y();
        hi.y() = fo.scene.strip_hi.y();
        hi.z() += 0.15 * (hi.z() - lo.z());
        rec->camera() = boxCamera(lo, hi, fo.scene.view, static_cast<float>(fo.width) / fo.height);
      }
    }
  };
  const auto capture = [&] {
    if (!rec) return;
    if (fo.scene.color_by == ColorBy::kField) {
      const CellQuantity q = opt.color_by == "ru"           ? CellQuantity::kRu
                             : opt.color_by == "void_ratio" ? CellQuantity::kVoidRatio
                                                            : CellQuantity::kPressure;
      field = cellField(sim.model, sim.state, q, sim.control.sigma_v0, sim.control.u0);
    }
    const Field* fp = field.per_cell.empty() ? nullptr : &field;
    rec->capture(sim.model, sim.state, fp);
  };
  makeRecorder();
  capture();
#else
  if (opt.frames) throw InputError("--frames: this build has no renderer (QS_WITH_RENDER=OFF)");
#endif
  Progress progress(std::cerr, scenario.end_time);
  std::int64_t steps_run = 0;
  auto vtkDue = [&]() {
    return sim.control.phase != Phase::kPacking || scenario.procedure == Procedure::kPacking;
  };
#if QS_HAVE_VTK
  if (vtk && vtk->frames() == 0 && vtkDue()) vtk->write(sim);
#endif
  if (!opt.resume && !sim.control.strip.empty()) {
    appendStrip(sim, strip_csv, true);
    strip_header = false;
  }
  try {
    while (!simulationDone(sim)) {
      // Advance to the next checkpoint, VTK frame or output row, whichever comes first.
      const std::int64_t s = sim.state.step;
      std::int64_t n = ckpt_steps - s % ckpt_steps;
      n = std::min(n, out_steps - s % out_steps);
      if (vtk_steps > 0) n = std::min(n, vtk_steps - s % vtk_steps);
#if QS_WITH_RENDER
      if (rec) {
        const std::int64_t f = rec->stepsToNextFrame(sim.state);
        if (f > 0) n = std::min(n, f);
      }
#endif
      const Phase before = sim.control.phase;
      advanceSimulation(sim, n);
      steps_run += n;
      const bool restarted = before == Phase::kPacking && sim.control.phase != Phase::kPacking;
      if (sim.packed_pending) {
        // The packing just finished: keep the specimen for later runs and its history.
        cachePackedSpecimen(sim);
        writeFileAtomically(dir + "/packing.csv", historyText(sim.packing_history));
      }
      history.update(sim.history);
      if (sim.state.step % out_steps == 0 && !sim.control.strip.empty() && !restarted) {
        appendStrip(sim, strip_csv, strip_header);
        strip_header = false;
      } else if (restarted && !sim.control.strip.empty()) {
        appendStrip(sim, strip_csv, true);
        strip_header = false;
      }
#if QS_HAVE_VTK
      if (vtk && vtkDue() && (sim.state.step % vtk_steps == 0 || restarted)) vtk->write(sim);
#endif
#if QS_WITH_RENDER
      if (restarted) makeRecorder();
      capture();
#endif
      if (sim.state.step % ckpt_steps == 0 || simulationDone(sim)) {
        checkDivergence(sim);
        writeCheckpoint(sim, ckpt);
      }
      for (; logged < sim.log.size(); ++logged) {
        progress.finish();
        std::cerr << "  " << sim.log[logged] << "\n";
      }
      progress.update(sim.state.time, steps_run, phaseCaption(sim));
    }
  } catch (const DivergedError& e) {
    progress.finish();
    history.update(sim.history);
    throw DivergedError(std::string(e.what()) + "; the last good checkpoint is kept in " + ckpt);
  }
  progress.update(sim.state.time, steps_run, phaseCaption(sim), true);
  progress.finish();
#if QS_WITH_RENDER
  if (rec) {
    std::cerr << "  " << rec->framesWritten() << " frames in " << fo.dir << "/\n";
    if (opt.movie) {
      std::string msg;
      if (makeMovie(fo.dir, dir + "/movie.mp4", 25.0, &msg)) {
        std::cerr << "  movie " << dir << "/movie.mp4\n";
      } else {
        std::cerr << "  no movie: " << msg << "\n";
      }
    }
  }
#endif
  double total = 0.0;
  for (double t : sim.ws.stage_seconds) total += t;
  std::string stages = "  stage times:";
  for (std::size_t k = 0; k < core::kStageCount; ++k) {
    char buf[80];
    std::snprintf(buf, sizeof buf, " %s %.1f s", std::string(core::kStageNames[k]).c_str(), sim.ws.stage_seconds[k]);
    stages += buf;
  }
  std::cerr << stages << " (total " << total << " s since the last phase change)\n";
  if (!sim.history.rows.empty()) {
    const HistoryRow& r = sim.history.rows.back();
    std::fprintf(stderr, "  finished at t = %.6g s: r_u = %.3f, sigma'_v = %.4g Pa, u_mean = %.4g Pa, e = %.4f\n",
                 r.time, r.r_u, r.sigma_v_eff, r.u_mean, r.void_ratio);
    std::fprintf(stderr,
                 "  water: %.6e m^3 in the grid, %+.3e m^3 in through the faces, %+.3e m^3 from "
                 "sources, balance error %.1e m^3\n",
                 r.water_volume, r.boundary_inflow, r.source_inflow, r.water_balance_error);
  }
  return kExitOk;
}

}  // namespace

void addRunCommand(CLI::App& cli, Action& action) {
  auto opt = std::make_shared<RunOptions>();
  CLI::App* cmd = cli.add_subcommand("run", "run a scenario headless (built-in name or .toml path)");
  cmd->add_option("scenario", opt->scenario, "built-in name (see `quicksand scenarios`) or path")->required();
  cmd->add_option("--out", opt->out, "output folder (default out/<scenario name>)");
  cmd->add_option("--set", opt->sets, "override a key: --set water.bulk_modulus=2.2e9 (repeatable)");
  cmd->add_option("--until", opt->until, "end the test at this simulated time, s (the packing, when it runs first, "
                                         "always completes)");
  cmd->add_option("--threads", opt->threads, "worker threads (0 = all cores)");
  cmd->add_flag("--vtk", opt->vtk, "write a ParaView series (particles .vtp, cells .vti, .pvd)");
  cmd->add_flag("--resume", opt->resume, "continue from DIR/checkpoint.qs");
  cmd->add_flag("--frames", opt->frames, "write PNG frames DIR/frames/frame_NNNNN.png (OSMesa) during the test");
  cmd->add_option("--fps", opt->fps, "frames per simulated second (default 25)")->check(CLI::PositiveNumber);
  cmd->add_option("--size", opt->size, "frame size WIDTHxHEIGHT (default 1280x720)");
  cmd->add_option("--color-by", opt->color_by,
                  "pressure, ru, void_ratio, speed, displacement, type or single (default pressure)");
  cmd->add_option("--view", opt->view, "iso, x, y or z (default iso)");
  cmd->add_option("--range", opt->range,
                  "with --frames: fixed colour range LO:HI (default: cyclic torsion pressure +-sigma_v, r_u 0:1, "
                  "else the first frame's range, kept for the series)");
  cmd->add_flag("--section", opt->section,
                 "with --frames: the vertical section of seed Fig. 11 (cells cut by the mid y plane, the strip's "
                 "elements small with displacement vectors, looking along y)");
  cmd->add_flag("--movie", opt->movie, "with --frames: also DIR/movie.mp4 when ffmpeg is on the PATH");
  cmd->callback([opt, &action] { action = [opt] { return runScenario(*opt); }; });
}

}  // namespace qs::app
