// The one reader of the project's hand-written YAML files (the simulator's, the
// controller's and perception's configs, worlds, world layouts), with one rule for keys it
// does not know: an unknown key is an error naming the file and the key
// ("sim.yaml: drive.max_linaer: unknown key"), never silently ignored, because a typo
// would otherwise run with the default and nobody would notice.
//
// A ConfigMap is one mapping of the file: each key is read (or allowed) by name, then
// finish() rejects every key that was not. Sections are ConfigMaps of their own, each
// finished by the reader that knows its keys.
#pragma once

#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <set>
#include <string>
#include <vector>

namespace marblebot {

class ConfigMap {
 public:
  // The top level of the YAML file `path`: a missing file, a parse error or a top level
  // that is not a mapping is an InputError; an empty file is an empty mapping.
  static ConfigMap load(const std::string& path);
  // `node` (a mapping, or null/undefined for an empty one) of `file`, whose keys are
  // named `prefix` + key in errors ("drive." + "max_linear").
  ConfigMap(YAML::Node node, std::string file, std::string prefix);

  const std::string& file() const { return file_; }
  // The full name of `key` for messages: prefix + key.
  std::string field(const std::string& key) const { return prefix_ + key; }

  // Whether `key` is present (it counts as known either way).
  bool has(const std::string& key);
  // The raw node at `key` (undefined when absent); the key counts as known.
  YAML::Node node(const std::string& key);
  // The mapping at `key` as a section (empty when absent or null); anything else there
  // is an InputError ("expected a mapping").
  ConfigMap section(const std::string& key);
  // Keys this file may carry that the reader ignores on purpose.
  void allow(std::initializer_list<const char*> keys);

  // Optional fields: `*value` is left alone when the key is absent; a wrong type is an
  // InputError naming the field.
  void read(const std::string& key, double* value);
  void read(const std::string& key, int* value);
  void read(const std::string& key, bool* value);
  void read(const std::string& key, std::string* value);  // a non-empty scalar
  // Required fields: a missing key is an InputError ("missing").
  double number(const std::string& key);
  int integer(const std::string& key);
  std::string text(const std::string& key);
  std::vector<double> numbers(const std::string& key, std::size_t count);

  // The rule: every key of this mapping must have been read, looked at or allowed.
  void finish() const;

 private:
  YAML::Node node_;
  std::string file_;
  std::string prefix_;
  std::set<std::string> known_;
};

}  // namespace marblebot
