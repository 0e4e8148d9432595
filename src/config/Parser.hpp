// Parser: .plf text → a fresh tree of ParameterList::Node (recursive descent
// over the Lexer's tokens). Grammar:
//
//   document  := statement* END
//   statement := ';' | name '=' '{' statement* '}' [';'] | name '=' value ';'
//   name      := segment ('.' segment)*      (a dotted name nests groups)
//   value     := element (',' element)*      (two or more make a list)
//   element   := bare-words | "quoted" | '[' [element (',' element)*] ']'
//
// Bare words on one line form one element with their spacing kept; an
// element that is entirely an integer, a float or true/false becomes that
// type. Within one document a value may be set only once; a group may be
// reopened. Errors are SyntaxError with the byte offset to point at.
#pragma once

#include "Lexer.hpp"
#include "Node.hpp"

#include <string>
#include <string_view>

namespace te::plf {

/// Nesting limit for groups and brackets together, far beyond any real
/// configuration; it keeps hostile input from exhausting the stack.
inline constexpr int kMaxDepth = 200;

/// Parses a whole document into `root` (which must be an empty group).
void parseDocument(std::string_view text, const std::string& file, ParameterList::Node& root);

/// Parses the right-hand side of a statement (no ';'), the whole of `text`.
Value parseValue(std::string_view text);

} // namespace te::plf
