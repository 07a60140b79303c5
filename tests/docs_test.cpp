// README.md's config reference is exactly what `aif config` prints for the defaults.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "aif/config_io.hpp"

namespace aif {
namespace {

TEST(Docs, ReadmeConfigReferenceIsCurrent) {
  std::ifstream f(std::string(AIF_SOURCE_DIR) + "/README.md");
  ASSERT_TRUE(f) << "README.md not found";
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string readme = ss.str();
  const std::string begin = "<!-- BEGIN aif config -->\n```yaml\n";
  const size_t at = readme.find(begin);
  ASSERT_NE(at, std::string::npos);
  const size_t from = at + begin.size();
  const size_t to = readme.find("```\n<!-- END aif config -->", from);
  ASSERT_NE(to, std::string::npos);
  EXPECT_EQ(readme.substr(from, to - from), config_to_yaml(Config{}))
      << "run scripts/update-readme.sh";
}

}  // namespace
}  // namespace aif
