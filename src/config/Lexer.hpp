// Lexer: splits .plf text into tokens. Bare words stop at whitespace and at
// the delimiters = ; , { } [ ] " #; the parser joins the words of a value
// that sit on one line ("ThirdEye Sample Application"), so the lexer only
// records whether a line break (or comment) came before each token.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace te::plf {

enum class TokenKind {
    Word,      // bare text: a name, a number, a word of a bare string
    Quoted,    // "..." with escapes decoded into `text`
    Equals,    // =
    Semicolon, // ;
    Comma,     // ,
    LBrace,    // {
    RBrace,    // }
    LBracket,  // [
    RBracket,  // ]
    End,
};

const char* describe(TokenKind kind);

struct Token {
    TokenKind kind = TokenKind::End;
    std::string text;         // Word: as written; Quoted: decoded
    std::size_t begin = 0;    // byte offsets into the source
    std::size_t end = 0;      // one past the last byte
    int line = 1, column = 1; // of `begin`, 1-based, column in bytes
    bool lineBreakBefore = false;
};

/// Thrown by the lexer and parser; ParameterList turns it into te::Error
/// with the file name and a quoted line.
struct SyntaxError {
    std::string message;
    std::size_t offset;
};

class Lexer {
public:
    explicit Lexer(std::string_view text) : m_text(text) {}
    /// The next token; throws SyntaxError on a bad character, an
    /// unterminated string or an unknown escape.
    Token next();

private:
    void skipSpace(bool& lineBreak);
    Token quoted(std::size_t start);

    std::string_view m_text;
    std::size_t m_pos = 0;
    int m_line = 1;
    std::size_t m_lineStart = 0;
};

/// Bytes that end a bare word.
bool isDelimiter(unsigned char c);

} // namespace te::plf
