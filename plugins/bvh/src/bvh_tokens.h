#pragma once

#include <string>
#include <string_view>

#include "bvh_text.h"

namespace inkrig::bvh::detail {

// Header parsing: whitespace-separated tokens with line numbers; braces are tokens of their own.
class Tokens {
public:
    explicit Tokens(std::string_view text) : m_text(text) {}

    // The next token (empty at the end of the text); m_tokenLine is its line (at the end of the
    // text, the line of the last token: errors there name a line the user can see).
    std::string_view next() {
        skipSpace();
        if (m_pos >= m_text.size())
            return {};
        m_tokenLine = m_line;
        const size_t start = m_pos;
        if (m_pos < m_text.size() && (m_text[m_pos] == '{' || m_text[m_pos] == '}'))
            return m_text.substr(m_pos++, 1);
        while (m_pos < m_text.size() && !isSpace(m_text[m_pos]) && m_text[m_pos] != '{' &&
               m_text[m_pos] != '}')
            ++m_pos;
        return m_text.substr(start, m_pos - start);
    }

    // The next token if it is on the current line (empty otherwise, nothing consumed).
    std::string_view nextOnLine() {
        size_t pos = m_pos;
        while (pos < m_text.size() && isBlank(m_text[pos]))
            ++pos;
        if (pos >= m_text.size() || m_text[pos] == '\n' || m_text[pos] == '\r')
            return {};
        return next();
    }

    // The rest of the current line up to a '{' (not consumed), without surrounding blanks.
    std::string_view restOfLine() {
        while (m_pos < m_text.size() && isBlank(m_text[m_pos]))
            ++m_pos;
        m_tokenLine = m_line;
        const size_t start = m_pos;
        while (m_pos < m_text.size() && m_text[m_pos] != '\n' && m_text[m_pos] != '\r' &&
               m_text[m_pos] != '{')
            ++m_pos;
        size_t stop = m_pos;
        while (stop > start && isBlank(m_text[stop - 1]))
            --stop;
        return m_text.substr(start, stop - start);
    }

    // Moves past the rest of the current line and its line break.
    void skipLine() {
        while (m_pos < m_text.size() && m_text[m_pos] != '\n' && m_text[m_pos] != '\r')
            ++m_pos;
        skipLineBreak();
    }

    int tokenLine() const { return m_tokenLine; }
    int line() const { return m_line; }
    size_t position() const { return m_pos; }

private:
    void skipLineBreak() {
        if (m_pos >= m_text.size())
            return;
        if (m_text[m_pos] == '\r') {
            ++m_pos;
            if (m_pos < m_text.size() && m_text[m_pos] == '\n')
                ++m_pos;
            ++m_line;
        } else if (m_text[m_pos] == '\n') {
            ++m_pos;
            ++m_line;
        }
    }

    void skipSpace() {
        while (m_pos < m_text.size() && isSpace(m_text[m_pos])) {
            if (m_text[m_pos] == '\n' || m_text[m_pos] == '\r')
                skipLineBreak();
            else
                ++m_pos;
        }
    }

    std::string_view m_text;
    size_t m_pos = 0;
    int m_line = 1;
    int m_tokenLine = 1;
};

}  // namespace inkrig::bvh::detail
