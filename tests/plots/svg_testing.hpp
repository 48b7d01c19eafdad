// Checks on the SVG the pictures write, shared by the plots/ and cli/ tests.
#pragma once

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

namespace mrta::test {

// True when every element opened is closed in order: enough to catch a broken
// writer (an unescaped '<' or a missing end tag) without an XML library.
inline ::testing::AssertionResult well_formed_svg(const std::string& svg) {
  if (!svg.starts_with("<svg ")) return ::testing::AssertionFailure() << "does not start with <svg";
  std::vector<std::string> open;
  for (std::size_t i = svg.find('<'); i != std::string::npos; i = svg.find('<', i + 1)) {
    const std::size_t end = svg.find('>', i);
    if (end == std::string::npos) return ::testing::AssertionFailure() << "unclosed tag at " << i;
    const std::string tag = svg.substr(i + 1, end - i - 1);
    if (tag.empty()) return ::testing::AssertionFailure() << "empty tag at " << i;
    if (tag.back() == '/') continue;
    if (tag.front() == '/') {
      if (open.empty() || open.back() != tag.substr(1))
        return ::testing::AssertionFailure() << "</" << tag.substr(1) << "> does not close <"
                                             << (open.empty() ? "" : open.back()) << "> at " << i;
      open.pop_back();
    } else {
      const std::string name = tag.substr(0, tag.find_first_of(" \n"));
      if (name.find_first_of("<&\"") != std::string::npos) return ::testing::AssertionFailure() << "bad tag " << name;
      open.push_back(name);
    }
  }
  if (!open.empty()) return ::testing::AssertionFailure() << "<" << open.back() << "> never closed";
  // Text between tags holds no raw '&' other than entities.
  for (auto at = svg.find('&'); at != std::string::npos; at = svg.find('&', at + 1)) {
    bool entity = false;
    for (const char* name : {"amp;", "lt;", "gt;", "quot;"}) entity |= svg.compare(at + 1, std::strlen(name), name) == 0;
    if (!entity) return ::testing::AssertionFailure() << "unescaped & at " << at;
  }
  return ::testing::AssertionSuccess();
}

// How many times `part` occurs in `text`.
inline std::size_t count_of(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (auto at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

}  // namespace mrta::test
