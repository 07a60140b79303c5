// Frozen evaluation suites: finding a suite's folder, reading its manifest strictly (unknown
// keys and bad values are errors naming the key) and its scene files (see include/aif/suite.hpp).
#include "aif/suite.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <set>

#include "aif/error.hpp"
#include "aif/files.hpp"
#include "aif/nearest_name.hpp"
#include "aif/scene_io.hpp"
#include "io/yaml_read.hpp"

namespace aif {

namespace fs = std::filesystem;

namespace {

constexpr const char* kManifest = "suite.yaml";

// The running executable's folder ("" if the system will not say).
fs::path executable_folder() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

// A family's name is a plain word (its folder and file names): letters, digits, '-' and '_'.
bool is_family_name(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_')) return false;
  return true;
}

class ManifestReader {
 public:
  explicit ManifestReader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw InputError(source_ + ": " + key + ": " + what);
  }

  // The keys of `map` are among `allowed`, each once; `required` are there.
  void keys(const YAML::Node& map, const std::string& path, const std::vector<std::string>& allowed,
            const std::vector<std::string>& required) const {
    std::set<std::string> seen;
    for (const auto& item : map) {
      const std::string name = item.first.IsScalar() ? item.first.Scalar() : "?";
      const std::string key = path.empty() ? name : path + "." + name;
      if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
        std::string list;
        for (const auto& a : allowed) (list += list.empty() ? "" : ", ") += a;
        fail(key, "unknown key" + did_you_mean(name, allowed) + " (expected " + list + ")");
      }
      if (!seen.insert(name).second) fail(key, "given twice");
    }
    for (const std::string& r : required)
      if (!seen.count(r)) fail(path.empty() ? r : path + "." + r, "missing");
  }

  std::vector<uint64_t> seeds(const YAML::Node& node, const std::string& key) const {
    const auto bad = [&] {
      fail(key, "expected a list of distinct non-negative integers, got " + io::describe(node));
    };
    if (!node.IsSequence() || node.size() == 0) bad();
    std::vector<uint64_t> out;
    for (const auto& item : node) {
      const auto x = io::read_integer(item);
      if (!x || *x < 0) bad();
      if (std::find(out.begin(), out.end(), static_cast<uint64_t>(*x)) != out.end()) bad();
      out.push_back(static_cast<uint64_t>(*x));
    }
    return out;
  }

 private:
  std::string source_;
};

}  // namespace

std::string find_suite(const std::string& spec) {
  std::error_code ec;
  if (fs::is_regular_file(fs::path(spec) / kManifest, ec)) return spec;
  std::vector<fs::path> roots;
  if (const char* env = std::getenv("AIF_SUITES"); env && *env) roots.push_back(env);
  roots.push_back("suites");
  if (const fs::path exe = executable_folder(); !exe.empty()) roots.push_back(exe.parent_path() / "suites");
  // A name only: a path that is not a suite folder is not looked up elsewhere.
  if (spec.find('/') == std::string::npos && is_family_name(spec))
    for (const fs::path& root : roots)
      if (fs::is_regular_file(root / spec / kManifest, ec)) return (root / spec).string();
  std::string looked;
  for (const fs::path& root : roots) (looked += looked.empty() ? "" : ", ") += (root / spec).string();
  throw InputError("--suite " + spec + ": no suite of that name or folder with " + kManifest +
                   " (looked in " + spec + ", " + looked + ")");
}

Suite load_suite(const std::string& spec, const Config& config, const std::vector<std::string>& only) {
  Suite suite;
  suite.folder = find_suite(spec);
  const std::string source = (fs::path(suite.folder) / kManifest).string();
  const std::string text = read_file(source);
  suite.manifest_digest = fnv1a64_hex(text);
  const ManifestReader r(source);
  const YAML::Node root = io::parse_yaml(text, source);
  if (!root.IsMap()) r.fail("(top level)", "expected a map {suite, families}, got " + io::describe(root));
  r.keys(root, "", {"suite", "families"}, {"suite", "families"});
  if (!root["suite"].IsScalar() || !is_family_name(root["suite"].Scalar()))
    r.fail("suite", "expected the suite's name (a plain word), got " + io::describe(root["suite"]));
  suite.name = root["suite"].Scalar();
  const YAML::Node list = root["families"];
  if (!list.IsSequence() || list.size() == 0)
    r.fail("families", "expected a list of {family, scene_seeds, episode_seeds}, got " + io::describe(list));
  std::set<std::string> names;
  for (size_t k = 0; k < list.size(); ++k) {
    const std::string key = "families[" + std::to_string(k) + "]";
    const YAML::Node item = list[k];
    if (!item.IsMap()) r.fail(key, "expected a map {family, scene_seeds, episode_seeds}, got " + io::describe(item));
    r.keys(item, key, {"family", "scene_seeds", "episode_seeds"}, {"family", "scene_seeds", "episode_seeds"});
    SuiteFamily f;
    if (!item["family"].IsScalar() || !is_family_name(item["family"].Scalar()))
      r.fail(key + ".family", "expected a family's name (a plain word), got " + io::describe(item["family"]));
    f.name = item["family"].Scalar();
    if (!names.insert(f.name).second) r.fail(key + ".family", f.name + " is listed twice");
    f.scene_seeds = r.seeds(item["scene_seeds"], key + ".scene_seeds");
    f.episode_seeds = r.seeds(item["episode_seeds"], key + ".episode_seeds");
    suite.families.push_back(std::move(f));
  }
  for (const std::string& name : only)
    if (!names.count(name)) {
      std::string known;
      for (const SuiteFamily& f : suite.families) (known += known.empty() ? "" : ", ") += f.name;
      throw InputError("--families: " + name + ": not a family of suite " + suite.name + " (" + known + ")");
    }
  if (!only.empty())
    std::erase_if(suite.families, [&](const SuiteFamily& f) {
      return std::find(only.begin(), only.end(), f.name) == only.end();
    });

  std::string listing;  // every scene's name and digest, for the suite's one scenes digest
  for (const SuiteFamily& f : suite.families)
    for (uint64_t seed : f.scene_seeds) {
      SuiteScene s;
      s.family = f.name;
      s.file = f.name + "/" + f.name + "-" + std::to_string(seed) + ".yaml";
      s.seed = seed;
      const std::string path = (fs::path(suite.folder) / s.file).string();
      const std::string bytes = read_file(path);
      s.digest = fnv1a64_hex(bytes);
      s.scene = parse_scene_yaml(bytes, path);
      validate_scene(s.scene, config, path);
      listing += s.file + " " + s.digest + "\n";
      const int index = static_cast<int>(suite.scenes.size());
      for (uint64_t e : f.episode_seeds) suite.episodes.push_back({index, e});
      suite.scenes.push_back(std::move(s));
    }
  suite.scenes_digest = fnv1a64_hex(listing);
  return suite;
}

}  // namespace aif
