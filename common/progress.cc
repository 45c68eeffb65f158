#include "common/progress.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace marblebot {

namespace {

double steadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Erases the terminal line the cursor is on (carriage return, then ANSI "erase to the end").
constexpr std::string_view kClearLine = "\r\x1b[K";

}  // namespace

Progress::Progress(std::string label, long total, std::ostream& out, Clock clock, Options options)
    : label_(std::move(label)),
      total_(std::max(0L, total)),
      out_(&out),
      clock_(std::move(clock)),
      options_(std::move(options)),
      start_(options_.started_at ? *options_.started_at : clock_()),
      bar_shown_(options_.terminal && options_.bar_on_line) {}

Progress Progress::onStderr(std::string label, long total, std::string unit) {
  Options options;
  options.terminal = isatty(STDERR_FILENO) == 1;
  options.unit = std::move(unit);
  return Progress(std::move(label), total, std::cerr, steadySeconds, options);
}

Progress::~Progress() {
  if (bar_shown_) *out_ << '\n' << std::flush;
}

double Progress::elapsed() const { return std::max(0.0, clock_() - start_); }

std::string Progress::formatDuration(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char text[32];
  if (s >= 3600)
    std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  else
    std::snprintf(text, sizeof text, "%ld:%02ld", s / 60, s % 60);
  return text;
}

std::string Progress::status() const {
  std::ostringstream s;
  const double t = elapsed();
  s << done_ << '/' << total_ << ' ' << options_.unit;
  if (total_ > 0) s << ", " << 100 * done_ / total_ << " %";
  s << ", " << formatDuration(t) << " elapsed";
  // Time left: the mean time per trial so far times the trials left.
  if (done_ >= total_)
    s << ", done";
  else if (done_ > 0)
    s << ", " << formatDuration(t / static_cast<double>(done_) * (total_ - done_)) << " left";
  else
    s << ", time left unknown";
  return s.str();
}

void Progress::step(long n, std::string_view note) {
  done_ = std::min(total_, done_ + std::max(0L, n));
  const double t = elapsed();
  if (options_.terminal) {
    if (!note.empty()) log(note);
    if (done_ >= total_ || t - last_output_ >= options_.redraw_interval_s || !bar_shown_) drawBar();
    return;
  }
  const int tenth = total_ > 0 ? static_cast<int>(10 * done_ / total_) : 10;
  if (done_ >= total_ || options_.every_step || tenth > last_tenth_ ||
      t - last_output_ >= options_.line_interval_s) {
    last_tenth_ = tenth;
    printLine(note);
  } else if (!note.empty()) {
    *out_ << label_ << ": " << note << '\n' << std::flush;  // the note is never dropped
  }
}

void Progress::log(std::string_view line) {
  const bool redraw = bar_shown_;
  clearBar();
  *out_ << line << '\n';
  if (redraw) drawBar();
  *out_ << std::flush;
}

void Progress::finish() {
  if (finished_) return;
  finished_ = true;
  if (options_.terminal) {
    drawBar();
    *out_ << '\n' << std::flush;
    bar_shown_ = false;
    return;
  }
  // The line of the last step already said it all when every trial is done.
  if (done_ < total_ || last_tenth_ < 10) printLine({});
  last_tenth_ = 10;
}

void Progress::printLine(std::string_view note) {
  *out_ << label_ << ": " << status();
  if (!note.empty()) *out_ << "; " << note;
  *out_ << '\n' << std::flush;
  last_output_ = elapsed();
}

void Progress::clearBar() {
  if (!bar_shown_) return;
  *out_ << kClearLine;
  bar_shown_ = false;
}

void Progress::drawBar() {
  const int width = std::max(1, options_.bar_width);
  const int filled = total_ > 0 ? static_cast<int>(width * done_ / total_) : width;
  *out_ << kClearLine << label_ << " [" << std::string(static_cast<std::size_t>(filled), '#')
        << std::string(static_cast<std::size_t>(width - filled), '.') << "] " << status()
        << std::flush;
  bar_shown_ = true;
  last_output_ = elapsed();
}

}  // namespace marblebot
