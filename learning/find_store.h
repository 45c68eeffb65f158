// The store of marble finds per room over runs: what the learner learns from.
//
// One JSON file (default $XDG_DATA_HOME/marblebot/finds.json, else
// ~/.local/share/marblebot/finds.json):
//   {"version": 1, "worlds": {"bigworld": {"runs": [
//      {"finds": {"6": 3, "12": 2}, "times": [12.4, 30.1, ...], "collected": 5, "total": 20,
//       "sim_time": 310.0, "policy": "q_learning", "order": [1, 6, ...]}, ...]}}}
// A run is appended when its mission has ended, so a crash mid-run loses that run only.
// Writes are atomic (a temporary file beside it, flushed, then renamed over it). A store
// that cannot be read or does not parse as this format is refused with InputError naming
// the file and the field, and is kept: a copy goes to <file>.corrupt-<n> and the file
// itself is never overwritten.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace marblebot::learning {

// The largest count (marbles, finds) a store holds: a bigger one makes the file corrupt.
inline constexpr int kStoreMaxCount = 1000000000;

struct RunRecord {
  std::map<int, int> finds;   // room label -> marbles collected there
  std::vector<double> times;  // s of sim time of each collection, in order
  int collected = 0;
  int total = 0;
  double sim_time = 0.0;
  std::string policy;  // the plan the mission was given ("" when it had none)
  std::vector<int> order;
};

class FindStore {
 public:
  // The default path (see the file comment); throws std::runtime_error with neither
  // XDG_DATA_HOME nor HOME set.
  static std::string defaultPath();
  // A missing file is an empty store. Throws InputError for an unreadable or corrupt one
  // (after keeping its copy).
  static FindStore load(const std::string& path);

  // Atomic: <path>.tmp-<pid>, then rename. Creates the folder. Throws std::runtime_error.
  void save(const std::string& path) const;

  const std::vector<RunRecord>& runs(const std::string& world) const;
  void addRun(const std::string& world, const RunRecord& run) { worlds_[world].push_back(run); }
  // Marbles found per room over every run of `world`.
  std::map<int, int> totals(const std::string& world) const;

 private:
  std::map<std::string, std::vector<RunRecord>> worlds_;
};

// The probability per room, as the seed's table 3: the share of finds in the room (the
// Dirichlet posterior mean, prior α_r = prior_strength × area_r / total area, so with no
// finds the density is uniform over the floor), divided by the room's area, normalised
// to sum to 1. `areas`: label -> m². Finds in rooms not in `areas` are ignored.
std::map<int, double> roomProbabilities(const std::map<int, int>& finds,
                                        const std::map<int, double>& areas, double prior_strength);

// The time of the ceil(fraction × total)-th collection, or a negative value if it never came.
double timeToFraction(const RunRecord& run, double fraction);

}  // namespace marblebot::learning
