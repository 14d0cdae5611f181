#include "json_patch.hpp"

#include "lightpack/error.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cstring>

namespace lightpack {

using Json = nlohmann::ordered_json;

namespace {

// Where a value lies in the text: [begin, end), and for containers where each child lies.
struct Span {
  std::size_t begin = 0, end = 0;
  bool isObject = false, isArray = false;
  std::vector<std::string> keys;
  std::vector<std::size_t> keyBegins;  // object members: where each key's opening quote is
  std::vector<Span> children;          // members' values, or elements
};

// A scanner for text that nlohmann already accepted: it only records where things are.
class Scanner {
 public:
  explicit Scanner(std::string_view text) : text_(text) {}
  Span value() {
    skipSpace();
    Span span;
    span.begin = at_;
    const char c = peek();
    if (c == '{') container(span, '}', true);
    else if (c == '[') container(span, ']', false);
    else if (c == '"') stringToken();
    else while (at_ < text_.size() && !std::strchr(",]} \t\r\n", text_[at_])) ++at_;
    span.end = at_;
    return span;
  }

 private:
  char peek() const { return at_ < text_.size() ? text_[at_] : '\0'; }
  void skipSpace() {
    while (at_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[at_]))) ++at_;
  }
  std::string stringToken() {
    const std::size_t start = ++at_;
    while (at_ < text_.size() && text_[at_] != '"') at_ += text_[at_] == '\\' ? 2 : 1;
    const std::string raw(text_.substr(start, at_ - start));
    ++at_;
    return Json::parse("\"" + raw + "\"").get<std::string>();  // unescaped
  }
  void container(Span& span, char close, bool object) {
    span.isObject = object;
    span.isArray = !object;
    ++at_;
    skipSpace();
    while (peek() != close) {
      if (object) {
        span.keyBegins.push_back(at_);
        span.keys.push_back(stringToken());
        skipSpace();
        ++at_;  // ':'
      }
      span.children.push_back(value());
      skipSpace();
      if (peek() == ',') ++at_, skipSpace();
    }
    ++at_;
  }
  std::string_view text_;
  std::size_t at_ = 0;
};

const Span* child(const Span& parent, const JsonPath::value_type& step) {
  if (const auto* key = std::get_if<std::string>(&step)) {
    if (!parent.isObject) return nullptr;
    for (std::size_t i = 0; i < parent.keys.size(); ++i) {
      if (parent.keys[i] == *key) return &parent.children[i];
    }
    return nullptr;
  }
  const std::size_t index = std::get<std::size_t>(step);
  return parent.isArray && index < parent.children.size() ? &parent.children[index] : nullptr;
}

std::size_t childIndex(const Span& parent, const JsonPath::value_type& step) {
  if (const auto* key = std::get_if<std::string>(&step)) {
    for (std::size_t i = 0; i < parent.keys.size(); ++i) {
      if (parent.keys[i] == *key) return i;
    }
  }
  return std::get<std::size_t>(step);
}

std::string describe(const JsonPath& path) {
  std::string out;
  for (const auto& step : path) {
    if (const auto* key = std::get_if<std::string>(&step)) out += (out.empty() ? "" : ".") + *key;
    else out += fmt::format("[{}]", std::get<std::size_t>(step));
  }
  return out;
}

// The whitespace that begins the line holding byte `at`.
std::string indentOf(std::string_view text, std::size_t at) {
  const std::size_t lineStart = text.rfind('\n', at == 0 ? 0 : at - 1);
  const std::size_t from = lineStart == std::string_view::npos ? 0 : lineStart + 1;
  std::size_t end = from;
  while (end < at && (text[end] == ' ' || text[end] == '\t')) ++end;
  return std::string(text.substr(from, end - from));
}

// Where child i of `parent` starts: its key for a member, its value for an element.
std::size_t startOf(const Span& parent, std::size_t i) {
  return parent.isObject ? parent.keyBegins[i] : parent.children[i].begin;
}

std::string replaced(std::string_view text, std::size_t begin, std::size_t end, std::string_view with) {
  std::string out(text.substr(0, begin));
  out += with;
  out += text.substr(end);
  return out;
}

// Adds `entry` (a "key": value member or an element) after the last child of `parent`, in the
// layout its siblings use: a new line with their indentation, or ", " on one line.
std::string appended(std::string_view text, const Span& parent, const std::string& entry, const Json& whole) {
  if (parent.children.empty()) return replaced(text, parent.begin, parent.end, oneLineJson(whole));
  const std::size_t last = parent.children.size() - 1;
  const std::size_t first = startOf(parent, 0);
  const bool multiLine = text.substr(parent.begin, first - parent.begin).find('\n') != std::string_view::npos;
  const std::string separator = multiLine ? ",\n" + indentOf(text, startOf(parent, last)) : ", ";
  return replaced(text, parent.children[last].end, parent.children[last].end, separator + entry);
}

