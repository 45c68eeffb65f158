#include "common/config_file.h"

#include <filesystem>

#include "common/input_error.h"
#include "common/yaml_fields.h"

namespace marblebot {

ConfigMap ConfigMap::load(const std::string& path) {
  if (!std::filesystem::exists(path)) throw InputError(path, "", "file does not exist");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::ParserException& e) {
    throw InputError(path, "yaml",
                     "parse error at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  } catch (const YAML::Exception& e) {
    throw InputError(path, "", std::string("cannot read: ") + e.what());
  }
  if (!root.IsNull() && !root.IsMap()) {
    throw InputError(path, "", "expected a YAML mapping at the top level");
  }
  return ConfigMap(root, path, "");
}

ConfigMap::ConfigMap(YAML::Node node, std::string file, std::string prefix)
    : node_(std::move(node)), file_(std::move(file)), prefix_(std::move(prefix)) {
  if (node_ && !node_.IsNull() && !node_.IsMap()) {
    const std::string name = prefix_.empty() ? "" : prefix_.substr(0, prefix_.size() - 1);
    throw InputError(file_, name, "expected a mapping");
  }
}

bool ConfigMap::has(const std::string& key) {
  known_.insert(key);
  return node_.IsMap() && node_[key] && !node_[key].IsNull();
}

YAML::Node ConfigMap::node(const std::string& key) {
  known_.insert(key);
  if (!node_.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  return node_[key];
}

ConfigMap ConfigMap::section(const std::string& key) {
  return ConfigMap(node(key), file_, field(key) + ".");
}

void ConfigMap::allow(std::initializer_list<const char*> keys) {
  for (const char* key : keys) known_.insert(key);
}

void ConfigMap::read(const std::string& key, double* value) {
  if (has(key)) *value = readNumber(node(key), file_, field(key));
}

void ConfigMap::read(const std::string& key, int* value) {
  if (has(key)) *value = readInt(node(key), file_, field(key));
}

void ConfigMap::read(const std::string& key, bool* value) {
  if (!has(key)) return;
  const YAML::Node n = node(key);
  bool parsed = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, parsed)) {
    throw InputError(file_, field(key), "expected true or false, got '" + n.Scalar() + "'");
  }
  *value = parsed;
}

void ConfigMap::read(const std::string& key, std::string* value) {
  if (!has(key)) return;
  const YAML::Node n = node(key);
  if (!n.IsScalar() || n.Scalar().empty()) {
    throw InputError(file_, field(key), "expected a non-empty string");
  }
  *value = n.Scalar();
}

double ConfigMap::number(const std::string& key) {
  return readNumber(node(key), file_, field(key));
}

int ConfigMap::integer(const std::string& key) { return readInt(node(key), file_, field(key)); }

std::string ConfigMap::text(const std::string& key) {
  return readString(node(key), file_, field(key));
}

std::vector<double> ConfigMap::numbers(const std::string& key, std::size_t count) {
  return readNumbers(node(key), file_, field(key), count);
}

void ConfigMap::finish() const {
  if (node_.IsMap()) rejectUnknownKeys(node_, known_, file_, prefix_);
}

}  // namespace marblebot
