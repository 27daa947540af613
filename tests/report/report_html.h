#pragma once
// Reading an HTML report back in tests: its JSON meta block and its base64 blobs (docs/report.md "File layout"),
// and writing one to a string or expecting an InputError.
#include <gtest/gtest.h>

#include <cstring>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "homap/error.h"
#include "homap/report.h"

namespace homap::test {

using nlohmann::json;

inline std::vector<unsigned char> base64_decode(const std::string& text) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
  };
  EXPECT_EQ(text.size() % 4, 0u);
  std::vector<unsigned char> out;
  for (size_t i = 0; i + 4 <= text.size(); i += 4) {
    int q[4];
    for (int k = 0; k < 4; ++k) q[k] = text[i + k] == '=' ? 0 : value(text[i + k]);
    for (int k = 0; k < 4; ++k) EXPECT_GE(q[k], 0) << "bad base64 character at " << i + k;
    const unsigned w = (unsigned(q[0]) << 18) | (unsigned(q[1]) << 12) | (unsigned(q[2]) << 6) | unsigned(q[3]);
    out.push_back((unsigned char)(w >> 16));
    if (text[i + 2] != '=') out.push_back((unsigned char)(w >> 8));
    if (text[i + 3] != '=') out.push_back((unsigned char)w);
  }
  return out;
}

/// The text content of <script ... id="ID" ...>...</script>.
inline std::string script_content(const std::string& html, const std::string& id) {
  const size_t at = html.find("id=\"" + id + "\"");
  if (at == std::string::npos) return "";
  const size_t start = html.find('>', at) + 1, end = html.find("</script>", start);
  return html.substr(start, end - start);
}

inline json report_meta(const std::string& html) {
  std::string text = script_content(html, "homap-meta");
  text = std::regex_replace(text, std::regex("<\\\\/"), "</");
  return json::parse(text);
}

template <class T>
std::vector<T> blob(const std::string& html, const json& desc) {
  const auto bytes = base64_decode(script_content(html, desc.at("id").get<std::string>()));
  std::vector<T> values(bytes.size() / sizeof(T));
  EXPECT_EQ(values.size() * sizeof(T), bytes.size());
  std::memcpy(values.data(), bytes.data(), values.size() * sizeof(T));
  EXPECT_EQ(values.size(), desc.at("count").get<size_t>());
  return values;
}

/// A result for two nu x nv grid tori (test::grid_torus) with the identity map and the longitude (i, 0) and
/// meridian (0, j) as both bases.
inline json torus_identity_result(int nu, int nv) {
  std::vector<Index> longitude, meridian;
  for (int i = 0; i < nu; ++i) longitude.push_back(i * nv);
  for (int j = 0; j < nv; ++j) meridian.push_back(j);
  const std::vector<std::vector<Index>> loops{longitude, meridian};
  return {{"genus", 1}, {"homology_map", {{1, 0}, {0, 1}}}, {"basis_a", loops}, {"basis_b", loops}};
}

inline std::string html_of(const ReportInputs& in) {
  std::ostringstream out;
  write_report_html(out, in);
  return out.str();
}

/// Every bad input names what is wrong.
inline void expect_input_error(const ReportInputs& in, const std::string& needle) {
  try {
    html_of(in);
    ADD_FAILURE() << "no InputError; expected one mentioning '" << needle << "'";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

}  // namespace homap::test
