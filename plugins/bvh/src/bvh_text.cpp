#include "bvh_text.h"

namespace inkrig::bvh::detail {

std::string quoted(std::string_view token) {
    if (token.empty())
        return "the end of the file";
    constexpr size_t kShown = 40;
    std::string text(1, '"');
    text.append(token.substr(0, kShown));
    if (token.size() > kShown)
        text.append("…");
    text.push_back('"');
    return text;
}

std::unexpected<Error> parseError(int line, const std::string& message) {
    return fail(ErrorCode::ParseError, "line " + std::to_string(line) + ": " + message);
}

}  // namespace inkrig::bvh::detail
