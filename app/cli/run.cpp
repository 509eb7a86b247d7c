// `quicksand run SCENARIO [--out DIR] [--set key=value]... [--until SECONDS] [--threads N]
// [--vtk] [--resume] [--frames ...]`: the headless runner. It drives the same advanceSimulation
// as the window and writes DIR/scenario.toml (resolved), DIR/history.csv, DIR/checkpoint.qs every
// time.checkpoint_steps steps (write-then-rename), DIR/packing.csv when the packing ran first,
// DIR/strip.csv for sand boiling, DIR/replay.qsr (the test's state at every output row, for
// `quicksand gui DIR`) and, on request, the ParaView series and the frames.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <unistd.h>

#include "app/cli/command.h"
#include "app/cli/progress.h"
#include "app/cli/run_options.h"
#include "app/cli/shared_run.h"
#include "app/io/atomic_file.h"
#include "app/io/checkpoint.h"
#include "app/io/folder_lock.h"
#include "app/io/memory_budget.h"
#include "app/io/replay_file.h"
#include "app/io/history_csv.h"
#include "app/io/scenario_file.h"
#include "app/io/specimen_cache.h"
#include "app/sim/error.h"
#include "app/sim/report.h"
#include "app/sim/simulation.h"
#include "app/study/ensemble.h"
#if QS_HAVE_VTK
#include "app/io/vtk_writer.h"
#endif
#include "core/stage.h"
#if QS_WITH_RENDER
#include "app/headless/run_frames.h"
#endif
#ifdef QS_WITH_MPI
#include "dist/mpi_session.h"
#endif

namespace qs::app {

namespace {

// A stream that drops what it is given (what the other ranks of a shared run would say).
std::ostream& nullStream() {
  static std::ostream sink(nullptr);
  return sink;
}

// strip.csv (sand boiling): the displacement of every strip element at each output row.
class StripFile {
 public:
  StripFile(std::string path, bool fresh) : path_(std::move(path)), header_(fresh) {}
  void write(const Simulation& sim) {
    const Controller& c = sim.control;
    if (c.strip.empty()) return;
    std::ofstream out(path_, header_ ? std::ios::trunc : std::ios::app);
    if (header_) out << "time,element,x0,y0,z0,dx,dy,dz\n";
    header_ = false;
    char buf[256];
    for (std::size_t k = 0; k < c.strip.size(); ++k) {
      const core::Vec3 d = sim.state.travel[c.strip[k]] - c.strip_travel0[k];
      const core::Vec3& x0 = c.strip_x0[k];
      std::snprintf(buf, sizeof buf, "%.10g,%u,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n",
                    sim.state.time, c.strip[k], x0.x(), x0.y(), x0.z(), d.x(), d.y(), d.z());
      out << buf;
    }
  }
  // From the start again (the test began after the packing).
  void restart() { header_ = true; }

