// docs/architecture.md is kept true to the tree: its "to add X, touch these files" lists for a command, a metric and
// a dataset layout are checked against every command, metric and layout there is, and its module table's "may use"
// column against cmake/modules.cmake. Each test fails, naming the entry, when the doc and the tree disagree.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace vprbench {
namespace {

namespace fs = std::filesystem;

#ifdef VPRBENCH_SOURCE_DIR
const fs::path kRoot = VPRBENCH_SOURCE_DIR;

std::string read_all(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The text of the doc's "**<title>**" entry, up to the next entry or heading.
std::string doc_entry(const std::string& doc, const std::string& title) {
  const auto start = doc.find("**" + title + "**");
  if (start == std::string::npos) return {};
  auto end = doc.find("\n**", start + 1);
  end = std::min(end, doc.find("\n## ", start + 1));
  return doc.substr(start, end == std::string::npos ? std::string::npos : end - start);
}

// The backticked paths under src/ of an entry, "{h,cc}" expanded.
std::vector<std::string> doc_paths(const std::string& entry) {
  std::vector<std::string> out;
  const std::regex path("`(src/vprbench/[^`]+)`");
  for (std::sregex_iterator it(entry.begin(), entry.end(), path), end; it != end; ++it) {
    const std::string p = (*it)[1];
    const auto brace = p.find(".{h,cc}");
    if (brace == std::string::npos) {
      out.push_back(p);
    } else {
      out.push_back(p.substr(0, brace) + ".h");
      out.push_back(p.substr(0, brace) + ".cc");
    }
  }
  return out;
}

std::string with_name(std::string path, const std::string& placeholder, const std::string& name) {
  for (auto at = path.find(placeholder); at != std::string::npos; at = path.find(placeholder))
    path.replace(at, placeholder.size(), name);
  return path;
}

// Every instance must have each file of the entry: a file named with the placeholder exists for it, and a file
// without one exists and names `mention` (its declaration or table line).
void expect_entry_holds(const std::string& title, const std::string& placeholder, const std::vector<std::string>& names,
                        const std::function<std::string(const std::string&)>& mention) {
  const std::string entry = doc_entry(read_all(kRoot / "docs" / "architecture.md"), title);
  ASSERT_FALSE(entry.empty()) << "docs/architecture.md has no entry **" << title << "**";
  const auto paths = doc_paths(entry);
  ASSERT_FALSE(paths.empty()) << title;
  ASSERT_FALSE(names.empty()) << title;
  for (const auto& name : names) {
    for (const auto& path : paths) {
      if (path.find("_test.cc") != std::string::npos) continue;  // tests are named as each prefers
      const fs::path file = kRoot / with_name(path, placeholder, name);
      if (path.find(placeholder) != std::string::npos) {
        EXPECT_TRUE(fs::is_regular_file(file)) << title << " '" << name << "': the doc names " << file << ", absent";
      } else {
        ASSERT_TRUE(fs::is_regular_file(file)) << title << ": the doc names " << file << ", absent";
        EXPECT_NE(read_all(file).find(mention(name)), std::string::npos)
            << title << " '" << name << "': " << file << " does not name " << mention(name);
      }
    }
  }
}

std::vector<std::string> matches(const std::string& text, const std::string& pattern) {
  std::vector<std::string> out;
  const std::regex re(pattern);
  for (std::sregex_iterator it(text.begin(), text.end(), re), end; it != end; ++it) out.push_back((*it)[1]);
  return out;
}

TEST(ArchitectureDoc, TheCommandEntryHoldsForEveryCommand) {
  const std::string commands = read_all(kRoot / "src/vprbench/cli/commands.cc");
  const auto names = matches(commands, R"(add_(\w+)_command\(app, actions\(\)\))");
  EXPECT_GE(names.size(), 20u);
  expect_entry_holds("A command", "<name>", names, [](const std::string& name) { return "add_" + name + "_command("; });
  // Each file defines its command, and README.md's command table has a row for it.
  const std::string readme = read_all(kRoot / "README.md");
  for (const auto& name : names) {
    const std::string source = read_all(kRoot / "src/vprbench/cli" / (name + "_command.cc"));
    // The file's first subcommand is the command itself (make-dataset's own subcommands come after it).
    const auto subs = matches(source, R"rx(add_subcommand\(\s*"([a-z0-9-]+)")rx");
    ASSERT_FALSE(subs.empty()) << name;
    EXPECT_NE(readme.find("| `vprbench " + subs.front()), std::string::npos)
        << "README.md has no row for vprbench " << subs.front();
  }
}

TEST(ArchitectureDoc, TheDatasetLayoutEntryHoldsForEveryLayout) {
  const std::string entries = read_all(kRoot / "src/vprbench/dataset/formats/entries.h");
  const auto names = matches(entries, R"(DatasetLayout (\w+)_layout\(\);)");
  EXPECT_GE(names.size(), 7u);
  expect_entry_holds("A dataset layout", "<name>", names, [](const std::string& name) { return name + "_layout()"; });
  // The pipeline names no layout: each layout's ground truth and notes are its own.
  for (const auto& entry : fs::directory_iterator(kRoot / "src/vprbench/pipeline")) {
    const std::string text = read_all(entry.path());
    for (const char* layout : {"\"gmberton\"", "\"msls\"", "\"gps-csv\"", "\"frame-aligned\"", "\"dbstruct-mat\""})
      EXPECT_EQ(text.find(layout), std::string::npos) << entry.path() << " names the layout " << layout;
    EXPECT_EQ(text.find("dynamic_cast"), std::string::npos) << entry.path();
  }
}

TEST(ArchitectureDoc, TheMetricEntryNamesTheFilesEveryMetricUses) {
  // Every metric of the table has its field in Metrics and its row in the table: the files the entry names, read
  // through the MetricId enum.
  const std::string table_h = read_all(kRoot / "src/vprbench/results/metric_table.h");
  const auto enum_start = table_h.find("enum class MetricId {");
  ASSERT_NE(enum_start, std::string::npos);
  const auto ids = matches(table_h.substr(enum_start, table_h.find("};", enum_start) - enum_start), R"(\b(k[A-Z]\w*))");
  EXPECT_GE(ids.size(), 14u);
  // Each metric file compute_metrics calls has its .h and .cc, as the entry says.
  const std::string metrics_cc = read_all(kRoot / "src/vprbench/metrics/metrics.cc");
  std::vector<std::string> files;
  for (const auto& name : matches(metrics_cc, R"(#include "vprbench/metrics/(\w+)\.h")"))
    if (name != "metrics" && name != "query_outcome") files.push_back(name);  // the latter: a type, no metric
  EXPECT_GE(files.size(), 4u);
  expect_entry_holds("A metric", "<metric>", files, [](const std::string&) { return "Metric"; });
  const std::string table_cc = read_all(kRoot / "src/vprbench/results/metric_table.cc");
  for (const auto& id : ids)
    EXPECT_NE(table_cc.find("MetricId::" + id), std::string::npos) << id << " has no row in metric_table.cc";
}

// The module table's "may use" column is cmake/modules.cmake's list, module by module.
TEST(ArchitectureDoc, TheModuleTableIsTheLayering) {
  const std::string cmake = read_all(kRoot / "cmake/modules.cmake");
  std::map<std::string, std::set<std::string>> allowed;
  const std::regex rule(R"re(set\(VPRBENCH_ALLOWED_(\w+) "?([a-z ]*)"?\))re");
  for (std::sregex_iterator it(cmake.begin(), cmake.end(), rule), end; it != end; ++it) {
    std::istringstream words((*it)[2].str());
    auto& set = allowed[(*it)[1]];
    for (std::string w; words >> w;) set.insert(w);
  }
  ASSERT_GE(allowed.size(), 13u);
  const std::string doc = read_all(kRoot / "docs" / "architecture.md");
  std::size_t rows = 0;
  const std::regex row(R"(\n\| `(\w+)/` \|[^\n]*\| ([^|\n]*) \|)");
  for (std::sregex_iterator it(doc.begin(), doc.end(), row), end; it != end; ++it) {
    const std::string module = (*it)[1];
    std::set<std::string> listed;
    std::string cell = (*it)[2];
    if (cell != "—") {
      std::replace(cell.begin(), cell.end(), ',', ' ');
      std::istringstream words(cell);
      for (std::string w; words >> w;) listed.insert(w);
    }
    ASSERT_TRUE(allowed.count(module)) << module << " is in the doc's table, not in cmake/modules.cmake";
    EXPECT_EQ(listed, allowed[module]) << "docs/architecture.md's row of " << module;
    ++rows;
  }
  EXPECT_EQ(rows, allowed.size()) << "every module has a row";
}
#endif

}  // namespace
}  // namespace vprbench
