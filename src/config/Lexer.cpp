#include "Lexer.hpp"

#include <cstdio>

namespace te::plf {

const char* describe(TokenKind kind) {
    switch (kind) {
    case TokenKind::Word:
        return "a word";
    case TokenKind::Quoted:
        return "a quoted string";
    case TokenKind::Equals:
        return "'='";
    case TokenKind::Semicolon:
        return "';'";
    case TokenKind::Comma:
        return "','";
    case TokenKind::LBrace:
        return "'{'";
    case TokenKind::RBrace:
        return "'}'";
    case TokenKind::LBracket:
        return "'['";
    case TokenKind::RBracket:
        return "']'";
    case TokenKind::End:
        return "the end of the input";
    }
    return "?";
}

bool isDelimiter(unsigned char c) {
    switch (c) {
    case '=':
    case ';':
    case ',':
    case '{':
    case '}':
    case '[':
    case ']':
    case '"':
    case '#':
    case ' ':
    case '\t':
    case '\n':
    case '\r':
        return true;
    default:
        return false;
    }
}

namespace {

bool isControl(unsigned char c) {
    return (c < 0x20 && c != '\t') || c == 0x7f;
}

std::string hexByte(unsigned char c) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "0x%02X", c);
    return buf;
}

int hexDigit(char c) {
    if (c >= '0' && c <= '9')
        return c - '0';
    if (c >= 'a' && c <= 'f')
        return c - 'a' + 10;
    if (c >= 'A' && c <= 'F')
        return c - 'A' + 10;
    return -1;
}

} // namespace

void Lexer::skipSpace(bool& lineBreak) {
    while (m_pos < m_text.size()) {
        const char c = m_text[m_pos];
        if (c == ' ' || c == '\t' || c == '\r') {
            ++m_pos;
        } else if (c == '\n') {
            ++m_pos;
            ++m_line;
            m_lineStart = m_pos;
            lineBreak = true;
        } else if (c == '#') {
            // A comment ends at the line break, which the loop then counts.
            while (m_pos < m_text.size() && m_text[m_pos] != '\n')
                ++m_pos;
            lineBreak = true;
        } else {
            return;
        }
    }
}

Token Lexer::next() {
    Token t;
    skipSpace(t.lineBreakBefore);
    t.begin = m_pos;
    t.line = m_line;
    t.column = static_cast<int>(m_pos - m_lineStart) + 1;
    if (m_pos >= m_text.size()) {
        t.kind = TokenKind::End;
        t.end = m_pos;
        return t;
    }
    const auto c = static_cast<unsigned char>(m_text[m_pos]);
    auto single = [&](TokenKind k) {
        t.kind = k;
        t.end = ++m_pos;
        t.text = std::string(1, static_cast<char>(c));
        return t;
    };
    switch (c) {
    case '=':
        return single(TokenKind::Equals);
    case ';':
        return single(TokenKind::Semicolon);
    case ',':
        return single(TokenKind::Comma);
    case '{':
        return single(TokenKind::LBrace);
    case '}':
        return single(TokenKind::RBrace);
    case '[':
        return single(TokenKind::LBracket);
    case ']':
        return single(TokenKind::RBracket);
    case '"': {
        Token q = quoted(m_pos);
        q.lineBreakBefore = t.lineBreakBefore;
        q.line = t.line;
        q.column = t.column;
        return q;
    }
    default:
        break;
    }
    if (isControl(c))
        throw SyntaxError{"unexpected control character " + hexByte(c) +
                              " (write it inside a quoted string as \\x" + hexByte(c).substr(2) +
                              ")",
                          m_pos};
    while (m_pos < m_text.size()) {
        const auto b = static_cast<unsigned char>(m_text[m_pos]);
        if (isDelimiter(b))
            break;
        if (isControl(b))
            throw SyntaxError{"unexpected control character " + hexByte(b) +
                                  " (write it inside a quoted string as \\x" +
                                  hexByte(b).substr(2) + ")",
                              m_pos};
        ++m_pos;
    }
    t.kind = TokenKind::Word;
    t.end = m_pos;
    t.text = std::string(m_text.substr(t.begin, t.end - t.begin));
    return t;
}

Token Lexer::quoted(std::size_t start) {
    Token t;
    t.kind = TokenKind::Quoted;
    t.begin = start;
    m_pos = start + 1;
    while (true) {
        if (m_pos >= m_text.size() || m_text[m_pos] == '\n')
            throw SyntaxError{"unterminated string: missing closing '\"' on this line "
                              "(a string cannot span lines; write a line break as \\n)",
                              start};
        const auto c = static_cast<unsigned char>(m_text[m_pos]);
        if (c == '"') {
            t.end = ++m_pos;
            return t;
        }
        if (c == '\r' && m_pos + 1 < m_text.size() && m_text[m_pos + 1] == '\n') {
            ++m_pos; // a CRLF line end: reported as unterminated above
            continue;
        }
        if (isControl(c))
            throw SyntaxError{"control character " + hexByte(c) + " in a string (write it as \\x" +
                                  hexByte(c).substr(2) + ")",
                              m_pos};
        if (c != '\\') {
            t.text += static_cast<char>(c);
            ++m_pos;
            continue;
        }
        const std::size_t esc = m_pos;
        if (esc + 1 >= m_text.size() || m_text[esc + 1] == '\n')
            throw SyntaxError{"unterminated string: missing closing '\"' on this line "
                              "(a string cannot span lines; write a line break as \\n)",
                              start};
        const char e = m_text[esc + 1];
        m_pos = esc + 2;
        switch (e) {
        case '"':
            t.text += '"';
            break;
        case '\\':
            t.text += '\\';
            break;
        case 'n':
            t.text += '\n';
            break;
        case 't':
            t.text += '\t';
            break;
        case 'r':
            t.text += '\r';
            break;
        case 'x': {
            const int hi = esc + 2 < m_text.size() ? hexDigit(m_text[esc + 2]) : -1;
            const int lo = esc + 3 < m_text.size() ? hexDigit(m_text[esc + 3]) : -1;
            if (hi < 0 || lo < 0)
                throw SyntaxError{"'\\x' must be followed by two hexadecimal digits", esc};
            t.text += static_cast<char>(hi * 16 + lo);
            m_pos = esc + 4;
            break;
        }
        default: {
            const auto u = static_cast<unsigned char>(e);
            const std::string shown =
                (u < 0x20 || u >= 0x7f) ? hexByte(u) : "'\\" + std::string(1, e) + "'";
            throw SyntaxError{"unknown escape " + shown +
                                  " in a string (known: \\\" \\\\ \\n \\t \\r \\xHH)",
                              esc};
        }
        }
    }
}

} // namespace te::plf
