#include "learning/find_store.h"

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "common/input_error.h"

namespace marblebot::learning {
namespace fs = std::filesystem;
namespace {

// A copy of a refused store that never replaces an earlier copy.
std::string keepCopy(const std::string& path) {
  for (int n = 1; n < 1000; ++n) {
    const std::string copy = path + ".corrupt-" + std::to_string(n);
    if (fs::exists(copy)) continue;
    std::error_code ec;
    fs::copy_file(path, copy, ec);
    return ec ? std::string() : copy;
  }
  return {};
}

[[noreturn]] void corrupt(const std::string& path, const std::string& field,
                          const std::string& what) {
  const std::string copy = keepCopy(path);
  throw InputError(path, field,
                   what + " (store refused and left as it is" +
                       (copy.empty() ? "" : "; a copy is in " + copy) + ")");
}

const nlohmann::json& member(const nlohmann::json& j, const char* key, const std::string& path,
                             const std::string& field) {
  if (!j.contains(key)) corrupt(path, field + "." + key, "missing");
  return j[key];
}

int wholeNumber(const nlohmann::json& j, const std::string& path, const std::string& field) {
  if (!j.is_number_integer() || j.get<long long>() < 0 || j.get<long long>() > kStoreMaxCount) {
    corrupt(path, field, "not a whole number ≥ 0");
  }
  return j.get<int>();
}

double finiteNumber(const nlohmann::json& j, const std::string& path, const std::string& field) {
  if (!j.is_number() || !std::isfinite(j.get<double>())) corrupt(path, field, "not a number");
  return j.get<double>();
}

RunRecord parseRun(const nlohmann::json& j, const std::string& path, const std::string& field) {
  if (!j.is_object()) corrupt(path, field, "not an object");
  RunRecord run;
  const auto& finds = member(j, "finds", path, field);
  if (!finds.is_object()) corrupt(path, field + ".finds", "not an object of room: count");
  for (const auto& [key, value] : finds.items()) {
    std::size_t used = 0;
    int room = 0;
    try {
      room = std::stoi(key, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != key.size()) corrupt(path, field + ".finds." + key, "not a room label");
    run.finds[room] = wholeNumber(value, path, field + ".finds." + key);
  }
  const auto& times = member(j, "times", path, field);
  if (!times.is_array()) corrupt(path, field + ".times", "not a list");
  for (std::size_t i = 0; i < times.size(); ++i) {
    run.times.push_back(finiteNumber(times[i], path, field + ".times[" + std::to_string(i) + "]"));
  }
  run.collected = wholeNumber(member(j, "collected", path, field), path, field + ".collected");
  run.total = wholeNumber(member(j, "total", path, field), path, field + ".total");
  run.sim_time = finiteNumber(member(j, "sim_time", path, field), path, field + ".sim_time");
  if (j.contains("policy")) {
    if (!j["policy"].is_string()) corrupt(path, field + ".policy", "not a string");
    run.policy = j["policy"].get<std::string>();
  }
  if (j.contains("order")) {
    if (!j["order"].is_array()) corrupt(path, field + ".order", "not a list");
    for (std::size_t i = 0; i < j["order"].size(); ++i) {
      run.order.push_back(
          wholeNumber(j["order"][i], path, field + ".order[" + std::to_string(i) + "]"));
    }
  }
  return run;
}

nlohmann::json runJson(const RunRecord& run) {
  nlohmann::json finds = nlohmann::json::object();
  for (const auto& [room, n] : run.finds) finds[std::to_string(room)] = n;
  return {{"finds", finds},     {"times", run.times},       {"collected", run.collected},
          {"total", run.total}, {"sim_time", run.sim_time}, {"policy", run.policy},
          {"order", run.order}};
}

}  // namespace

std::string FindStore::defaultPath() {
  if (const char* xdg = std::getenv("XDG_DATA_HOME"); xdg && *xdg)
    return std::string(xdg) + "/marblebot/finds.json";
  if (const char* home = std::getenv("HOME"); home && *home)
    return std::string(home) + "/.local/share/marblebot/finds.json";
  throw std::runtime_error("neither XDG_DATA_HOME nor HOME is set: give --store");
}

FindStore FindStore::load(const std::string& path) {
  FindStore store;
  std::error_code ec;
  if (!fs::exists(path, ec)) return store;
  if (!fs::is_regular_file(path, ec)) throw InputError(path, "", "not a file");
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot read the store");
  std::stringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path, "", "cannot read the store");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::parse_error& e) {
    corrupt(path, "", "not JSON (byte " + std::to_string(e.byte) + ")");
  } catch (const nlohmann::json::exception&) {  // out_of_range 406: a number beyond a double
    corrupt(path, "", "not JSON (a number out of range)");
  }
  if (!j.is_object()) corrupt(path, "", "not a JSON object");
  if (!j.contains("version") || j["version"] != 1) corrupt(path, "version", "not 1");
  const auto& worlds = member(j, "worlds", path, "");
  if (!worlds.is_object()) corrupt(path, "worlds", "not an object");
  for (const auto& [name, world] : worlds.items()) {
    const std::string field = "worlds." + name;
    if (!world.is_object()) corrupt(path, field, "not an object");
    const auto& runs = member(world, "runs", path, field);
    if (!runs.is_array()) corrupt(path, field + ".runs", "not a list");
    auto& into = store.worlds_[name];
    for (std::size_t i = 0; i < runs.size(); ++i) {
      into.push_back(parseRun(runs[i], path, field + ".runs[" + std::to_string(i) + "]"));
    }
  }
  return store;
}