 private:
  std::string path_;
  bool header_;
};

// The stage times and the final state, on stderr.
void printSummary(const Simulation& sim) {
  double total = 0.0;
  for (double t : sim.ws.stage_seconds) total += t;
  std::string stages = "  stage times:";
  for (std::size_t k = 0; k < core::kStageCount; ++k) {
    if (k == static_cast<std::size_t>(core::Stage::kExchange) && sim.ws.stage_seconds[k] == 0.0) {
      continue;  // one process: nothing exchanged
    }
    char buf[80];
    std::snprintf(buf, sizeof buf, " %s %.1f s", std::string(core::kStageNames[k]).c_str(),
                  sim.ws.stage_seconds[k]);
    stages += buf;
  }
  std::cerr << stages << " (total " << total << " s since the last phase change)\n";
  if (cappedSolves(sim) > 0) {
    std::cerr << "  " << cappedSolves(sim) << " steps' pressure solves stopped at their "
              << "most iterations short of the tolerance\n";
  }
  if (sim.history.rows.empty()) return;
  const HistoryRow& r = sim.history.rows.back();
  std::fprintf(stderr,
               "  finished at t = %.6g s: r_u = %.3f, sigma'_v = %.4g Pa, u_mean = %.4g Pa, "
               "e = %.4f\n",
               r.time, r.r_u, r.sigma_v_eff, r.u_mean, r.void_ratio);
  std::fprintf(stderr,
               "  water: %.6e m^3 in the grid, %+.3e m^3 in through the faces, %+.3e m^3 from "
               "sources, balance error %.1e m^3\n",
               r.water_volume, r.boundary_inflow, r.source_inflow, r.water_balance_error);
  for (const Metric& m : runMetrics(sim)) {
    std::fprintf(stderr, "  %-24s %12.6g %-6s %s\n", m.name.c_str(), m.value, m.unit.c_str(),
                 m.meaning.c_str());
  }
}

// DIR/summary.csv: what the procedure reports (app/sim/report.h), a row per number.
void writeRunSummary(const Simulation& sim, const std::string& dir) {
  std::string text = "name,value,unit,meaning\n";
  char buf[64];
  for (const Metric& m : runMetrics(sim)) {
    std::snprintf(buf, sizeof buf, "%.10g", m.value);
    text += m.name + "," + buf + "," + m.unit + ",\"" + m.meaning + "\"\n";
  }
  writeFileAtomically(dir + "/summary.csv", text);
}

// `run --realisations N`: the scenario for N specimen seeds from its own, side by side.
int runRealisations(const RunOptions& opt) {
  if (opt.resume) throw InputError("--resume: not with --realisations (resume a realisation's own DIR/seed_<s>)");
  if (opt.frames) throw InputError("--frames: not with --realisations (film one realisation on its own)");
  const Scenario scenario = readScenario(opt.scenario, opt.sets);
  EnsembleRequest q;
  q.scenario = opt.scenario;
  q.sets = opt.sets;
  if (opt.until > 0.0) q.extra = {"--until", std::to_string(opt.until)};
  if (opt.vtk) q.extra.push_back("--vtk");
  q.first_seed = scenario.seed;
  q.realisations = opt.realisations;
  q.workers = opt.jobs;
  q.out = opt.out.empty() ? "out/" + scenario.name : opt.out;
  q.name = scenario.name;
  std::cerr << "quicksand run " << scenario.name << ": " << opt.realisations
            << " realisations (specimen.seed " << q.first_seed << "–"
            << q.first_seed + static_cast<std::uint64_t>(opt.realisations) - 1 << "), output in "
            << q.out << "/\n";
  const FolderLock lock(q.out);
  const Ensemble e = runEnsemble(q, std::cerr);
  std::cerr << ensembleMarkdown(e, scenario.name) << "\n";
  for (const RunOutcome& r : e.runs) {
    if (r.exit_code != 0) return r.exit_code;
  }
  return kExitOk;
}

// This process's place in a run shared among processes: rank 0 leads (writes the files and
// shows the progress); one process alone leads.
struct Place {
  int rank = 0, ranks = 1;
  bool lead() const { return rank == 0; }
};
Place place() {
  Place p;
#ifdef QS_WITH_MPI
  p.rank = dist::worldRank();
  p.ranks = dist::worldSize();
#endif
  return p;
}

int runScenario(const RunOptions& opt) {
  const Place where = place();
  if (where.ranks > 1) {
    if (opt.realisations > 0) throw InputError("--realisations: runs side by side, not under mpirun");
    if (opt.frames) throw InputError("--frames: a shared run writes no frames yet (run it in one process)");
  }
  if (opt.realisations > 0) return runRealisations(opt);
  if (opt.jobs > 0) throw InputError("--jobs: only with --realisations");
  if (opt.force_network && !opt.frames) throw InputError("--force-network: only with --frames");
  std::vector<std::string> sets = opt.sets;
  if (opt.threads >= 0) sets.push_back("time.threads=" + std::to_string(opt.threads));
  Scenario scenario = readScenario(opt.scenario, sets);
  if (opt.until > 0.0) {
    scenario.end_time = opt.until;
    // The packing scenario's run is the packing, which ends on its thresholds or at
    // packing.max_time: --until S brings that end to S at the latest.
    if (scenario.procedure == Procedure::kPacking) {
      scenario.packing_max_time = std::min(scenario.packing_max_time, opt.until);
      scenario.packing_min_time = std::min(scenario.packing_min_time, opt.until);
    }
  }
  const std::string dir = opt.out.empty() ? "out/" + scenario.name : opt.out;
  const std::string ckpt = dir + "/checkpoint.qs";
  if (opt.resume && !std::filesystem::exists(ckpt)) {
    throw InputError(ckpt + ": no checkpoint to resume from (expected the DIR of an earlier run)");
  }
  // The outputs asked for, checked before anything runs.
  if (!opt.layout.empty() && !opt.frames) throw InputError("--layout " + opt.layout + ": only with --frames");
#if QS_WITH_RENDER
  std::unique_ptr<RunFrames> frames;
  if (opt.frames) {
    FramePlan plan = planFrames(scenario, dir, opt.size, opt.color_by, opt.view, opt.range, opt.fps,
                                opt.speed, opt.duration, opt.section, opt.movie,
                                opt.layout.empty() ? "auto" : opt.layout);
    plan.options.scene.force_network = opt.force_network;
    frames = std::make_unique<RunFrames>(std::move(plan));
  }
#else
  if (opt.frames) throw InputError("--frames: this build has no renderer (QS_WITH_RENDER=OFF)");
#endif
#if !QS_HAVE_VTK
  if (opt.vtk) throw InputError("--vtk: this build has no VTK (QS_WITH_VTK=OFF)");
#endif
  checkMemoryFits(scenario);
  const bool lead = where.lead();
  std::unique_ptr<FolderLock> lock;
  if (lead) {
    lock = std::make_unique<FolderLock>(dir);
    // Temporaries of a run killed while writing (write-then-rename): never a file of this run.
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      if (e.path().filename().string().find(".tmp.") != std::string::npos) std::filesystem::remove(e.path());
    }
  }

