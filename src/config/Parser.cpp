#include "Parser.hpp"

#include "Scalar.hpp"

namespace te::plf {

namespace {

using Node = ParameterList::Node;

class Parser {
public:
    Parser(std::string_view text, const std::string& file)
        : m_text(text), m_lex(text), m_file(file) {
        advance();
    }

    void document(Node& root) {
        statements(root, "", 0, nullptr);
        if (m_tok.kind != TokenKind::End)
            fail("unexpected '}': no group is open here", m_tok.begin);
    }

    Value valueOnly() {
        if (m_tok.kind == TokenKind::End)
            fail("missing value", m_tok.begin);
        if (m_tok.kind == TokenKind::LBrace)
            fail("a group cannot be given here; set its keys one by one (e.g. --set "
                 "input.size.width=640)",
                 m_tok.begin);
        Value v = value(0);
        if (m_tok.kind != TokenKind::End)
            fail(std::string("unexpected ") + describe(m_tok.kind) + " after the value" +
                     (m_tok.kind == TokenKind::Semicolon ? " (no ';' is needed here)" : ""),
                 m_tok.begin);
        return v;
    }

private:
    [[noreturn]] void fail(std::string message, std::size_t offset) {
        throw SyntaxError{std::move(message), offset};
    }

    void advance() {
        m_prevEnd = m_tok.end;
        m_tok = m_lex.next();
    }

    SourceLocation at(const Token& t) const { return {m_file, t.line, t.column}; }

    static std::string join(const std::string& prefix, const std::string& name) {
        return prefix.empty() ? name : prefix + "." + name;
    }

    // Statements up to '}' or the end; the caller checks which one.
    void statements(Node& group, const std::string& path, int depth, const Token* open) {
        while (true) {
            switch (m_tok.kind) {
            case TokenKind::Semicolon:
                advance();
                continue; // an empty statement
            case TokenKind::End:
                if (open)
                    fail("unterminated group '" + path +
                             "': this '{' has no matching '}' before the end of the file",
                         open->begin);
                return;
            case TokenKind::RBrace:
                return;
            case TokenKind::Word:
                statement(group, path, depth);
                continue;
            default:
                fail(std::string("expected a parameter name, found ") + describe(m_tok.kind),
                     m_tok.begin);
            }
        }
    }

    void statement(Node& group, const std::string& path, int depth) {
        const Token key = m_tok;
        if (!isValidPath(key.text))
            fail("invalid parameter name '" + key.text +
                     "': a name is letters, digits, '_' and '-', starting with a letter or '_'"
                     " (groups joined by '.')",
                 key.begin);
        advance();
        if (m_tok.kind != TokenKind::Equals)
            fail("expected '=' after '" + key.text + "'",
                 m_tok.kind == TokenKind::End || m_tok.lineBreakBefore ? key.end : m_tok.begin);
        advance();

        // Walk the dotted name, creating intermediate groups.
        Node* parent = &group;
        std::string full = path;
        std::size_t start = 0;
        while (true) {
            const auto dot = key.text.find('.', start);
            const std::string seg =
                key.text.substr(start, dot == std::string::npos ? dot : dot - start);
            if (++depth > kMaxDepth)
                fail("groups nested deeper than " + std::to_string(kMaxDepth) + " levels",
                     key.begin);
            full = join(full, seg);
            if (dot == std::string::npos) {
                assign(*parent, seg, full, key, depth);
                return;
            }
            parent = &subgroup(*parent, seg, full, key);
            start = dot + 1;
        }
    }

    Node& subgroup(Node& parent, const std::string& seg, const std::string& full,
                   const Token& key) {
        if (Node* n = parent.child(seg)) {
            if (!n->group)
                fail("'" + full + "' is a value (set at line " + std::to_string(n->where.line) +
                         ") and cannot also be a group",
                     key.begin);
            return *n;
        }
        return parent.addChild(seg, true, at(key));
    }

