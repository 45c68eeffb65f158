// Reading hand-written YAML files field by field: every failure is an InputError that
// names the file and the field ("world.yaml: origin[1]: expected a number, got 'north'").
#pragma once

#include <yaml-cpp/yaml.h>

#include <set>
#include <string>
#include <vector>

namespace marblebot {

// Loads a YAML file whose top level is a mapping.
YAML::Node parseYamlFile(const std::string& path);

double readNumber(const YAML::Node& node, const std::string& file, const std::string& field);
int readInt(const YAML::Node& node, const std::string& file, const std::string& field);
std::vector<double> readNumbers(const YAML::Node& node, const std::string& file,
                                const std::string& field, std::size_t count);
// A non-empty scalar, e.g. a file name.
std::string readString(const YAML::Node& node, const std::string& file, const std::string& field);

// Typos in a hand-written file should fail loudly, not be ignored: InputError(file,
// prefix + key, "unknown key") for the first key not in `known` (the rule of
// common/config_file.h, which readers use through ConfigMap::finish).
void rejectUnknownKeys(const YAML::Node& node, const std::set<std::string>& known,
                       const std::string& file, const std::string& prefix);

}  // namespace marblebot