void FindStore::save(const std::string& path) const {
  nlohmann::json worlds = nlohmann::json::object();
  for (const auto& [name, runs] : worlds_) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& run : runs) list.push_back(runJson(run));
    worlds[name] = {{"runs", list}};
  }
  const nlohmann::json j = {{"version", 1}, {"worlds", worlds}};
  const fs::path target(path);
  if (target.has_parent_path()) fs::create_directories(target.parent_path());
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << j.dump(1) << '\n';
    out.flush();
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw std::runtime_error(path + ": cannot write the store (" + tmp + ")");
    }
  }
  // The data is on disk before the rename makes it the store.
  if (FILE* f = std::fopen(tmp.c_str(), "r")) {
    ::fsync(fileno(f));
    std::fclose(f);
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw std::runtime_error(path + ": cannot replace the store: " + ec.message());
  }
}

const std::vector<RunRecord>& FindStore::runs(const std::string& world) const {
  static const std::vector<RunRecord> none;
  const auto it = worlds_.find(world);
  return it == worlds_.end() ? none : it->second;
}

std::map<int, int> FindStore::totals(const std::string& world) const {
  std::map<int, int> sum;
  for (const auto& run : runs(world)) {
    for (const auto& [room, n] : run.finds) sum[room] += n;
  }
  return sum;
}

std::map<int, double> roomProbabilities(const std::map<int, int>& finds,
                                        const std::map<int, double>& areas, double prior_strength) {
  double total_area = 0.0;
  for (const auto& [room, area] : areas) total_area += area;
  std::map<int, double> density;
  double sum = 0.0;
  for (const auto& [room, area] : areas) {
    const auto it = finds.find(room);
    const double n = it == finds.end() ? 0.0 : it->second;
    const double alpha = total_area > 0.0 ? prior_strength * area / total_area : 0.0;
    // The room's share of the finds is (n + α) / (finds + prior); the common denominator
    // goes in the normalisation below.
    const double share = n + alpha;
    density[room] = area > 0.0 ? share / area : 0.0;
    sum += density[room];
  }
  // No finds and no prior: nothing is known, every room alike.
  for (auto& [room, d] : density)
    d = sum > 0.0 ? d / sum : 1.0 / static_cast<double>(density.size());
  return density;
}

double timeToFraction(const RunRecord& run, double fraction) {
  const int needed = static_cast<int>(std::ceil(fraction * run.total - 1e-9));
  if (needed <= 0) return 0.0;
  if (static_cast<int>(run.times.size()) < needed) return -1.0;
  return run.times[needed - 1];
}

}  // namespace marblebot::learning
