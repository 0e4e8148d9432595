#include "Diagnostic.hpp"

#include <algorithm>

namespace te::plf {

SourceLocation locate(std::string_view text, std::size_t offset, std::string file) {
    offset = std::min(offset, text.size());
    int line = 1;
    std::size_t lineStart = 0;
    for (std::size_t i = 0; i < offset; ++i) {
        if (text[i] == '\n') {
            ++line;
            lineStart = i + 1;
        }
    }
    return {std::move(file), line, static_cast<int>(offset - lineStart) + 1};
}

namespace {

// The line as shown: control bytes become '?' so a message never carries
// terminal escapes; tabs stay so the caret lines up.
std::string printable(std::string_view s) {
    std::string out(s);
    for (char& c : out) {
        const auto u = static_cast<unsigned char>(c);
        if ((u < 0x20 && c != '\t') || u == 0x7f)
            c = '?';
    }
    return out;
}

// Padding that puts a caret under byte `column` (1-based) of `line`:
// tabs copied, one space per UTF-8 character.
std::string caretPadding(std::string_view line, int column) {
    std::string pad;
    const auto n =
        std::min<std::size_t>(static_cast<std::size_t>(std::max(column, 1) - 1), line.size());
    for (std::size_t i = 0; i < n; ++i) {
        const auto c = static_cast<unsigned char>(line[i]);
        if (c == '\t')
            pad += '\t';
        else if ((c & 0xC0) != 0x80)
            pad += ' ';
    }
    if (column - 1 > static_cast<int>(line.size()))
        pad.append(static_cast<std::size_t>(column - 1) - line.size(), ' ');
    return pad;
}

} // namespace

std::string quoteLine(std::string_view text, int line, int column) {
    if (line <= 0)
        return {};
    std::size_t start = 0;
    for (int l = 1; l < line; ++l) {
        const auto nl = text.find('\n', start);
        if (nl == std::string_view::npos)
            return {};
        start = nl + 1;
    }
    if (start > text.size())
        return {};
    auto end = text.find('\n', start);
    if (end == std::string_view::npos)
        end = text.size();
    std::string_view content = text.substr(start, end - start);
    if (!content.empty() && content.back() == '\r')
        content.remove_suffix(1);
    // Long lines are cut to a window around the column.
    constexpr std::size_t kBefore = 80, kWidth = 140;
    std::string prefix, suffix;
    std::size_t from = 0;
    if (content.size() > kWidth) {
        const auto col = static_cast<std::size_t>(std::max(column, 1) - 1);
        from = col > kBefore ? col - kBefore : 0;
        while (from > 0 && from < content.size() &&
               (static_cast<unsigned char>(content[from]) & 0xC0) == 0x80)
            ++from;
        std::size_t to = std::min(content.size(), from + kWidth);
        while (to < content.size() && (static_cast<unsigned char>(content[to]) & 0xC0) == 0x80)
            ++to;
        if (from > 0)
            prefix = "...";
        if (to < content.size())
            suffix = "...";
        content = content.substr(from, to - from);
    }
    const int shownColumn = column - static_cast<int>(from);
    const std::string number = std::to_string(line);
    const std::string gutter(number.size(), ' ');
    return "    " + number + " | " + prefix + printable(content) + suffix + "\n    " + gutter +
           " | " + std::string(prefix.size(), ' ') + caretPadding(content, shownColumn) + "^";
}

std::string formatAt(const SourceLocation& where, std::string_view message, std::string_view text) {
    std::string out = where.str() + ": " + std::string(message);
    const std::string quoted = quoteLine(text, where.line, where.column);
    if (!quoted.empty())
        out += "\n" + quoted;
    return out;
}

std::string formatInline(std::string_view origin, std::string_view message, std::string_view text,
                         std::size_t offset) {
    std::string out = std::string(origin) + ": " + std::string(message);
    if (text.find('\n') != std::string_view::npos) {
        // Several lines: quote the right one like a file.
        const auto at = locate(text, offset, "");
        return out + "\n" + quoteLine(text, at.line, at.column);
    }
    return out + "\n    " + printable(text) + "\n    " +
           caretPadding(text, static_cast<int>(std::min(offset, text.size())) + 1) + "^";
}

} // namespace te::plf
