// docs/config.md's config reference is exactly what `aif config` prints for the defaults.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "aif/config_io.hpp"

namespace aif {
namespace {

TEST(Docs, ConfigReferenceIsCurrent) {
  std::ifstream f(std::string(AIF_SOURCE_DIR) + "/docs/config.md");
  ASSERT_TRUE(f) << "docs/config.md not found";
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string readme = ss.str();
  const std::string begin = "<!-- BEGIN aif config -->\n```yaml\n";
  const size_t at = readme.find(begin);
  ASSERT_NE(at, std::string::npos);
  const size_t from = at + begin.size();
  const size_t to = readme.find("```\n<!-- END aif config -->", from);
  ASSERT_NE(to, std::string::npos);
  const std::string documented = readme.substr(from, to - from);
  const std::string actual = config_to_yaml(Config{});
  if (documented != actual) {
    // Name the first line that differs rather than dumping both texts.
    std::istringstream a(documented), b(actual);
    std::string la, lb;
    int line = 0;
    while (std::getline(a, la) && std::getline(b, lb) && la == lb) ++line;
    ADD_FAILURE() << "docs/config.md config reference is stale at line " << line + 1 << ":\n  docs: "
                  << la << "\n  aif config: " << lb << "\nrun scripts/update-readme.sh";
  }
}

}  // namespace
}  // namespace aif