    void assign(Node& parent, const std::string& seg, const std::string& full, const Token& key,
                int depth) {
        if (m_tok.kind == TokenKind::LBrace) {
            const Token open = m_tok;
            Node& g = subgroup(parent, seg, full, key);
            advance();
            statements(g, full, depth, &open);
            advance(); // the '}'
            if (m_tok.kind == TokenKind::Semicolon)
                advance();
            return;
        }
        if (m_tok.kind == TokenKind::Semicolon || m_tok.kind == TokenKind::End ||
            m_tok.kind == TokenKind::RBrace)
            fail("missing value after '" + key.text + " ='", m_tok.begin);
        const Token first = m_tok;
        Value v = value(depth);
        if (m_tok.kind != TokenKind::Semicolon) {
            std::string msg = "expected ';' after value of '" + key.text + "'";
            if (m_tok.kind == TokenKind::Quoted ||
                (m_tok.kind == TokenKind::Word && !m_tok.lineBreakBefore))
                msg += " (to mix quoted and bare text, quote the whole value)";
            else if (!m_tok.lineBreakBefore &&
                     (m_tok.kind == TokenKind::Equals || m_tok.kind == TokenKind::LBrace ||
                      m_tok.kind == TokenKind::LBracket || m_tok.kind == TokenKind::RBracket))
                msg += std::string(" (found ") + describe(m_tok.kind) +
                       "; quote a value that contains it)";
            fail(msg, m_prevEnd);
        }
        if (Node* n = parent.child(seg)) {
            if (n->group)
                fail("'" + full + "' is a group (opened at line " + std::to_string(n->where.line) +
                         ") and cannot also be a value",
                     key.begin);
            fail("'" + full + "' is set twice in this file (first at line " +
                     std::to_string(n->where.line) + "); remove one of them",
                 key.begin);
        }
        Node& n = parent.addChild(seg, false, at(key));
        n.value = std::move(v);
        (void)first;
        advance(); // the ';'
    }

    Value value(int depth) {
        Value first = element(depth);
        if (m_tok.kind != TokenKind::Comma)
            return first;
        Value::List list;
        list.push_back(std::move(first));
        while (m_tok.kind == TokenKind::Comma) {
            advance();
            list.push_back(element(depth));
        }
        return Value(std::move(list));
    }

    Value element(int depth) {
        switch (m_tok.kind) {
        case TokenKind::Quoted: {
            Value v(std::move(m_tok.text));
            advance();
            return v;
        }
        case TokenKind::Word: {
            const Token first = m_tok;
            std::size_t end = first.end;
            advance();
            while (m_tok.kind == TokenKind::Word && !m_tok.lineBreakBefore) {
                end = m_tok.end;
                advance();
            }
            std::string error;
            Value v;
            if (!classifyBare(m_text.substr(first.begin, end - first.begin), v, error))
                fail(error, first.begin);
            return v;
        }
        case TokenKind::LBracket: {
            const Token open = m_tok;
            if (depth + 1 > kMaxDepth)
                fail("lists nested deeper than " + std::to_string(kMaxDepth) + " levels",
                     open.begin);
            advance();
            Value::List list;
            if (m_tok.kind != TokenKind::RBracket) {
                list.push_back(element(depth + 1));
                while (m_tok.kind == TokenKind::Comma) {
                    advance();
                    list.push_back(element(depth + 1));
                }
            }
            if (m_tok.kind != TokenKind::RBracket)
                fail("expected ']' to close the list opened at line " + std::to_string(open.line) +
                         ", column " + std::to_string(open.column),
                     m_tok.kind == TokenKind::End ? m_prevEnd : m_tok.begin);
            advance();
            return Value(std::move(list));
        }
        default:
            fail(std::string("expected a value, found ") + describe(m_tok.kind), m_tok.begin);
        }
    }

    std::string_view m_text;
    Lexer m_lex;
    const std::string& m_file;
    Token m_tok;
    std::size_t m_prevEnd = 0;
};

} // namespace

void parseDocument(std::string_view text, const std::string& file, ParameterList::Node& root) {
    Parser(text, file).document(root);
}

Value parseValue(std::string_view text) {
    static const std::string file = "<value>";
    return Parser(text, file).valueOnly();
}

} // namespace te::plf
