// FNV-1a, 64-bit: the one digest geofig uses — of a scene's text and the files
// it loads (a frame's resume key), of decoded pixels (golden digests), of a
// label's coverage (DrawList dumps). Not cryptographic: it tells versions of
// one's own files apart, it does not resist an adversary.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace geofig::base {

class Digest {
 public:
  Digest& add(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h_ = (h_ ^ p[i]) * 1099511628211ull;
    return *this;
  }
  Digest& add(std::string_view bytes) { return add(bytes.data(), bytes.size()); }
  // An integer, least significant byte first (the same on every host).
  Digest& add_le32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) {
      const auto b = static_cast<unsigned char>(v >> (8 * i));
      add(&b, 1);
    }
    return *this;
  }
  std::uint64_t value() const { return h_; }
  // 16 hex digits.
  std::string hex() const {
    char s[17];
    std::snprintf(s, sizeof s, "%016llx", static_cast<unsigned long long>(h_));
    return s;
  }

 private:
  std::uint64_t h_ = 1469598103934665603ull;
};

// The digest of some bytes, as 16 hex digits.
inline std::string digest_of(std::string_view bytes) { return Digest().add(bytes).hex(); }

}  // namespace geofig::base