  Simulation sim = openSimulation(scenario);
#ifdef QS_WITH_MPI
  // Under mpirun: the steps shared among the ranks, each owning a brick of the grains.
  std::unique_ptr<SharedRun> shared;
  if (where.ranks > 1) {
    shared = std::make_unique<SharedRun>(MPI_COMM_WORLD);
    sim.stepper = shared.get();
  }
#endif
  if (lead) writeFileAtomically(dir + "/scenario.toml", resolvedToml(sim.scenario));
  if (opt.resume) {
    readCheckpoint(sim, ckpt);
    if (sim.state.time > scenario.end_time + 0.5 * scenario.dt) {
      throw InputError("time.end_time: " + std::to_string(scenario.end_time) + " s is before the checkpoint's time (" +
                       std::to_string(sim.state.time) + " s in " + ckpt + "); a resumed run can only go on");
    }
    reopenFinishedRun(sim);
  }
  // Rank 0 speaks and writes for all (the others write to a sink).
  std::ostream& err = lead ? std::cerr : nullStream();
  err << "quicksand run " << scenario.name << ": " << sim.state.size() << " elements, dt "
      << scenario.dt << " s, end " << scenario.end_time << " s, output in " << dir << "/"
      << (opt.resume ? " (resumed at t = " + std::to_string(sim.state.time) + " s)" : "")
      << (where.ranks > 1 ? ", shared among " + std::to_string(where.ranks) + " ranks" : "")
      << "\n";
  for (const std::string& line : sim.log) err << "  " << line << "\n";
  std::size_t logged = sim.log.size();
  bool capped_told = false;

  std::unique_ptr<HistoryFile> history;
  std::unique_ptr<StripFile> strip;
  if (lead) {
    history = std::make_unique<HistoryFile>(dir + "/history.csv", sim.history);
    strip = std::make_unique<StripFile>(dir + "/strip.csv",
                                        !opt.resume || !std::filesystem::exists(dir + "/strip.csv"));
  }
  // VTK frames and films show the test (or the packing scenario), not a packing before a test.
  const auto filmed = [&] {
    return sim.control.phase != Phase::kPacking || scenario.procedure == Procedure::kPacking;
  };
#if QS_HAVE_VTK
  std::unique_ptr<VtkSeries> vtk;
  if (opt.vtk) vtk = std::make_unique<VtkSeries>(dir, opt.resume ? sim.state.time : -1.0);
  // One frame: in one process the whole state; shared, a piece from every rank, then the frame.
  const auto writeVtk = [&] {
#ifdef QS_WITH_MPI
    if (shared) {
      const dist::Subdomain& part = shared->part(sim);
      vtk->writePiece(sim, VtkPiece{&part.local(), part.ownedIndices(), where.rank, where.ranks});
      MPI_Barrier(MPI_COMM_WORLD);
      if (lead) vtk->publishPieces(sim, where.ranks);
      return;
    }
#endif
    vtk->write(sim);
  };
  if (vtk && vtk->frames() == 0 && filmed()) writeVtk();
#endif
#if QS_WITH_RENDER
  if (frames) {
    frames->start(sim);
    frames->capture(sim);
  }
#endif
  // replay.qsr holds what the VTK series shows; a run that packs first starts it with the test.
  const std::string replay_path = dir + "/" + kReplayFileName;
  std::unique_ptr<ReplayWriter> replay;
  const bool replaying = opt.replay && lead;  // rank 0 writes it for all
  if (replaying && filmed()) {
    if (opt.resume) {
      replay = std::make_unique<ReplayWriter>(ReplayWriter::resume(replay_path, sim));
    } else {
      replay = std::make_unique<ReplayWriter>(replay_path, sim);
      replay->write(sim, true);
    }
  } else if (lead) {
    std::filesystem::remove(replay_path);  // never another run's
  }
  const std::int64_t ckpt_steps = scenario.checkpoint_steps;
  const std::int64_t vtk_steps = stepsIn(scenario.vtk_interval, scenario.dt);
  const std::int64_t out_steps = stepsIn(scenario.output_interval, scenario.dt);
  if (!opt.resume && strip) strip->write(sim);

