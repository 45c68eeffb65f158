#include "common/yaml_fields.h"

#include <cmath>
#include <filesystem>

#include "common/input_error.h"

namespace marblebot {

YAML::Node parseYamlFile(const std::string& path) {
  if (!std::filesystem::exists(path)) throw InputError(path, "", "file does not exist");
  try {
    YAML::Node root = YAML::LoadFile(path);
    if (!root.IsMap()) throw InputError(path, "", "expected a YAML mapping at the top level");
    return root;
  } catch (const YAML::BadFile&) {
    throw InputError(path, "", "cannot open file");
  } catch (const YAML::ParserException& e) {
    throw InputError(path, "yaml",
                     "parse error at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

double readNumber(const YAML::Node& node, const std::string& file, const std::string& field) {
  if (!node) throw InputError(file, field, "missing");
  if (!node.IsScalar()) throw InputError(file, field, "expected a number");
  try {
    const double value = node.as<double>();
    if (!std::isfinite(value)) throw InputError(file, field, "expected a finite number");
    return value;
  } catch (const YAML::Exception&) {
    throw InputError(file, field, "expected a number, got '" + node.Scalar() + "'");
  }
}

int readInt(const YAML::Node& node, const std::string& file, const std::string& field) {
  const double value = readNumber(node, file, field);
  if (value != std::floor(value) || std::fabs(value) > 1e9) {
    throw InputError(file, field, "expected an integer, got '" + node.Scalar() + "'");
  }
  return static_cast<int>(value);
}

std::vector<double> readNumbers(const YAML::Node& node, const std::string& file,
                                const std::string& field, std::size_t count) {
  if (!node) throw InputError(file, field, "missing");
  if (!node.IsSequence() || node.size() != count) {
    throw InputError(file, field, "expected a list of " + std::to_string(count) + " numbers");
  }
  std::vector<double> values;
  for (std::size_t i = 0; i < count; ++i) {
    values.push_back(readNumber(node[i], file, field + "[" + std::to_string(i) + "]"));
  }
  return values;
}

std::string readString(const YAML::Node& node, const std::string& file, const std::string& field) {
  if (!node || !node.IsScalar() || node.Scalar().empty()) {
    throw InputError(file, field, "expected a file name");
  }
  return node.Scalar();
}

void rejectUnknownKeys(const YAML::Node& node, const std::set<std::string>& known,
                       const std::string& file, const std::string& prefix) {
  for (const auto& entry : node) {
    const std::string key = entry.first.Scalar();
    if (!known.contains(key)) throw InputError(file, prefix + key, "unknown key");
  }
}

}  // namespace marblebot
