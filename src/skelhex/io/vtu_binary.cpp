// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/io/vtu_binary.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <limits>
#include <type_traits>

#include <zlib.h>

namespace skelhex::detail {

namespace {

constexpr std::size_t block_size = 1 << 16;

/// zlib cannot expand data more than about 1032 times; a header claiming more is corrupt.
constexpr std::uint64_t max_expansion = 1100;

void put_size(std::string& out, std::uint64_t value, bool header_64)
{
    if (header_64) {
        out.append(reinterpret_cast<const char*>(&value), 8);
    } else {
        const auto small = static_cast<std::uint32_t>(value);
        out.append(reinterpret_cast<const char*>(&small), 4);
    }
}

bool get_size(std::string_view data, std::size_t& pos, bool header_64, std::uint64_t& value)
{
    const std::size_t n = header_64 ? 8 : 4;
    if (data.size() - pos < n || pos > data.size()) return false;
    if (header_64) {
        std::memcpy(&value, data.data() + pos, 8);
    } else {
        std::uint32_t small = 0;
        std::memcpy(&small, data.data() + pos, 4);
        value = small;
    }
    pos += n;
    return true;
}

bool inflate_blocks(std::string_view data,
                    const VtuBinaryLayout& layout,
                    std::string& bytes,
                    std::size_t& used,
                    std::string& error)
{
    std::size_t pos = 0;
    std::uint64_t n_blocks = 0, full = 0, last = 0;
    if (!get_size(data, pos, layout.header_64, n_blocks) ||
        !get_size(data, pos, layout.header_64, full) ||
        !get_size(data, pos, layout.header_64, last)) {
        error = "truncated compression header";
        return false;
    }
    const std::size_t n_header = layout.header_64 ? 8 : 4;
    if (n_blocks > (data.size() - pos) / n_header) {
        error =
            "compression header of " + std::to_string(n_blocks) + " blocks is larger than the file";
        return false;
    }
    std::vector<std::uint64_t> compressed(n_blocks);
    for (std::uint64_t& c : compressed) get_size(data, pos, layout.header_64, c);
    for (std::uint64_t b = 0; b < n_blocks; ++b) {
        const std::uint64_t size = (b + 1 == n_blocks && last != 0) ? last : full;
        const std::uint64_t c = compressed[b];
        if (c > data.size() - pos) {
            error = "a compressed block runs past the end of the data";
            return false;
        }
        if (size > max_expansion * c + 1024) {
            error = "a compressed block claims " + std::to_string(size) + " bytes from " +
                    std::to_string(c);
            return false;
        }
        const std::size_t at = bytes.size();
        bytes.resize(at + size);
        auto out_size = static_cast<uLongf>(size);
        const int rc =
            uncompress(reinterpret_cast<Bytef*>(bytes.data() + at), &out_size,
                       reinterpret_cast<const Bytef*>(data.data() + pos), static_cast<uLong>(c));
        if (rc != Z_OK || out_size != size) {
            error = "a zlib block does not inflate to its size";
            return false;
        }
        pos += c;
    }
    used = pos;
    return true;
}

template <typename From, typename T>
void convert(std::string_view bytes, std::vector<T>& values)
{
    const std::size_t n = bytes.size() / sizeof(From);
    values.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        From x;
        std::memcpy(&x, bytes.data() + i * sizeof(From), sizeof(From));
        if constexpr (std::is_floating_point_v<T> || std::is_integral_v<From>) {
            values[i] = static_cast<T>(x);
        } else {
            // A real read as an integer: only exact, in-range values survive as themselves.
            values[i] =
                (x >= -9.2e18 && x <= 9.2e18) ? static_cast<T>(x) : std::numeric_limits<T>::min();
        }
    }
}

constexpr std::string_view alphabet =
    "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

}  // namespace

std::size_t vtu_type_size(std::string_view type)
{
    if (type == "Int8" || type == "UInt8") return 1;
    if (type == "Int16" || type == "UInt16") return 2;
    if (type == "Int32" || type == "UInt32" || type == "Float32") return 4;
    if (type == "Int64" || type == "UInt64" || type == "Float64") return 8;
    return 0;
}

