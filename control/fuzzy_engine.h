// A FuzzyLite engine loaded from an .fll file, checked once at load time so that a bad
// file is a one-line InputError (file + FuzzyLite's reason) instead of a runtime surprise.
// Inputs and outputs are bound by name up front; each step is then index-based.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace fl {
class Engine;
class InputVariable;
class OutputVariable;
}  // namespace fl

namespace marblebot::control {

class FuzzyEngine {
 public:
  // Loads `path`, checks FuzzyLite's isReady() and that every named input and output
  // exists. Throws InputError(path, ...) with FuzzyLite's reason on any failure.
  FuzzyEngine(const std::string& path, const std::vector<std::string>& inputs,
              const std::vector<std::string>& outputs);
  ~FuzzyEngine();
  FuzzyEngine(FuzzyEngine&&) noexcept;
  FuzzyEngine& operator=(FuzzyEngine&&) noexcept;

  const std::string& path() const { return path_; }
  // Values are clamped to the variable's range when the .fll locks it.
  void setInput(std::size_t index, double value);
  void process();
  // NaN when no rule fired and the variable's default is nan.
  double output(std::size_t index) const;

  fl::Engine& engine() { return *engine_; }
  const fl::Engine& engine() const { return *engine_; }

 private:
  std::string path_;
  std::unique_ptr<fl::Engine> engine_;
  std::vector<fl::InputVariable*> inputs_;
  std::vector<fl::OutputVariable*> outputs_;
};

// Loads any .fll file and checks isReady(), without binding variables (for tools).
std::unique_ptr<fl::Engine> loadFllEngine(const std::string& path);

}  // namespace marblebot::control
