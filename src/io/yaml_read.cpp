#include "io/yaml_read.hpp"

#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <string_view>
#include <vector>

#include "aif/error.hpp"

namespace aif::io {

namespace {

// yaml-cpp tags a plain (unquoted) scalar "?" and a quoted one "!": only plain scalars may be
// numbers or booleans.
bool is_plain_scalar(const YAML::Node& node) { return node.IsScalar() && node.Tag() == "?"; }

std::string quoted(const std::string& s) {
  // Escaped so the text stays on one line and reads back as the same string.
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c == '\n' ? std::string("\\n") : std::string(1, c);
  }
  return out + "\"";
}

// The documents of a stream, counted without building them: at most two are read.
//
// yaml-cpp 0.7 (Debian 12's) never consumes a token that cannot start a node (a ',' outside a
// flow collection): each further document it reads is an empty one at the same place, so
// YAML::LoadAll never ends and fills the memory. Such a document is a lone null that sits
// neither at the end of the stream nor on a document marker; it is reported as the error it is.
struct DocumentCount {
  int documents = 0;
  std::optional<YAML::Mark> stuck_at;  // the token the parser could not consume
};

class DocumentCounter : public YAML::EventHandler {
 public:
  int documents = 0;
  int events_in_document = 0;
  std::optional<YAML::Mark> lone_null;  // the current document's only event, when it is a null

  void OnDocumentStart(const YAML::Mark&) override {
    ++documents;
    events_in_document = 0;
    lone_null.reset();
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override {
    if (++events_in_document == 1) lone_null = mark;
  }
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override { another_event(); }
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {
    another_event();
  }
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    another_event();
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    another_event();
  }
  void OnMapEnd() override {}

 private:
  void another_event() {
    ++events_in_document;
    lone_null.reset();
  }
};

DocumentCount count_documents(const std::string& text) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentCounter counter;
  DocumentCount count;
  while (count.documents < 2 && parser.HandleNextDocument(counter)) {
    count.documents = counter.documents;
    if (counter.lone_null && counter.lone_null->pos >= 0 && static_cast<size_t>(counter.lone_null->pos) < text.size()) {
      const std::string_view at = std::string_view(text).substr(static_cast<size_t>(counter.lone_null->pos));
      const bool on_marker = at.substr(0, 3) == "---" || at.substr(0, 3) == "...";
      // A lone null before a marker or the end is an empty document; anywhere else it is the
      // parser stopping short (in the first document as in the second).
      if (!on_marker && count.documents == 2) count.stuck_at = counter.lone_null;
    }
  }
  return count;
}

}  // namespace

YAML::Node parse_yaml(const std::string& text, const std::string& source) {
  try {
    // The documents are counted first, so that a second one (after "---") is refused rather
    // than silently ignored; then the one document is loaded.
    const DocumentCount count = count_documents(text);
    if (count.stuck_at)
      throw InputError(source + ": malformed YAML at line " + std::to_string(count.stuck_at->line + 1) +
                       ", column " + std::to_string(count.stuck_at->column + 1) + ": unexpected '" +
                       std::string(1, text[count.stuck_at->pos]) + "'");
    if (count.documents > 1)
      throw InputError(source + ": holds two or more YAML documents (separated by ---); expected one");
    return count.documents == 0 ? YAML::Node() : YAML::Load(text);
  } catch (const YAML::Exception& e) {
    // e.what() repeats the position in yaml-cpp's own words; e.msg is only the reason.
    throw InputError(source + ": malformed YAML at line " + std::to_string(e.mark.line + 1) +
                     ", column " + std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
}

std::optional<double> read_number(const YAML::Node& node) {
  if (!is_plain_scalar(node)) return std::nullopt;
  std::string_view s = node.Scalar();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (s == ".nan" || s == ".NaN" || s == ".NAN") return std::numeric_limits<double>::quiet_NaN();
  for (std::string_view inf : {".inf", ".Inf", ".INF"}) {
    if (s == inf || (s.size() == inf.size() + 1 && s.substr(1) == inf && s[0] == '+')) return kInf;
    if (s.size() == inf.size() + 1 && s.substr(1) == inf && s[0] == '-') return -kInf;
  }
  // from_chars would also take "nan", "inf" and "infinity", which YAML reads as strings.
  if (s.empty() || s.find_first_not_of("0123456789+-.eE") != std::string_view::npos)
    return std::nullopt;
  if (s.front() == '+') s.remove_prefix(1);
  double x = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return x;
}

std::optional<long long> read_integer(const YAML::Node& node) {
  if (!is_plain_scalar(node)) return std::nullopt;
  std::string_view s = node.Scalar();
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  long long x = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return x;
}

std::optional<bool> read_bool(const YAML::Node& node) {
  if (!is_plain_scalar(node)) return std::nullopt;
  const std::string& s = node.Scalar();
  if (s == "true" || s == "True" || s == "TRUE") return true;
  if (s == "false" || s == "False" || s == "FALSE") return false;
  return std::nullopt;
}

std::optional<std::array<double, 2>> read_pair(const YAML::Node& node) {
  if (!node.IsSequence() || node.size() != 2) return std::nullopt;
  std::array<double, 2> pair{};
  for (std::size_t i = 0; i < 2; ++i) {
    const auto x = read_number(node[i]);
    if (!x || !std::isfinite(*x)) return std::nullopt;
    pair[i] = *x;
  }
  return pair;
}

std::string describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsMap()) return "a map";
  if (node.IsSequence()) {
    bool flat = node.size() <= 6;
    for (const auto& item : node) flat = flat && !item.IsMap() && !item.IsSequence();
    if (!flat) return "a list of " + std::to_string(node.size()) + " items";
    std::string out = "[";
    for (std::size_t i = 0; i < node.size(); ++i) (out += i ? ", " : "") += describe(node[i]);
    return out + "]";
  }
  if (read_number(node) || read_bool(node)) return node.Scalar();
  return quoted(node.Scalar());
}

std::string format_yaml_string(const std::string& s) {
  // Plain only for a word that YAML cannot read as anything but a string.
  const bool word =
      !s.empty() && std::isalpha(static_cast<unsigned char>(s[0])) &&
      std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isalnum(c) || c == '_'; });
  static const std::set<std::string> reserved = {"true",  "True", "TRUE", "false", "False",
                                                 "FALSE", "null", "Null", "NULL"};
  return word && !reserved.count(s) ? s : quoted(s);
}

std::string format_short(double x) {
  if (std::isnan(x)) return ".nan";
  if (std::isinf(x)) return x > 0 ? ".inf" : "-.inf";
  char buf[64];
  // Without a precision argument to_chars gives the shortest text that reads back exactly.
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, ec == std::errc() ? end : buf);
}

std::string format_yaml_number(double x) {
  std::string s = format_short(x);
  if (std::isfinite(x) && s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

std::string format_yaml_pair(const std::array<double, 2>& p) {
  std::string out = "[";
  out += format_yaml_number(p[0]);
  out += ", ";
  out += format_yaml_number(p[1]);
  return out += "]";
}

}  // namespace aif::io