std::string encode_vtu_array(std::string_view bytes, const VtuBinaryLayout& layout)
{
    std::string out;
    if (!layout.zlib) {
        put_size(out, bytes.size(), layout.header_64);
        out.append(bytes);
        return out;
    }
    const std::size_t n_blocks = (bytes.size() + block_size - 1) / block_size;
    std::vector<std::string> blocks(n_blocks);
    for (std::size_t b = 0; b < n_blocks; ++b) {
        const std::string_view block = bytes.substr(b * block_size, block_size);
        uLongf size = compressBound(static_cast<uLong>(block.size()));
        blocks[b].resize(size);
        compress2(reinterpret_cast<Bytef*>(blocks[b].data()), &size,
                  reinterpret_cast<const Bytef*>(block.data()), static_cast<uLong>(block.size()),
                  Z_BEST_SPEED);
        blocks[b].resize(size);
    }
    put_size(out, n_blocks, layout.header_64);
    put_size(out, block_size, layout.header_64);
    put_size(out, n_blocks == 0 ? 0 : bytes.size() - (n_blocks - 1) * block_size, layout.header_64);
    for (const std::string& block : blocks) put_size(out, block.size(), layout.header_64);
    for (const std::string& block : blocks) out += block;
    return out;
}

template <typename T>
bool decode_vtu_array(std::string_view data,
                      std::string_view type,
                      const VtuBinaryLayout& layout,
                      std::vector<T>& values,
                      std::size_t& used,
                      std::string& error)
{
    const std::size_t size = vtu_type_size(type);
    if (size == 0) {
        error = "unknown DataArray type";
        return false;
    }
    std::string inflated;
    std::string_view bytes;
    if (layout.zlib) {
        if (!inflate_blocks(data, layout, inflated, used, error)) return false;
        bytes = inflated;
    } else {
        std::size_t pos = 0;
        std::uint64_t n = 0;
        if (!get_size(data, pos, layout.header_64, n) || n > data.size() - pos) {
            error = "a binary array runs past the end of the data";
            return false;
        }
        bytes = data.substr(pos, n);
        used = pos + n;
    }
    if (bytes.size() % size != 0) {
        error = "a binary array of " + std::to_string(bytes.size()) +
                " bytes is not a whole number of " + std::string(type);
        return false;
    }
    if (type == "Int8") convert<std::int8_t>(bytes, values);
    if (type == "UInt8") convert<std::uint8_t>(bytes, values);
    if (type == "Int16") convert<std::int16_t>(bytes, values);
    if (type == "UInt16") convert<std::uint16_t>(bytes, values);
    if (type == "Int32") convert<std::int32_t>(bytes, values);
    if (type == "UInt32") convert<std::uint32_t>(bytes, values);
    if (type == "Int64") convert<std::int64_t>(bytes, values);
    if (type == "UInt64") convert<std::uint64_t>(bytes, values);
    if (type == "Float32") convert<float>(bytes, values);
    if (type == "Float64") convert<double>(bytes, values);
    return true;
}

template bool decode_vtu_array<double>(std::string_view,
                                       std::string_view,
                                       const VtuBinaryLayout&,
                                       std::vector<double>&,
                                       std::size_t&,
                                       std::string&);
template bool decode_vtu_array<long long>(std::string_view,
                                          std::string_view,
                                          const VtuBinaryLayout&,
                                          std::vector<long long>&,
                                          std::size_t&,
                                          std::string&);

std::string base64_encode(std::string_view bytes)
{
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        std::uint32_t chunk = static_cast<unsigned char>(bytes[i]) << 16;
        if (i + 1 < bytes.size()) chunk |= static_cast<unsigned char>(bytes[i + 1]) << 8;
        if (i + 2 < bytes.size()) chunk |= static_cast<unsigned char>(bytes[i + 2]);
        out += alphabet[(chunk >> 18) & 63];
        out += alphabet[(chunk >> 12) & 63];
        out += i + 1 < bytes.size() ? alphabet[(chunk >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? alphabet[chunk & 63] : '=';
    }
    return out;
}

bool base64_decode(std::string_view text, std::string& bytes)
{
    std::uint32_t chunk = 0;
    int n_bits = 0;
    for (const char c : text) {
        if (c == ' ' || c == '\n' || c == '\r' || c == '\t') continue;
        if (c == '=') {  // the end of one encoding; VTK may encode header and data apart
            chunk = 0;
            n_bits = 0;
            continue;
        }
        const std::size_t value = alphabet.find(c);
        if (value == std::string_view::npos) return false;
        chunk = (chunk << 6) | static_cast<std::uint32_t>(value);
        n_bits += 6;
        if (n_bits >= 8) {
            n_bits -= 8;
            bytes += static_cast<char>((chunk >> n_bits) & 0xff);
        }
    }
    return true;
}

}  // namespace skelhex::detail
