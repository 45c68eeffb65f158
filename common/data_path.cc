#include "common/data_path.h"

#include <cstdlib>
#include <system_error>

#include "common/input_error.h"

namespace marblebot {
namespace fs = std::filesystem;

namespace {

std::optional<fs::path> environmentDir(const char* name) {
  const char* value = std::getenv(name);
  if (value == nullptr || *value == '\0') return std::nullopt;
  return fs::path(value);
}

std::optional<std::string> firstExisting(const std::vector<fs::path>& folders,
                                         const std::string& relative) {
  for (const fs::path& folder : folders) {
    const fs::path candidate = folder / relative;
    std::error_code error;
    if (fs::exists(candidate, error)) return candidate.lexically_normal().string();
  }
  return std::nullopt;
}

}  // namespace

fs::path executableDir() {
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  return error ? fs::path() : exe.parent_path();
}

std::vector<fs::path> dataSearchPath() {
  std::vector<fs::path> folders;
  if (auto dir = environmentDir("MARBLEBOT_DATA_DIR")) folders.push_back(*dir);
  const fs::path exe = executableDir();
  if (!exe.empty()) {
    folders.push_back(exe / ".." / "share" / "marblebot");
    folders.push_back(exe / ".." / "..");
  }
  return folders;
}

std::optional<std::string> findDataFile(const std::string& relative) {
  return firstExisting(dataSearchPath(), relative);
}

std::string dataFile(const std::string& relative) {
  if (auto found = findDataFile(relative)) return *found;
  std::string searched;
  for (const fs::path& folder : dataSearchPath()) {
    searched += (searched.empty() ? "" : ", ") + folder.lexically_normal().string();
  }
  throw InputError(relative, "",
                   "data file not found in " + (searched.empty() ? "(nowhere)" : searched) +
                       " (set MARBLEBOT_DATA_DIR or pass the file)");
}

std::optional<std::string> findSharedFile(const std::string& relative) {
  std::vector<fs::path> folders;
  if (auto dir = environmentDir("MARBLEBOT_SHARED_DIR")) folders.push_back(*dir);
  const fs::path exe = executableDir();
  if (!exe.empty()) {
    folders.push_back(exe / ".." / "share" / "marblebot" / "shared");
    folders.push_back(exe / ".." / ".." / ".." / "shared");
  }
  return firstExisting(folders, relative);
}

}  // namespace marblebot
