// Finding the project's data files (worlds, FuzzyLite engines, configs) from a binary, with
// no source-tree path compiled in, so a build tree can move and an installed binary works.
// The rule, first existing file wins (docs/architecture.md "Data files"):
//   1. $MARBLEBOT_DATA_DIR/<relative>, when that variable is set;
//   2. <exe>/../share/marblebot/<relative>: an installed tree (prefix/bin, prefix/share),
//      and the build tree, whose build/share/marblebot links to the source folders
//      (common/CMakeLists.txt), wherever the build folder is;
//   3. <exe>/../../<relative>: the source tree around build/bin (a build tree whose links
//      were removed, or a binary copied into another project checkout's build/bin).
// <exe> is the running executable's folder, from /proc/self/exe.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace marblebot {

// The folders searched, in order, for `relative` (rule 1 only when the variable is set).
std::vector<std::filesystem::path> dataSearchPath();
// The first existing <folder>/<relative> of dataSearchPath(), if any.
std::optional<std::string> findDataFile(const std::string& relative);
// As findDataFile, else an InputError naming `relative` and the folders searched.
std::string dataFile(const std::string& relative);

// The shared reference data beside the project (../shared, DESIGN.md):
// $MARBLEBOT_SHARED_DIR/<relative>, else <exe>/../share/marblebot/shared/<relative> (the
// build tree's link), else <exe>/../../../shared/<relative>.
std::optional<std::string> findSharedFile(const std::string& relative);

// The running executable's folder (/proc/self/exe); empty if it cannot be read.
std::filesystem::path executableDir();

}  // namespace marblebot
