#include "physics/scene/JsonPrescan.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <set>
#include <vector>

#include "physics/scene/SceneError.h"

namespace tether {

namespace {

class Prescan {
 public:
  Prescan(std::string_view text, const std::string& file) : text_(text), file_(file) {}

  void run() {
    while (at_ < text_.size()) {
      const char c = text_[at_];
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
        ++at_;
      } else if (c == '{' || c == '[') {
        beginValue();
        if (int(stack_.size()) >= maxJsonDepth) {
          fail("nested more than " + std::to_string(maxJsonDepth) + " levels deep (a scene needs a few)");
        }
        stack_.push_back({c == '[', -1, "", {}, c == '{'});
        ++at_;
      } else if (c == '}' || c == ']') {
        if (stack_.empty() || stack_.back().isArray != (c == ']')) return;  // the parser's to report
        stack_.pop_back();
        ++at_;
      } else if (c == ':') {
        if (stack_.empty() || stack_.back().isArray) return;
        stack_.back().expectingKey = false;
        ++at_;
      } else if (c == ',') {
        if (!stack_.empty() && !stack_.back().isArray) stack_.back().expectingKey = true;
        ++at_;
      } else if (c == '"') {
        std::string content;
        if (!readString(content)) return;
        if (!stack_.empty() && !stack_.back().isArray && stack_.back().expectingKey) {
          Container& object = stack_.back();
          object.key = content;
          if (!object.keys.insert(content).second) {
            throw SceneError(file_, path(), "given twice in the same object (JSON would keep only the last)");
          }
        } else {
          beginValue();
        }
      } else if (c == '-' || (c >= '0' && c <= '9')) {
        beginValue();
        const size_t start = at_;
        while (at_ < text_.size() && (std::string_view("+-.eE0123456789").find(text_[at_]) != std::string_view::npos)) ++at_;
        const std::string number(text_.substr(start, at_ - start));
        errno = 0;
        const double value = std::strtod(number.c_str(), nullptr);
        if (errno == ERANGE && std::isinf(value)) {
          at_ = start;
          fail("the number " + (number.size() > 24 ? number.substr(0, 21) + "..." : number) +
               " is too large for a double (at most about 1.8e308)");
        }
      } else if (c >= 'a' && c <= 'z') {  // true, false, null
        beginValue();
        while (at_ < text_.size() && text_[at_] >= 'a' && text_[at_] <= 'z') ++at_;
      } else {
        return;  // not JSON: the parser says where
      }
    }
  }

 private:
  struct Container {
    bool isArray;
    int index;        // of the current element, for arrays
    std::string key;  // the current key, for objects
    std::set<std::string> keys;
    bool expectingKey;
  };

  void beginValue() {
    if (!stack_.empty() && stack_.back().isArray) ++stack_.back().index;
  }

  // A string from the quote at at_ to its closing quote (escapes kept as written).
  bool readString(std::string& content) {
    ++at_;
    while (at_ < text_.size() && text_[at_] != '"') {
      if (text_[at_] == '\\') content += text_[at_++];
      if (at_ < text_.size()) content += text_[at_++];
    }
    if (at_ >= text_.size()) return false;
    ++at_;
    return true;
  }

  // The path of the current field; at most `parts` containers deep ("..." after them).
  std::string path(size_t parts = size_t(maxJsonDepth)) const {
    std::string text;
    for (size_t i = 0; i < stack_.size(); ++i) {
      if (i == parts) return text + "...";
      const Container& c = stack_[i];
      if (c.isArray) {
        if (c.index >= 0) text += "[" + std::to_string(c.index) + "]";
      } else if (!c.key.empty()) {
        text += (text.empty() ? "" : ".") + c.key;
      }
    }
    return text;
  }

  [[noreturn]] void fail(const std::string& problem) const {
    const std::string where = path(4);
    throw SceneError(file_, where.empty() ? lineAndColumn(text_, at_) : where + " (" + lineAndColumn(text_, at_) + ")",
                     problem);
  }

  std::string_view text_;
  const std::string& file_;
  size_t at_ = 0;
  std::vector<Container> stack_;
};

}  // namespace

std::string lineAndColumn(std::string_view text, size_t byteOffset) {
  size_t line = 1, column = 1;
  for (size_t i = 0; i < std::min(byteOffset, text.size()); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

void prescanJson(std::string_view text, const std::string& fileLabel) { Prescan(text, fileLabel).run(); }

}  // namespace tether
