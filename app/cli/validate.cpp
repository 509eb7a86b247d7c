// `quicksand validate [--quick] [--out DIR]`: every validation case run beside its theory, a
// Markdown report with its figures (app/study/validate.h); exit 4 when a check failed.
#include <iostream>

#include "app/cli/command.h"
#include "app/study/validate.h"

namespace qs::app {

void addValidateCommand(CLI::App& cli, Action& action) {
  static ValidateOptions opt;
  CLI::App* cmd = cli.add_subcommand(
      "validate", "run the validation cases and write the report (DIR/validation.md and its figures)");
  cmd->add_flag("--quick", opt.quick, "a few minutes: small specimens, fewer realisations, no paper figures");
  cmd->add_option("--out", opt.out, "the report's folder (default out/validation)");
  cmd->add_option("--work", opt.work,
                  "the runs' folders (default out/validation-runs, or out/validation-runs-quick)");
  cmd->add_option("--cache", opt.cache, "the packed specimens' folder (default out/specimens)");
  cmd->add_option("--jobs", opt.jobs, "runs at a time (default: one per core)")->check(wholeNumber(0, 1024, "runs at a time (0: one per core)"));
  cmd->add_flag("--report-only", opt.report_only,
                "run nothing: write the report from the runs' folders as an earlier validate left them");
  cmd->callback([&action] { action = [] { return runValidation(opt, std::cerr); }; });
}

}  // namespace qs::app
