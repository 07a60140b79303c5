// The documentation against the code: README.md and docs/*.md say what the program does.
// - docs/config.md's config reference is exactly what `aif config` prints for the defaults;
// - docs/outputs.md lists the columns of steps.csv in order and every key of summary.json, and
//   docs/evaluation.md every key of an `aif eval` run's files, as the CLI writes them;
// - README.md's command table has one row per subcommand of `aif --help`, its quick start names
//   the test command CI runs, it stays short and links every docs/ page;
// - every relative link and image in README.md and docs/*.md points at a file (and heading) that
//   exists.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "aif/config_io.hpp"
#include "cli_fixture.hpp"

namespace aif {
namespace {

using testing::slurp;
namespace fs = std::filesystem;

const fs::path kSource = AIF_SOURCE_DIR;

std::string page(const std::string& rel) {
  const std::string text = slurp(kSource / rel);
  EXPECT_FALSE(text.empty()) << rel << " not found or empty";
  return text;
}

// Whether `text` mentions `name` as inline code: `name`.
bool mentions(const std::string& text, const std::string& name) {
  return text.find("`" + name + "`") != std::string::npos;
}

// The top-level keys of a JSON object.
std::vector<std::string> keys_of(const nlohmann::json& j) {
  std::vector<std::string> keys;
  for (auto it = j.begin(); it != j.end(); ++it) keys.push_back(it.key());
  return keys;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// ---- the config reference --------------------------------------------------------------------

TEST(Docs, ConfigReferenceIsCurrent) {
  const std::string doc = page("docs/config.md");
  const std::string begin = "<!-- BEGIN aif config -->\n```yaml\n";
  const size_t at = doc.find(begin);
  ASSERT_NE(at, std::string::npos) << "docs/config.md has no config reference block";
  const size_t from = at + begin.size();
  const size_t to = doc.find("```\n<!-- END aif config -->", from);
  ASSERT_NE(to, std::string::npos) << "docs/config.md: the config reference block is not closed";
  const std::string documented = doc.substr(from, to - from);
  const std::string actual = config_to_yaml(Config{});
  if (documented != actual) {
    // Name the first line that differs rather than dumping both texts.
    std::istringstream a(documented), b(actual);
    std::string la, lb;
    int line = 0;
    while (std::getline(a, la) && std::getline(b, lb) && la == lb) ++line;
    ADD_FAILURE() << "docs/config.md config reference is stale at line " << line + 1
                  << ":\n  docs: " << la << "\n  aif config: " << lb
                  << "\nrun scripts/update-readme.sh";
  }
  // One copy only: the reference lives in docs/config.md, not (also) in the README.
  EXPECT_EQ(page("README.md").find("<!-- BEGIN aif config -->"), std::string::npos)
      << "README.md has a second copy of the config reference; it lives in docs/config.md";
}

// ---- what the CLI writes ---------------------------------------------------------------------

class DocsCli : public testing::CliFixture {
 protected:
  DocsCli() : CliFixture("aif_docs_") {}
};

TEST_F(DocsCli, OutputsPageListsStepsCsvColumnsAndSummaryKeys) {
  // A plant change at step 0 makes summary.json carry its fault keys too.
  const testing::CliResult r =
      run("run --max-steps 2 --no-calibrate --quiet --set faults.plant_change_step=0 --out " +
          (dir_ / "run").string());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string doc = page("docs/outputs.md");

  const std::string csv = slurp(dir_ / "run" / "steps.csv");
  const std::string header = csv.substr(0, csv.find('\n'));
  ASSERT_FALSE(header.empty());
  // The documented list is the inline code span that starts with the first two columns.
  const size_t at = doc.find("`step,t,");
  ASSERT_NE(at, std::string::npos) << "docs/outputs.md does not list the steps.csv columns";
  const size_t end = doc.find('`', at + 1);
  ASSERT_NE(end, std::string::npos);
  EXPECT_EQ(doc.substr(at + 1, end - at - 1), header)
      << "docs/outputs.md's steps.csv columns differ from what aif run writes";

  const nlohmann::json summary = nlohmann::json::parse(slurp(dir_ / "run" / "summary.json"));
  for (const std::string& key : keys_of(summary))
    EXPECT_TRUE(mentions(doc, key)) << "docs/outputs.md does not mention summary.json's `" << key
                                    << "`";
}

TEST_F(DocsCli, EvaluationPageListsTheKeysOfARunFolder) {
  const fs::path out = dir_ / "eval";
  const testing::CliResult r =
      run("eval --episodes 1 --scenes default --jobs 1 --max-steps 2 --no-calibrate --quiet --out " +
          out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string doc = page("docs/evaluation.md");
  const std::string jsonl = slurp(out / "episodes.jsonl");
  const std::map<std::string, nlohmann::json> files = {
      {"episodes.jsonl", nlohmann::json::parse(jsonl.substr(0, jsonl.find('\n')))},
      {"run.json", nlohmann::json::parse(slurp(out / "run.json"))},
      {"summary.json", nlohmann::json::parse(slurp(out / "summary.json"))}};
  for (const auto& [file, j] : files) {
    ASSERT_TRUE(j.is_object()) << file;
    for (const std::string& key : keys_of(j))
      EXPECT_TRUE(mentions(doc, key))
          << "docs/evaluation.md does not mention " << file << "'s `" << key << "`";
  }
}

// The subcommands `aif --help` lists.
std::set<std::string> cli_subcommands(const std::string& help) {
  std::set<std::string> names;
  bool in = false;
  for (const std::string& line : lines_of(help)) {
    if (line.rfind("Subcommands:", 0) == 0) {
      in = true;
      continue;
    }
    if (!in) continue;
    static const std::regex row(R"(^  ([a-z][a-z-]*)\s)");
    std::smatch m;
    if (std::regex_search(line, m, row)) names.insert(m[1]);
  }
  return names;
}

TEST_F(DocsCli, ReadmeCommandTableHasEverySubcommand) {
  const testing::CliResult r = run("--help");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::set<std::string> cli = cli_subcommands(r.out);
  ASSERT_GE(cli.size(), 5u) << "could not read the subcommands from aif --help:\n" << r.out;

  std::set<std::string> table;
  static const std::regex row(R"(^\| `aif ([a-z][a-z-]*)[ `])");
  for (const std::string& line : lines_of(page("README.md"))) {
    std::smatch m;
    if (std::regex_search(line, m, row)) table.insert(m[1]);
  }
  for (const std::string& name : cli)
    EXPECT_TRUE(table.count(name)) << "README.md's command table has no row for `aif " << name
                                   << "`";
  // A build without the renderer has no view/render; any other row must be a real subcommand.
  for (const std::string& name : table)
    if (!cli.count("render") && (name == "view" || name == "render")) continue;
    else EXPECT_TRUE(cli.count(name)) << "README.md documents `aif " << name
                                      << "`, which aif --help does not list";
}

// ---- the README's shape ----------------------------------------------------------------------

TEST(Docs, ReadmeIsShortAndKeepsTheQuickStart) {
  const std::string readme = page("README.md");
  const size_t lines = lines_of(readme).size();
  EXPECT_LE(lines, 250u) << "README.md is " << lines
                         << " lines; move details into a docs/ page and link it";
  // The two quick-start commands; .ci/run runs the README's test command first.
  for (const std::string script : {"scripts/run-default.sh", "scripts/test.sh"}) {
    EXPECT_NE(readme.find("\n" + script + " "), std::string::npos)
        << "README.md's quick start does not start a line with " << script;
    const fs::perms p = fs::status(kSource / script).permissions();
    EXPECT_NE(p & fs::perms::owner_exec, fs::perms::none) << script << " is missing or not executable";
  }
  EXPECT_NE(page(".ci/run").find("\nscripts/test.sh\n"), std::string::npos)
      << ".ci/run no longer runs the README's test command scripts/test.sh";
}

TEST(Docs, ReadmeLinksEveryDocsPage) {
  const std::string readme = page("README.md");
  int pages = 0;
  for (const auto& e : fs::directory_iterator(kSource / "docs")) {
    if (e.path().extension() != ".md") continue;
    ++pages;
    const std::string name = e.path().filename().string();
    EXPECT_NE(readme.find("](docs/" + name), std::string::npos)
        << "README.md does not link docs/" << name;
  }
  EXPECT_GE(pages, 1) << "no docs/*.md pages";
}

// ---- links ------------------------------------------------------------------------------------

// The text without fenced code blocks and inline code, where brackets are not links.
std::string prose(const std::string& text) {
  std::string out;
  bool fenced = false;
  for (const std::string& line : lines_of(text)) {
    if (line.rfind("```", 0) == 0) {
      fenced = !fenced;
      out += '\n';
      continue;
    }
    if (!fenced) out += std::regex_replace(line, std::regex("`[^`]*`"), "code") + '\n';
  }
  return out;
}

// GitHub's anchors of a page's headings: lower case, punctuation dropped, spaces as hyphens, a
// repeated heading suffixed -1, -2, ...
std::set<std::string> anchors(const std::string& text) {
  std::set<std::string> out;
  std::map<std::string, int> seen;
  bool fenced = false;
  for (const std::string& line : lines_of(text)) {
    if (line.rfind("```", 0) == 0) fenced = !fenced;
    if (fenced || line.empty() || line[0] != '#') continue;
    const size_t start = line.find_first_not_of('#');
    if (start == std::string::npos || line[start] != ' ') continue;
    std::string slug;
    for (const char c : line.substr(start + 1)) {
      const auto u = static_cast<unsigned char>(c);
      if (std::isalnum(u)) slug += static_cast<char>(std::tolower(u));
      else if (c == ' ' || c == '-') slug += '-';
      else if (c == '_') slug += '_';
    }
    const int n = seen[slug]++;
    out.insert(n == 0 ? slug : slug + "-" + std::to_string(n));
  }
  return out;
}

TEST(Docs, RelativeLinksAndImagesResolve) {
  std::vector<fs::path> files = {kSource / "README.md"};
  for (const auto& e : fs::directory_iterator(kSource / "docs"))
    if (e.path().extension() == ".md") files.push_back(e.path());
  static const std::regex link(R"(\]\(([^()\s]+)\))");
  int checked = 0;
  for (const fs::path& file : files) {
    const std::string text = slurp(file);
    const std::string rel = fs::relative(file, kSource).string();
    const std::string body = prose(text);
    for (auto it = std::sregex_iterator(body.begin(), body.end(), link);
         it != std::sregex_iterator(); ++it) {
      const std::string target = (*it)[1];
      if (target.find("://") != std::string::npos || target.rfind("mailto:", 0) == 0) continue;
      ++checked;
      const size_t hash = target.find('#');
      const std::string path = target.substr(0, hash);
      const fs::path resolved = path.empty() ? file : file.parent_path() / path;
      if (!fs::exists(resolved)) {
        ADD_FAILURE() << rel << ": link " << target << " points at a missing file";
        continue;
      }
      if (hash == std::string::npos) continue;
      const std::string anchor = target.substr(hash + 1);
      EXPECT_TRUE(resolved.extension() == ".md" && anchors(slurp(resolved)).count(anchor))
          << rel << ": link " << target << " names no heading of " << resolved.filename();
    }
  }
  EXPECT_GE(checked, 20) << "found suspiciously few links";
}

}  // namespace
}  // namespace aif
