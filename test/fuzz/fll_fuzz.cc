// libFuzzer: a FuzzyLite .fll engine, loaded as marblebot-control loads its engine (the
// file, FuzzyLite's isReady(), every input and output the controller binds by name), then
// evaluated once on a few feature values: an engine that loads must also run.
#include <fl/Headers.h>

#include "control/controller.h"
#include "control/fuzzy_engine.h"
#include "test/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace ctl = marblebot::control;
  const std::string path = marblebot::fuzz::writeScratch("fuzz.fll", data, size);
  marblebot::fuzz::onlyInputErrors("fll engine", [&] { (void)ctl::loadFllEngine(path); });
  marblebot::fuzz::onlyInputErrors("fll controller", [&] {
    ctl::ControllerConfig config;
    config.engine_path = path;
    ctl::FuzzyController controller(config);
    ctl::ScanFeatures scan;
    scan.obstacle_distance = 1.0;
    scan.front = 2.0;
    ctl::GoalFeatures goal;
    goal.distance = 3.0;
    goal.bearing = 0.5;
    (void)controller.evaluate(scan, goal);
    goal.marble = true;
    (void)controller.evaluate(scan, goal);
  });
  return 0;
}
