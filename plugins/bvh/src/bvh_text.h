#pragma once

// The BVH reader's text: character classes, numbers and the messages that quote the file. The
// hierarchy and motion readers share it; the number parser is inline (always) because the motion
// rows call it for every value.

#include <bit>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <system_error>

#include "inkrig/base/error.h"

namespace inkrig::bvh::detail {

inline bool isBlank(char c) {
    return c == ' ' || c == '\t' || c == '\f' || c == '\v';
}
inline bool isSpace(char c) {
    return isBlank(c) || c == '\n' || c == '\r';
}

// A token as an error message shows it: quoted, cut after 40 characters; the end of the file
// when it is empty.
std::string quoted(std::string_view token);

// A parse error at `line`: "line N: message".
std::unexpected<Error> parseError(int line, const std::string& message);

// Powers of ten that are exact doubles.
inline constexpr double kPowersOfTen[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                          1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                          1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

// Reads the run of decimal digits at `p` into `mantissa` (mantissa · 10^n + the digits),
// adding the run's length to `digits`. Eight bytes at a time where the text allows: find the
// first byte that is not a digit, then combine the digits before it with three multiplies.
[[gnu::always_inline]] inline const char* readDigits(const char* p, const char* end,
                                                     uint64_t& mantissa, int& digits) {
    static constexpr uint64_t kPowers[] = {1,      10,      100,      1000,     10000,
                                           100000, 1000000, 10000000, 100000000};
    while (end - p >= 8) {
        uint64_t chunk;
        std::memcpy(&chunk, p, 8);
        chunk ^= 0x3030303030303030u;  // '0'..'9' become 0..9, every other byte 10 or more
        const uint64_t nonDigit = ((chunk + 0x7676767676767676u) | chunk) & 0x8080808080808080u;
        const int count = nonDigit ? std::countr_zero(nonDigit) >> 3 : 8;
        if (count == 0)
            return p;
        uint64_t value = chunk << (8 * (8 - count));  // drop the bytes after the digits
        value = ((value & 0x0F0F0F0F0F0F0F0Fu) * 2561) >> 8;
        value = ((value & 0x00FF00FF00FF00FFu) * 6553601) >> 16;
        value = ((value & 0x0000FFFF0000FFFFu) * 42949672960001u) >> 32;
        mantissa = mantissa * kPowers[count] + value;  // wraps past 19 digits: rejected then
        digits += count;
        p += count;
        if (count < 8)
            return p;
    }
    while (p != end && unsigned(*p - '0') < 10u) {
        mantissa = mantissa * 10 + unsigned(*p - '0');
        ++p;
        ++digits;
    }
    return p;
}

// Parses one number at `p`: the token must end at whitespace or the end of the text.
// Returns the end of the number, or nullptr when the token is not a number.
//
// Plain decimals ("-12.345678") with at most 19 digits, a value of at most 2^53 without the
// point and at most 22 decimals take an exact shortcut: m / 10^k with both exact doubles is one
// correctly rounded IEEE division, so it is the double std::from_chars gives (Clinger's fast
// path), at a fraction of its cost. Everything else (exponents, long mantissas, inf, nan)
// goes to std::from_chars.
[[gnu::always_inline]] inline const char* parseNumber(const char* p, const char* end,
                                                      double& value) {
    const char* q = p;
    const bool negative = q != end && *q == '-';
    if (q != end && (*q == '-' || *q == '+'))
        ++q;
    uint64_t mantissa = 0;
    int digits = 0;
    q = readDigits(q, end, mantissa, digits);
    int decimals = 0;
    if (q != end && *q == '.') {
        ++q;
        const int before = digits;
        q = readDigits(q, end, mantissa, digits);
        decimals = digits - before;
    }
    if (digits > 0 && digits <= 19 && mantissa <= (uint64_t(1) << 53) && decimals <= 22 &&
        (q == end || isSpace(*q))) {
        const double magnitude = double(mantissa) / kPowersOfTen[decimals];
        value = negative ? -magnitude : magnitude;
        return q;
    }
    const char* start = p;
    if (p != end && *p == '+')
        ++p;
    auto [next, error] = std::from_chars(p, end, value);
    if (error != std::errc() || (next != end && !isSpace(*next)) || (start != p && *p == '-'))
        return nullptr;
    return next;
}

}  // namespace inkrig::bvh::detail
