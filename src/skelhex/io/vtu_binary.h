// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace skelhex::detail {

/// The binary encoding of a VTK XML data array: raw little-endian values behind a header of
/// UInt32 or UInt64 sizes, optionally in zlib blocks (vtkZLibDataCompressor).
struct VtuBinaryLayout {
    bool header_64 = true;
    bool zlib = false;
};

/// A VTK XML scalar type ("Float64", "Int32", ...): its size in bytes, or 0 if unknown.
std::size_t vtu_type_size(std::string_view type);

/// The bytes of an appended or inline binary array: header, then data (blocks if zlib).
std::string encode_vtu_array(std::string_view bytes, const VtuBinaryLayout& layout);

/// The values of an array encoded at `data` (raw bytes; base64 already decoded) of `type`,
/// converted to T. Returns false with `error` set when the data is truncated or corrupt;
/// `used` receives the number of encoded bytes read.
template <typename T>
bool decode_vtu_array(std::string_view data,
                      std::string_view type,
                      const VtuBinaryLayout& layout,
                      std::vector<T>& values,
                      std::size_t& used,
                      std::string& error);

/// Base64 (RFC 4648, '=' padding) of bytes, and back; decoding skips blanks and returns false
/// on any other character outside the alphabet.
std::string base64_encode(std::string_view bytes);
bool base64_decode(std::string_view text, std::string& bytes);

}  // namespace skelhex::detail
