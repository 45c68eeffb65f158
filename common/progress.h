// Progress of a long run (an evaluation's trials, an experiment's runs): a bar with the
// trials done, the total and the time left on a terminal, plain one-line progress lines
// otherwise (a log file, CI). One helper for every tool (docs/architecture.md "Progress");
// shell scripts reach it through marblebot-progress (tools/progress.cc).
//
// The clock and the stream are injected so the output is deterministic under test; the
// helper only reports, nothing decides on its wall time.
#pragma once

#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>

namespace marblebot {

class Progress {
 public:
  // Seconds on any origin, never decreasing (std::chrono::steady_clock in the tools).
  using Clock = std::function<double()>;

  struct Options {
    bool terminal = false;        // redraw a bar in place ('\r') instead of printing lines
    std::string unit = "trials";  // what is counted
    // Lines mode: a line at each tenth of the total, at the end, and at least this often.
    double line_interval_s = 30.0;
    double redraw_interval_s = 0.2;  // terminal mode: redraws at most this often
    int bar_width = 30;
    std::optional<double> started_at;  // on the clock; default: when constructed
    bool every_step = false;           // lines mode: a line at every step (few, long trials)
    // Terminal mode: an earlier process's bar is on the line (marblebot-progress, called
    // once a trial): the first output erases it.
    bool bar_on_line = false;
  };

  Progress(std::string label, long total, std::ostream& out, Clock clock, Options options);
  // On stderr, a bar when stderr is a terminal (isatty), on the steady clock. Returned as a
  // prvalue (no copy, no move): `Progress p = Progress::onStderr(...)`.
  static Progress onStderr(std::string label, long total, std::string unit = "trials");

  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  // Ends the bar's line on a terminal, so whatever follows starts on a line of its own.
  ~Progress();

  // `n` more done; `note` (optional) says what just finished: its own line above the bar on
  // a terminal; otherwise appended to the progress line, or "label: note" when no progress
  // line is due.
  void step(long n = 1, std::string_view note = {});
  // A log line of the caller's that must not land in the middle of the bar.
  void log(std::string_view line);
  // Before the caller writes to the stream itself (logInfo): erases the bar on a terminal;
  // the next step redraws it.
  void interrupt() { clearBar(); }
  // The last line (once): the count, the total and the time taken.
  void finish();

  // Leaves the bar on its line unfinished (no newline at destruction): the next
  // marblebot-progress call redraws it.
  void release() { bar_shown_ = false; }

  // "12/40 trials, 30 %, 0:24 elapsed, 0:56 left" (the text of a progress line).
  std::string status() const;
  long done() const { return done_; }

  // "0:07", "12:05", "1:02:03".
  static std::string formatDuration(double seconds);

 private:
  void drawBar();
  void clearBar();
  void printLine(std::string_view note);
  double elapsed() const;

  std::string label_;
  long total_;
  std::ostream* out_;
  Clock clock_;
  Options options_;
  double start_;
  long done_ = 0;
  int last_tenth_ = 0;
  double last_output_ = 0;  // elapsed seconds at the last line or redraw
  bool bar_shown_ = false;
  bool finished_ = false;
};

}  // namespace marblebot
