#pragma once
// The report's binary arrays: collected while the metadata is built, written after it as base64 blocks.
#include <algorithm>
#include <bit>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace homap::report_detail {

template <class T>
void to_little_endian(std::vector<T>& values) {
  if constexpr (std::endian::native == std::endian::big)
    for (T& x : values) {
      unsigned char b[sizeof(T)];
      std::memcpy(b, &x, sizeof(T));
      std::reverse(b, b + sizeof(T));
      std::memcpy(&x, b, sizeof(T));
    }
}

struct Blobs {
  struct Blob {
    std::string id, dtype;
    std::vector<unsigned char> bytes;
  };
  std::vector<Blob> list;

  /// Adds the array and returns its descriptor {"id", "dtype", "count"} for the metadata.
  template <class T>
  nlohmann::json add(std::vector<T> values, const std::string& dtype) {
    to_little_endian(values);
    Blob blob{"homap-blob-" + std::to_string(list.size()), dtype, {}};
    blob.bytes.resize(values.size() * sizeof(T));
    std::memcpy(blob.bytes.data(), values.data(), blob.bytes.size());
    list.push_back(std::move(blob));
    return {{"id", list.back().id}, {"dtype", dtype}, {"count", values.size()}};
  }
};

}  // namespace homap::report_detail
