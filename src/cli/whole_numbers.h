// Whole numbers in command-line options (--size 1600x1200, --frames 0:119,
// --shard 3/16, --jobs 4): the whole text must be digits, and a number too
// large for 64 bits is refused rather than wrapped (sscanf's %d is undefined
// behaviour there: `--shard 1/99999999999`).
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <utility>

namespace geofig::cli {

// A non-negative whole number, nothing before or after it.
std::optional<std::int64_t> parse_whole(std::string_view text);

// Two of them joined by `separator` ("1600x1200", "0:119", "3/16").
std::optional<std::pair<std::int64_t, std::int64_t>> parse_whole_pair(std::string_view text, char separator);

}  // namespace geofig::cli