  Progress progress(err, scenario.end_time, lead && ::isatty(STDERR_FILENO) != 0);
  std::int64_t steps_run = 0;
  bool checkpointed = opt.resume;  // a checkpoint of this run is on disk
  try {
    while (!simulationDone(sim)) {
      // Advance to the next checkpoint, output row, VTK frame or film frame, whichever is first.
      const std::int64_t s = sim.state.step;
      std::int64_t n = ckpt_steps - s % ckpt_steps;
      n = std::min(n, out_steps - s % out_steps);
      if (vtk_steps > 0) n = std::min(n, vtk_steps - s % vtk_steps);
#if QS_WITH_RENDER
      if (frames) {
        const std::int64_t f = frames->stepsToNextFrame(sim.state);
        if (f > 0) n = std::min(n, f);
      }
#endif
      const Phase before = sim.control.phase;
      advanceSimulation(sim, n);
      steps_run += n;
      const bool restarted = before == Phase::kPacking && sim.control.phase != Phase::kPacking;
      if (sim.packed_pending && lead) {
        // The packing just finished: keep the specimen for later runs and its history.
        cachePackedSpecimen(sim);
        writeFileAtomically(dir + "/packing.csv", historyText(sim.packing_history));
      }
      sim.packed_pending = false;
      if (history) history->update(sim.history);
      if (strip && restarted) strip->restart();
      if (strip && (sim.state.step % out_steps == 0 || restarted)) strip->write(sim);
      if (replaying && filmed()) {
        // Before the checkpoint of the same step, so that a resumed run keeps this record.
        if (restarted || !replay) replay = std::make_unique<ReplayWriter>(replay_path, sim);
        replay->write(sim, restarted || simulationDone(sim));
      }
#if QS_HAVE_VTK
      if (vtk && filmed() && (sim.state.step % vtk_steps == 0 || restarted)) writeVtk();
#endif
#if QS_WITH_RENDER
      if (frames) {
        frames->start(sim);
        frames->capture(sim);
      }
#endif
      if (sim.state.step % ckpt_steps == 0 || simulationDone(sim)) {
        checkDivergence(sim);
        if (lead) writeCheckpoint(sim, ckpt);
        checkpointed = true;
      }
      for (; logged < sim.log.size(); ++logged) {
        progress.finish();
        err << "  " << sim.log[logged] << "\n";
      }
      if (!capped_told && cappedSolves(sim) > 0) {
        // Once: the count is in the summary.
        capped_told = true;
        progress.finish();
        err << "  warning: by t = " << sim.state.time << " s the pressure solve had stopped at its "
            << "most iterations, " << sim.model.fluid.solver_max_iterations
            << ", short of its tolerance, " << sim.model.fluid.solver_tolerance
            << " Pa (the test's: water.solver_max_iterations, water.solver_tolerance): its "
               "pressures are off by more than that (the water is conserved exactly whatever)\n";
      }
      const bool packing = sim.control.phase == Phase::kPacking && scenario.procedure != Procedure::kPacking;
      progress.setEnd(packing ? scenario.packing_max_time : scenario.end_time, packing);
      progress.update(sim.state.time, steps_run, phaseCaption(sim));
    }
  } catch (const DivergedError& e) {
    progress.finish();
    if (history) history->update(sim.history);
    // What is on disk was written (checked) before the blow-up; a run that blew up before its
    // first checkpoint has none.
    const std::string kept = checkpointed ? "; the last good checkpoint is kept in " + ckpt
                                          : "; it blew up before its first checkpoint, so there is none to resume "
                                            "from (the history so far is in " + dir + "/history.csv)";
    const std::string capped = cappedSolves(sim) > 0
                                   ? "; " + std::to_string(cappedSolves(sim)) +
                                         " steps' pressure solves had stopped at their most iterations (" +
                                         std::to_string(sim.model.fluid.solver_max_iterations) +
                                         ") short of the tolerance"
                                   : "";
    throw DivergedError(std::string(e.what()) + capped + kept);
  } catch (const InputError&) {
    // Found when the test begins (cells too fine for the packed height): on a line of its own.
    progress.finish();
    if (history) history->update(sim.history);
    throw;
  }
  progress.update(sim.state.time, steps_run, phaseCaption(sim), true);
  progress.finish();
#if QS_WITH_RENDER
  if (frames) frames->finish(dir, std::cerr);
#endif
  if (!lead) return kExitOk;
  printSummary(sim);
  writeRunSummary(sim, dir);
  return kExitOk;
}

}  // namespace

void addRunCommand(CLI::App& cli, Action& action) {
  auto opt = std::make_shared<RunOptions>();
  CLI::App* cmd = cli.add_subcommand("run", "run a scenario headless (built-in name or .toml path)");
  addRunOptions(cmd, *opt);
  cmd->callback([opt, &action] { action = [opt] { return runScenario(*opt); }; });
}

}  // namespace qs::app
