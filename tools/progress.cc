// marblebot-progress: common/progress.h for shell scripts, one call per finished trial:
//   marblebot-progress LABEL DONE TOTAL --since EPOCH_S [--unit U] [--note TEXT]
// On a terminal (stderr) it redraws the bar in place; otherwise it prints one progress line
// (every call: a script calls it once per trial, and trials of whole runs are long). The
// time left comes from --since, the script's start (`date +%s`).
#include "common/progress.h"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <iostream>

#include "common/cli.h"

int main(int argc, char** argv) {
  namespace mb = marblebot;
  CLI::App app{
      "marblebot-progress LABEL DONE TOTAL --since EPOCH_S: one progress update of a "
      "script's run on stderr (a bar on a terminal, a line otherwise)."};
  std::string label;
  long done = 0, total = 0;
  double since = 0;
  std::string unit = "trials";
  std::string note;
  std::string terminal = "auto";
  app.add_option("label", label, "what runs, e.g. mission")->required();
  app.add_option("done", done, "trials finished")->required()->check(CLI::NonNegativeNumber);
  app.add_option("total", total, "trials in all")->required()->check(CLI::NonNegativeNumber);
  app.add_option("--since", since, "start of the run, seconds since the epoch (date +%s)")
      ->required();
  app.add_option("--unit", unit, "what is counted (default trials)");
  app.add_option("--note", note, "what just finished (a line of its own on a terminal)");
  app.add_option("--terminal", terminal, "auto (isatty on stderr), yes or no")
      ->check(CLI::IsMember({"auto", "yes", "no"}));
  return mb::runMain("marblebot-progress", app, argc, argv, [&] {
    const auto now = [] {
      return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
          .count();
    };
    mb::Progress::Options options;
    options.terminal = terminal == "yes" || (terminal == "auto" && isatty(STDERR_FILENO) == 1);
    options.unit = unit;
    options.started_at = since;
    options.every_step = true;
    options.redraw_interval_s = 0;
    options.bar_on_line = done > 0;  // the previous call's bar
    mb::Progress progress(label, total, std::cerr, now, options);
    progress.step(done, note);
    if (done < total) progress.release();
    return mb::kExitOk;
  });
}