// Removes child i of `parent` with the separator that joins it to its neighbours.
std::string erased(std::string_view text, const Span& parent, std::size_t i) {
  const std::size_t n = parent.children.size();
  if (i > 0) return replaced(text, parent.children[i - 1].end, parent.children[i].end, "");
  if (n > 1) return replaced(text, startOf(parent, 0), startOf(parent, 1), "");
  return replaced(text, startOf(parent, 0), parent.children[0].end, "");
}

std::string applyOne(std::string_view text, const JsonEdit& edit) {
  const Span root = Scanner(text).value();
  const Span* parent = &root;
  for (std::size_t k = 0; k + 1 < edit.path.size(); ++k) {
    const Span* next = child(*parent, edit.path[k]);
    if (!next) {
      if (edit.erase) return std::string(text);  // nothing there to remove
      // A missing object on the way: add it, holding the rest of the path (keys only).
      Json nested = edit.value;
      for (std::size_t m = edit.path.size() - 1; m > k; --m) {
        const auto* key = std::get_if<std::string>(&edit.path[m]);
        if (!key) throw Error(fmt::format("{}: no such element", describe(edit.path)));
        nested = Json{{*key, nested}};
      }
      return applyOne(text, JsonEdit{JsonPath(edit.path.begin(), edit.path.begin() + static_cast<std::ptrdiff_t>(k) + 1),
                                     nested, false});
    }
    parent = next;
  }
  const auto& last = edit.path.back();
  if (const Span* target = child(*parent, last)) {
    if (edit.erase) return erased(text, *parent, childIndex(*parent, last));
    return replaced(text, target->begin, target->end, oneLineJson(edit.value));
  }
  if (edit.erase) return std::string(text);
  if (const auto* key = std::get_if<std::string>(&last)) {
    if (!parent->isObject) throw Error(fmt::format("{} is not an object", describe(edit.path)));
    return appended(text, *parent, Json(*key).dump() + ": " + oneLineJson(edit.value), Json{{*key, edit.value}});
  }
  if (!parent->isArray || std::get<std::size_t>(last) != parent->children.size()) {
    throw Error(fmt::format("{}: no such element to replace or append", describe(edit.path)));
  }
  return appended(text, *parent, oneLineJson(edit.value), Json::array({edit.value}));
}

void diff(const Json& before, const Json& after, JsonPath& path, std::vector<JsonEdit>& edits) {
  if (before == after) return;
  if (before.is_object() && after.is_object()) {
    for (const auto& [key, value] : after.items()) {
      path.emplace_back(key);
      if (before.contains(key)) diff(before[key], value, path, edits);
      else edits.push_back({path, value, false});
      path.pop_back();
    }
    for (const auto& [key, value] : before.items()) {
      if (!after.contains(key)) {
        path.emplace_back(key);
        edits.push_back({path, {}, true});
        path.pop_back();
      }
    }
    return;
  }
  const auto holdsObjects = [](const Json& a) { return a.is_array() && !a.empty() && a.front().is_object(); };
  if (before.is_array() && after.is_array() && (holdsObjects(before) || holdsObjects(after))) {
    const std::size_t common = std::min(before.size(), after.size());
    for (std::size_t i = 0; i < after.size(); ++i) {
      path.emplace_back(i);
      if (i < common) diff(before[i], after[i], path, edits);
      else edits.push_back({path, after[i], false});
      path.pop_back();
    }
    for (std::size_t i = before.size(); i-- > after.size();) {
      path.emplace_back(i);
      edits.push_back({path, {}, true});
      path.pop_back();
    }
    return;
  }
  edits.push_back({path, after, false});
}

}  // namespace

std::vector<JsonEdit> jsonDiff(const Json& before, const Json& after) {
  std::vector<JsonEdit> edits;
  JsonPath path;
  diff(before, after, path, edits);
  return edits;
}

std::string applyJsonEdits(std::string_view text, const std::vector<JsonEdit>& edits) {
  std::string out(text);
  for (const JsonEdit& edit : edits) {
    if (edit.path.empty()) throw Error("a JSON edit needs a path");
    out = applyOne(out, edit);  // re-scanned each time: edits never see stale offsets
  }
  return out;
}

std::string oneLineJson(const Json& value) {
  if (value.is_object()) {
    std::string out = "{ ";
    bool first = true;
    for (const auto& [key, v] : value.items()) {
      out += (first ? "" : ", ") + Json(key).dump() + ": " + oneLineJson(v);
      first = false;
    }
    return value.empty() ? "{}" : out + " }";
  }
  if (value.is_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < value.size(); ++i) out += (i ? ", " : "") + oneLineJson(value[i]);
    return out + "]";
  }
  return value.dump();
}

}  // namespace lightpack
