#include "control/fuzzy_engine.h"

#include <fl/Headers.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/input_error.h"

namespace marblebot::control {
namespace {

// FuzzyLite's messages span several lines (with a stack trace in debug builds); the
// error we print must be one line.
std::string oneLine(std::string text) {
  if (auto pos = text.find("\n{at"); pos != std::string::npos) text.resize(pos);
  std::replace(text.begin(), text.end(), '\n', ' ');
  std::replace(text.begin(), text.end(), '\t', ' ');
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

// FuzzyLite drops a rule it cannot parse (logging to stdout) and accepts a term with
// missing parameters; both would change behaviour silently, so they are errors here.
void checkRules(const std::string& path, fl::Engine& engine) {
  for (std::size_t b = 0; b < engine.numberOfRuleBlocks(); ++b) {
    fl::RuleBlock* block = engine.getRuleBlock(b);
    for (std::size_t i = 0; i < block->numberOfRules(); ++i) {
      fl::Rule* rule = block->getRule(i);
      if (rule->isLoaded()) continue;
      std::string reason = "cannot be loaded";
      try {
        rule->load(&engine);
      } catch (const fl::Exception& e) {
        reason = oneLine(e.getWhat());
      }
      if (!rule->isLoaded()) {
        throw InputError(path, "RuleBlock: " + block->getName(),
                         "rule '" + rule->getText() + "': " + reason);
      }
    }
  }
}

void checkVariable(const std::string& path, const std::string& kind, const fl::Variable& v) {
  const std::string field = kind + ": " + v.getName();
  if (!std::isfinite(v.getMinimum()) || !std::isfinite(v.getMaximum()) ||
      v.getMinimum() >= v.getMaximum()) {
    throw InputError(path, field, "range must be two finite numbers, min < max");
  }
  for (std::size_t t = 0; t < v.numberOfTerms(); ++t) {
    const fl::Term* term = v.getTerm(t);
    // FuzzyLite fills missing parameters with nan (and some terms then answer 0).
    if (term->parameters().find("nan") != std::string::npos) {
      throw InputError(path, field + ": term " + term->getName(),
                       "parameters missing or invalid for " + term->className() + " ('" +
                           term->parameters() + "')");
    }
    for (int k = 0; k <= 4; ++k) {
      const double x = v.getMinimum() + k * (v.getMaximum() - v.getMinimum()) / 4.0;
      if (std::isnan(term->membership(x))) {
        throw InputError(path, field + ": term " + term->getName(),
                         "membership is not a number (parameters '" + term->parameters() +
                             "' missing or invalid for " + term->className() + ")");
      }
    }
  }
}

}  // namespace

std::unique_ptr<fl::Engine> loadFllEngine(const std::string& path) {
  // FuzzyLite's own "file not found" names neither errno nor the cause; check first.
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError(path, "", "cannot read the FuzzyLite engine: no such file");
  }
  std::ifstream probe(path);
  if (!probe) throw InputError(path, "", "cannot read the FuzzyLite engine: permission denied");

  fl::fuzzylite::setLogging(false);  // FuzzyLite logs to stdout; we report instead
  std::unique_ptr<fl::Engine> engine;
  try {
    engine.reset(fl::FllImporter().fromFile(path));
  } catch (const fl::Exception& e) {
    throw InputError(path, "", "FuzzyLite cannot parse the engine: " + oneLine(e.getWhat()));
  } catch (const std::exception& e) {
    throw InputError(path, "", "FuzzyLite cannot parse the engine: " + oneLine(e.what()));
  }
  std::string status;
  if (!engine->isReady(&status)) {
    throw InputError(path, "", "FuzzyLite engine not ready: " + oneLine(status));
  }
  checkRules(path, *engine);
  for (std::size_t i = 0; i < engine->numberOfInputVariables(); ++i) {
    checkVariable(path, "InputVariable", *engine->getInputVariable(i));
  }
  for (std::size_t i = 0; i < engine->numberOfOutputVariables(); ++i) {
    checkVariable(path, "OutputVariable", *engine->getOutputVariable(i));
  }
  return engine;
}

FuzzyEngine::FuzzyEngine(const std::string& path, const std::vector<std::string>& inputs,
                         const std::vector<std::string>& outputs)
    : path_(path), engine_(loadFllEngine(path)) {
  for (const auto& name : inputs) {
    if (!engine_->hasInputVariable(name)) {
      throw InputError(path, "InputVariable: " + name, "missing (the controller feeds this input)");
    }
    inputs_.push_back(engine_->getInputVariable(name));
  }
  for (const auto& name : outputs) {
    if (!engine_->hasOutputVariable(name)) {
      throw InputError(path, "OutputVariable: " + name,
                       "missing (the controller reads this output)");
    }
    outputs_.push_back(engine_->getOutputVariable(name));
  }
}

FuzzyEngine::~FuzzyEngine() = default;
FuzzyEngine::FuzzyEngine(FuzzyEngine&&) noexcept = default;
FuzzyEngine& FuzzyEngine::operator=(FuzzyEngine&&) noexcept = default;

void FuzzyEngine::setInput(std::size_t index, double value) { inputs_.at(index)->setValue(value); }

void FuzzyEngine::process() { engine_->process(); }

double FuzzyEngine::output(std::size_t index) const { return outputs_.at(index)->getValue(); }

}  // namespace marblebot::control
